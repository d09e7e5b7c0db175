#pragma once
/// \file StabilityMode.hpp
/// One mode of a stability analysis (Floquet or constant-coefficient eigen-analysis).

#include <Eigen/Dense>
#include <complex>
#include <limits>
#include <map>
#include <string>

namespace rotorsweep {

/// A mode, characterised by its characteristic exponent s = sigma + i omega (per rev: psi is
/// azimuth in rad, so 1/rad of psi is 1/rev in the rotor sense). Oscillatory modes are reported
/// once, with omega > 0; non-oscillatory ones with omega = 0 (or 1/2 + k for a negative real
/// Floquet multiplier).
struct StabilityMode {
  std::string label;                ///< "flap1", "lag1", "torsion2", "inflow1", "mode1", ...
  std::complex<double> multiplier;  ///< Floquet multiplier exp(s T); exp(2 pi s) for eigen
  double sigma = 0.0;               ///< real part of s, 1/rev (< 0: stable)
  double frequency_per_rev = 0.0;   ///< imaginary part of s, /rev, ambiguity resolved (>= 0)
  double damping_ratio = 0.0;       ///< -sigma / sqrt(sigma^2 + omega^2) (0 when s = 0)
  /// Estimated bound on the error of sigma, 1/rev (FloquetAccuracy.hpp); NaN: not estimated
  double sigma_error = std::numeric_limits<double>::quiet_NaN();
  /// Participation factors |w_i v_i| (left times right eigenvector) summed by family
  /// (StateInfo::dof), shares summing to 1; independent of how the states are scaled
  std::map<std::string, double> participation;
  Eigen::VectorXcd eigenvector;  ///< unit 2-norm; largest scaled component real positive
  bool pair = false;             ///< stands for a complex-conjugate pair of eigenvalues
};

}  // namespace rotorsweep
