#pragma once
/// \file StructuralMatrices.hpp
/// The in-vacuo structural linearization of a blade model about one state and pitch input.

#include <Eigen/Dense>

namespace rotorsweep::structure {

/// Coefficients of the linearized in-vacuo equations of motion of one blade,
///   M dq'' + G dq' + K dq = dQ_ext,
/// about a state (q, q') at a given pitch input, moving with its free acceleration
/// q''0 = M(q)^-1 f(q, q') (so dq = 0 is the linearization of the free motion through that
/// state; at an equilibrium q''0 = 0). All in the blade's coordinates q, nondimensional with
/// Omega = 1, time the azimuth psi (rad), masses over I_beta / R^2:
///   M  mass matrix, over I_beta (per unit q'', rad/rad^2 for an angle);
///   G  velocity matrix: Coriolis (gyroscopic, skew at q' = 0), structural damping and the
///      velocity terms of the state, over I_beta Omega;
///   K  stiffness: centrifugal, springs, and the derivative of M(q) q''0, over I_beta Omega^2.
/// The blade's generalized forces are per unit q (over I_beta Omega^2 per rad for angles).
/// Dynamic size: not a hot-path type (linear analyses and tests use it).
struct StructuralMatrices {
  Eigen::MatrixXd M;
  Eigen::MatrixXd G;
  Eigen::MatrixXd K;
};

}  // namespace rotorsweep::structure
