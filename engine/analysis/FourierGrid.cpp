#include "engine/analysis/FourierGrid.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotorsweep {

FourierGrid fourier_grid(int harmonics) {
  if (harmonics < 1) throw std::invalid_argument("fourier_grid: harmonics must be >= 1");
  FourierGrid g;
  g.harmonics = harmonics;
  g.points = 2 * harmonics + 1;
  const int P = g.points;
  g.psi.resize(P);
  for (int j = 0; j < P; ++j) g.psi[j] = 2.0 * std::numbers::pi * j / P;
  g.D.setZero(P, P);
  for (int j = 0; j < P; ++j) {
    for (int k = 0; k < P; ++k) {
      if (j == k) continue;
      const int d = j - k;
      const double sign = (d % 2 == 0) ? 1.0 : -1.0;
      g.D(j, k) = 0.5 * sign / std::sin(d * std::numbers::pi / P);
    }
  }
  return g;
}

}  // namespace rotorsweep
