#include "engine/aero/Theodorsen.hpp"

#include <cmath>
#include <numbers>

namespace rotorsweep::aero {

namespace {

using cd = std::complex<double>;
constexpr cd kI(0.0, 1.0);

/// Hankel function of the second kind H_n^(2)(k) = J_n(k) - i Y_n(k), k > 0.
cd hankel2(int n, double k) { return {std::cyl_bessel_j(n, k), -std::cyl_neumann(n, k)}; }

}  // namespace

std::complex<double> theodorsen(double k) {
  if (k == 0.0) return 1.0;
  const cd H0 = hankel2(0, k), H1 = hankel2(1, k);
  return H1 / (H1 + kI * H0);
}

std::complex<double> loewy(double k, double h, double m) {
  const cd H0 = hankel2(0, k), H1 = hankel2(1, k);
  const double J0 = std::cyl_bessel_j(0, k), J1 = std::cyl_bessel_j(1, k);
  const cd W = 1.0 / (std::exp(k * h) * std::exp(kI * (2.0 * std::numbers::pi * m)) - 1.0);
  return (H1 + 2.0 * J1 * W) / (H1 + kI * H0 + 2.0 * (J1 + kI * J0) * W);
}

FlutterCoefficients flutter_coefficients(std::complex<double> C, double k, double a) {
  const cd Lh = 1.0 - 2.0 * kI * C / k;
  const cd La = 0.5 - kI * (1.0 + 2.0 * C) / k - 2.0 * C / (k * k);
  const cd Mh = 0.5;
  const cd Ma = 0.375 - kI / k;
  const double s = 0.5 + a, k2 = k * k;
  return {k2 * Lh, k2 * (La - s * Lh), k2 * (Mh - s * Lh), k2 * (Ma - s * (La + Mh) + s * s * Lh)};
}

}  // namespace rotorsweep::aero
