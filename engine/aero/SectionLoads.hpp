#pragma once
/// \file SectionLoads.hpp
/// Aerodynamic loads on one blade section, per unit span.

#include <Eigen/Dense>

namespace rotorsweep::aero {

/// Loads per unit span (forces over I_beta Omega^2 / R^2, moments over I_beta Omega^2 / R),
/// evaluated with the generalized accelerations set to zero. The part proportional to the
/// accelerations (apparent mass) is described by the normal `normal` and three scalars, so
/// that the caller adds to the generalized mass matrix
///   am_mass * [j j^T + am_offset (j d^T + d j^T) + am_inertia d d^T]
/// with j = J^T normal (the normal-velocity Jacobian of the axis point) and d the
/// pitch-rate Jacobian.
struct SectionLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< rotating hub frame components
  double moment = 0.0;              ///< nose-up moment about the feathering (span) axis
  double circulatory_normal = 0.0;  ///< circulatory force along the section normal
  double normal_velocity_34 = 0.0;  ///< U_P at the three-quarter chord (alpha = atan2(-U_P34, U_T))
  double tangential_velocity = 0.0;                   ///< U_T, over Omega R
  double normal_velocity = 0.0;                       ///< U_P (positive down through the section)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< section normal, rotating frame
  double am_mass = 0.0;     ///< apparent mass per unit span (pi rho b^2, nondimensional)
  double am_offset = 0.0;   ///< mid-chord ahead of the feathering axis, over R
  double am_inertia = 0.0;  ///< am_offset^2 + b^2 / 8, over R^2
};

}  // namespace rotorsweep::aero
