#pragma once
/// \file Harmonics.hpp
/// Fourier harmonics of a periodic signal sampled uniformly over one period.

#include <Eigen/Dense>
#include <vector>

namespace rotorsweep {

/// y(psi) = steady + sum_{n=1}^{N} (cosine[n-1] cos n psi + sine[n-1] sin n psi), psi in rad
/// (one period = 2 pi); coefficients in the units of the signal.
struct Harmonics {
  double steady = 0.0;
  std::vector<double> cosine;  ///< cos n psi coefficient, n = 1..N at index n - 1
  std::vector<double> sine;    ///< sin n psi coefficient, n = 1..N at index n - 1
  /// The truncated series at psi (rad).
  double evaluate(double psi) const;
};

/// Exact discrete Fourier sums of samples y_k = y(psi_k), psi_k = 2 pi k / M, k = 0..M-1:
/// steady = (1/M) sum y_k, cosine_n = (2/M) sum y_k cos(n psi_k), sine_n = (2/M) sum y_k
/// sin(n psi_k); at the Nyquist harmonic n = M/2 (M even) the factor is 1/M and sine is 0.
/// Exact (to roundoff) for trigonometric polynomials of degree < M/2. Angles are reduced with
/// integer arithmetic, (n k mod M) 2 pi / M. Throws std::invalid_argument unless
/// 0 <= n_harmonics <= M/2.
Harmonics harmonics(const std::vector<double>& samples, int n_harmonics);

/// Harmonics of every state of sampled state vectors (e.g. from sample_periodic): one entry per
/// state.
std::vector<Harmonics> harmonics(const std::vector<Eigen::VectorXd>& samples, int n_harmonics);

}  // namespace rotorsweep
