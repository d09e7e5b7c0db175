#pragma once
/// \file Rk4Monodromy2.hpp
/// Monodromy over one revolution of a linear two-state system y' = f(psi, y), by classical
/// RK4, written in the tests independently of the engine (its integrators and Floquet code),
/// and the multipliers of that 2 x 2 matrix.

#include <array>
#include <complex>
#include <numbers>

namespace rotorsweep::test {

/// Columns of the monodromy from psi = 0 to 2 pi with `steps` equal RK4 steps (global error
/// ~ (2 pi / steps)^4 for smooth coefficients). f(psi, y) returns y' as std::array<double, 2>.
template <class F>
std::array<std::array<double, 2>, 2> rk4_monodromy2(F f, int steps) {
  const double h = 2.0 * std::numbers::pi / steps;
  std::array<std::array<double, 2>, 2> phi{};
  for (int col = 0; col < 2; ++col) {
    std::array<double, 2> y{col == 0 ? 1.0 : 0.0, col == 1 ? 1.0 : 0.0};
    for (int i = 0; i < steps; ++i) {
      const double t = i * h;
      const auto k1 = f(t, y);
      const auto k2 = f(t + h / 2, {y[0] + h / 2 * k1[0], y[1] + h / 2 * k1[1]});
      const auto k3 = f(t + h / 2, {y[0] + h / 2 * k2[0], y[1] + h / 2 * k2[1]});
      const auto k4 = f(t + h, {y[0] + h * k3[0], y[1] + h * k3[1]});
      for (int j = 0; j < 2; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    phi[0][col] = y[0];
    phi[1][col] = y[1];
  }
  return phi;
}

/// The two eigenvalues (multipliers) of a 2 x 2 monodromy; `det` receives its determinant.
inline std::array<std::complex<double>, 2> multipliers2(
    const std::array<std::array<double, 2>, 2>& phi, double& det) {
  const double tr = phi[0][0] + phi[1][1];
  det = phi[0][0] * phi[1][1] - phi[0][1] * phi[1][0];
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr / 4.0 - det));
  return {tr / 2.0 + disc, tr / 2.0 - disc};
}

}  // namespace rotorsweep::test
