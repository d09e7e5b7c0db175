#pragma once
/// \file Units.hpp
/// The nondimensional unit system of the engine, and degree/radian conversion.
///
/// Time is azimuth psi = Omega t (rad); lengths are over the radius R; velocities over the
/// tip speed Omega R; blade masses per unit length over I_beta / R^3, where I_beta is the
/// flap moment of inertia of one blade about its flap hinge; blade forces over
/// I_beta Omega^2 / R and moments over I_beta Omega^2 (so the flap equation reads
/// beta'' + ... = gamma/2 ...). Rotor coefficients follow from those by the factor
/// sigma a / gamma per blade (coefficient_factor()).

#include <numbers>

namespace rotorsweep::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Degrees to radians.
constexpr double deg(double degrees) { return degrees * kPi / 180.0; }
/// Radians to degrees.
constexpr double to_deg(double radians) { return radians * 180.0 / kPi; }

/// Factor turning a blade force (over I_beta Omega^2 / R) or moment (over I_beta Omega^2),
/// summed over all blades and divided by the number of blades, into a rotor coefficient:
/// C = (sigma a / gamma) * F_bar_per_blade. Derivation: C_T = N I_beta F / (rho pi R^5)
/// and gamma = rho a c R^4 / I_beta, sigma = N c / (pi R).
constexpr double coefficient_factor(double solidity, double lift_slope, double lock_number) {
  return solidity * lift_slope / lock_number;
}

}  // namespace rotorsweep::units
