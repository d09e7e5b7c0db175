#pragma once
/// \file BladeLoads.hpp
/// Loads one blade puts on the hub, by force summation, at one azimuth.

#include <Eigen/Dense>

namespace rotorsweep::rotor {

/// Rotating hub frame (x radial, y toward the leading edge, z up), about the hub center;
/// forces over I_beta Omega^2 / R, moments over I_beta Omega^2. Force summation: the load
/// on the hub = aerodynamic loads - inertial loads of the blade (d'Alembert).
struct BladeLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< on the hub by the blade
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< on the hub by the blade
  Eigen::Vector3d aero_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d inertial_force = Eigen::Vector3d::Zero();  ///< sum of m * acceleration
  double beta = 0.0, zeta = 0.0, phi = 0.0;  ///< blade angles (flap, lag, elastic twist), rad
  double pitch = 0.0;                        ///< root pitch, rad
};

}  // namespace rotorsweep::rotor
