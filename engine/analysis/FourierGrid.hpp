#pragma once
/// \file FourierGrid.hpp
/// Equispaced collocation points over one period and the spectral derivative on them: the
/// time-domain form of harmonic balance (Fourier collocation).
///
/// With P = 2H + 1 points psi_j = 2 pi j / P (rad), a sampled periodic function is the unique
/// trigonometric polynomial of degree H through the samples; D maps the samples to the
/// samples of its derivative. For odd P (no Nyquist mode),
///   D_jk = (1/2) (-1)^(j-k) / sin((j - k) pi / P),  j != k;   D_jj = 0
/// (Trefethen, Spectral Methods in MATLAB, SIAM 2000, ch. 3).

#include <Eigen/Dense>
#include <vector>

namespace rotorsweep {

struct FourierGrid {
  int harmonics = 0;        ///< H, highest harmonic represented (per rev)
  int points = 0;           ///< P = 2H + 1
  std::vector<double> psi;  ///< collocation azimuths, rad
  Eigen::MatrixXd D;        ///< P x P spectral derivative, 1/rad
};

/// The grid of `harmonics` (H >= 1) harmonics. Throws std::invalid_argument for H < 1.
FourierGrid fourier_grid(int harmonics);

}  // namespace rotorsweep
