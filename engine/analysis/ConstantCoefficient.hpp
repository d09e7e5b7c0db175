#pragma once
/// \file ConstantCoefficient.hpp
/// Eigen-analysis of a constant-coefficient system (hover, axial flight) at an equilibrium.

#include <Eigen/Dense>

#include "engine/analysis/FloquetResult.hpp"
#include "engine/core/OdeSystem.hpp"

namespace rotorsweep {

/// Modes of the linearisation at x_eq: eigenvalues s of A = df/dx at (psi, x_eq) (central
/// FiniteDifference::jacobian with fd_eps). No frequency ambiguity: frequency = Im s (1/rev),
/// one mode per conjugate pair (Im s > 0) and per real eigenvalue (frequency 0). For comparison
/// with Floquet results, multiplier = exp(2 pi s), monodromy = exp(2 pi A) and determinant =
/// exp(2 pi trace A). Labels and participation as floquet (shared ModeLabelling). Summary:
/// rhs_evaluations = 2 n. Throws PhysicsError when the rhs or the eigen-decomposition fails.
FloquetResult constant_coefficient_modes(OdeSystem& sys, const Eigen::VectorXd& x_eq,
                                         double psi = 0.0, double fd_eps = 1e-6);

}  // namespace rotorsweep
