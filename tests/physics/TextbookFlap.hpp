#pragma once
/// \file TextbookFlap.hpp
/// The textbook flap equation of a centrally hinged rigid blade with its forcing, solved here
/// independently of the engine (classical RK4 and the periodic solution from the monodromy),
/// for the physics tests that validate the engine against it (REFERENCE section 2; Johnson,
/// Helicopter Theory, 1980, section 5.3):
///   beta'' + (g/8)(1 + 4/3 mu s) beta' + [p^2 + (g/8)(4/3 mu c + mu^2 sin 2 psi)] beta =
///     (g/8) [theta (1 + 8/3 mu s + 2 mu^2 s^2) - lambda_u (4/3 + 2 mu s)
///            - lambda0 (kx c + ky s)(1 + 4/3 mu s)],
/// s = sin psi, c = cos psi, theta = theta0 + theta1c c + theta1s s, the inflow
/// lambda = lambda_u + lambda0 (kx r c + ky r s) (uniform part lambda_u, linear part of the
/// mean induced inflow lambda0). The right side is gamma times the flap moment of the strip
/// theory F_z = (1/2)(U_T^2 theta - U_T U_P), U_T = r + mu s, U_P = lambda + r beta' +
/// mu beta c, integrated over 0 < r < 1: int r U_T^2 = 1/4 + 2/3 mu s + 1/2 mu^2 s^2,
/// int r U_T = 1/3 + 1/2 mu s, int r^2 U_T = 1/4 + 1/3 mu s.

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace rotorsweep::test {

struct TextbookFlapCase {
  double gamma = 6.0, p = 1.0, mu = 0.0;
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;  ///< rad
  double lambda_u = 0.0;                              ///< uniform inflow
  double lambda0 = 0.0, kx = 0.0, ky = 0.0;           ///< linear part lambda0 (kx r c + ky r s)
};

struct TextbookFlapSolution {
  double mean = 0.0;             ///< beta0, rad
  std::array<double, 4> cos{};   ///< beta_nc, n = 1..4, rad
  std::array<double, 4> sin{};   ///< beta_ns
  double CT_over_sigma_a = 0.0;  ///< <int_0^1 (1/2)(U_T^2 theta - U_T U_P) dr>
};

/// The periodic flap response and its mean thrust. RK4 with `steps` per rev: the global
/// error is ~ (2 pi / steps)^4, 1e-12 of the response at the default.
inline TextbookFlapSolution solve_textbook_flap(const TextbookFlapCase& k, int steps = 4096) {
  const double g8 = k.gamma / 8.0, mu = k.mu;
  auto rhs = [&](double psi, const std::array<double, 2>& y, bool forced) {
    const double s = std::sin(psi), c = std::cos(psi);
    const double th = k.theta0 + k.theta1c * c + k.theta1s * s;
    const double damp = g8 * (1.0 + 4.0 / 3.0 * mu * s);
    const double stiff = k.p * k.p + g8 * (4.0 / 3.0 * mu * c + mu * mu * std::sin(2.0 * psi));
    double f = 0.0;
    if (forced)
      f = g8 * (th * (1.0 + 8.0 / 3.0 * mu * s + 2.0 * mu * mu * s * s) -
                k.lambda_u * (4.0 / 3.0 + 2.0 * mu * s) -
                k.lambda0 * (k.kx * c + k.ky * s) * (1.0 + 4.0 / 3.0 * mu * s));
    return std::array<double, 2>{y[1], f - damp * y[1] - stiff * y[0]};
  };
  const double h = 2.0 * std::numbers::pi / steps;
  auto step = [&](double t, std::array<double, 2>& y, bool forced) {
    const auto k1 = rhs(t, y, forced);
    const auto k2 = rhs(t + h / 2, {y[0] + h / 2 * k1[0], y[1] + h / 2 * k1[1]}, forced);
    const auto k3 = rhs(t + h / 2, {y[0] + h / 2 * k2[0], y[1] + h / 2 * k2[1]}, forced);
    const auto k4 = rhs(t + h, {y[0] + h * k3[0], y[1] + h * k3[1]}, forced);
    for (int j = 0; j < 2; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  };
  // Monodromy Phi and the forced response from rest x_p; periodic x0 = (I - Phi)^-1 x_p.
  double phi[2][2];
  for (int col = 0; col < 2; ++col) {
    std::array<double, 2> y{col == 0 ? 1.0 : 0.0, col == 1 ? 1.0 : 0.0};
    for (int i = 0; i < steps; ++i) step(i * h, y, false);
    phi[0][col] = y[0];
    phi[1][col] = y[1];
  }
  std::array<double, 2> xp{0.0, 0.0};
  for (int i = 0; i < steps; ++i) step(i * h, xp, true);
  const double a = 1.0 - phi[0][0], b = -phi[0][1], c = -phi[1][0], d = 1.0 - phi[1][1];
  const double det = a * d - b * c;
  std::array<double, 2> y{(d * xp[0] - b * xp[1]) / det, (-c * xp[0] + a * xp[1]) / det};

  TextbookFlapSolution out;
  for (int i = 0; i < steps; ++i) {
    const double psi = i * h, s = std::sin(psi), cs = std::cos(psi);
    out.mean += y[0] / steps;
    for (int n = 1; n <= 4; ++n) {
      out.cos[n - 1] += 2.0 * y[0] * std::cos(n * psi) / steps;
      out.sin[n - 1] += 2.0 * y[0] * std::sin(n * psi) / steps;
    }
    const double th = k.theta0 + k.theta1c * cs + k.theta1s * s;
    // int_0^1 U_T^2 = 1/3 + mu s + mu^2 s^2, int U_T = 1/2 + mu s, int r U_T = 1/3 + mu s / 2.
    const double fz =
        0.5 * (th * (1.0 / 3.0 + mu * s + mu * mu * s * s) - k.lambda_u * (0.5 + mu * s) -
               (k.lambda0 * (k.kx * cs + k.ky * s) + y[1]) * (1.0 / 3.0 + 0.5 * mu * s) -
               mu * y[0] * cs * (0.5 + mu * s));
    out.CT_over_sigma_a += fz / steps;
    step(psi, y, true);
  }
  return out;
}

}  // namespace rotorsweep::test
