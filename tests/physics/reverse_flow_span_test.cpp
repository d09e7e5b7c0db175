/// Reverse flow on the textbook flap blade (small angles, reverse_flow on) against the flap
/// equation with the reverse-flow integrals in closed form, integrated independently here.
///
/// With reverse flow the strip-theory flap moment is (gamma/2) int_0^1 r |U_T| (U_T theta -
/// U_P) dr, U_T = r + mu sin psi, U_P = lambda + r beta' + mu beta cos psi (Johnson,
/// Helicopter Theory, 1980, section 5.3 with the sign of the lift reversed where U_T < 0), so
/// the flap perturbation equation is
///   beta'' + (gamma/2) I_2 beta' + [p^2 + (gamma/2) mu cos psi I_1] beta = 0,
///   I_k = int_0^1 r^k |r + a| dr = 1/(k+2) + a/(k+1) + 2 r*^(k+2) / ((k+1)(k+2)),
/// a = mu sin psi, r* = -a the reverse-flow boundary (the last term only when 0 < r* < 1).
/// Without reverse flow this is REFERENCE section 2's equation (I_1 = 1/3 + a/2, I_2 = 1/4 +
/// a/3).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "tests/physics/JobFixture.hpp"
#include "tests/physics/Rk4Monodromy2.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// int_0^1 r^k |r + a| dr in closed form (k >= 0).
double abs_ut_moment(int k, double a) {
  const double whole = 1.0 / (k + 2) + a / (k + 1);
  if (a >= 0.0) return whole;
  if (a <= -1.0) return -whole;  // the whole blade in reverse flow
  const double rs = -a;
  return whole + 2.0 * std::pow(rs, k + 2) / ((k + 1) * (k + 2));
}

/// Characteristic exponents sigma (1/rev) of the reverse-flow flap equation: monodromy by
/// classical RK4 with `steps` per rev (even, so psi = pi, where the coefficients have a
/// third-derivative jump, is a step boundary; global error ~ (2 pi / steps)^4 ~ 1e-15).
std::array<double, 2> reverse_flow_flap_sigmas(double g, double p, double mu, int steps) {
  auto f = [&](double psi, const std::array<double, 2>& y) {
    const double a = mu * std::sin(psi);
    const double damp = 0.5 * g * abs_ut_moment(2, a);
    const double stiff = p * p + 0.5 * g * mu * std::cos(psi) * abs_ut_moment(1, a);
    return std::array<double, 2>{y[1], -damp * y[1] - stiff * y[0]};
  };
  double det = 0.0;
  const auto lam = multipliers2(rk4_monodromy2(f, steps), det);
  std::array<double, 2> s{std::log(std::abs(lam[0])) / (2 * kPi),
                          std::log(std::abs(lam[1])) / (2 * kPi)};
  std::sort(s.begin(), s.end());
  return s;
}

/// The engine's exponents, a complex pair counted twice, sorted.
std::vector<double> engine_sigmas(const nlohmann::json& r) {
  std::vector<double> out;
  for (const auto& m : r.at("damping").at("modes")) {
    out.push_back(m.at("sigma").get<double>());
    if (std::abs(m.at("multiplier_im").get<double>()) > 1e-12)
      out.push_back(m.at("sigma").get<double>());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The reference itself: RK4 at 20000 and 40000 steps agree (so its error is far below the
// tolerance below), and at mu = 0 its exponents are the hover closed form -gamma/16 (with
// gamma/16 < p, a complex pair: a check of I_2 = 1/4).
TEST(ReverseFlowFlap, ReferenceIsConverged) {
  const auto a = reverse_flow_flap_sigmas(12.0, 1.0, 0.5, 20000);
  const auto b = reverse_flow_flap_sigmas(12.0, 1.0, 0.5, 40000);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
  const auto h = reverse_flow_flap_sigmas(12.0, 1.0, 0.0, 2000);
  EXPECT_NEAR(h[0], -12.0 / 16.0, 1e-12);
}

// Defect 5 of issue 8: gamma 12, mu 0.5 with the default 12 stations gave sigma -1.020024
// against -1.019862: one Gauss rule across the kink of |U_T| at r* = -mu sin psi. The span
// integral is now split at r* (SpanQuadrature.hpp) and the integrand is a cubic in r on each
// side, which the 12- and 6-point Gauss rules integrate exactly, so the quadrature adds only
// roundoff. What remains is the Floquet analysis about the harmonic-balance orbit: its
// Jacobians are interpolated trigonometrically in azimuth, and the coefficients have a jump
// of the third derivative at psi = pi and 2 pi (the r*^3 and r*^4 terms), whose harmonics decay
// as n^-4: measured 4.0e-9 (mu 0.5) and 2.4e-8 (mu 0.8), hence 1e-7, 1600 times below the
// defect (1.6e-4) and 4 times above the larger measurement. The error estimate the engine
// reports with each mode must cover the actual error too.
TEST(ReverseFlowFlap, DefaultStationsResolveTheReverseFlowBoundary) {
  const double gamma = 12.0, p = 1.0;
  for (double mu : {0.5, 0.8}) {
    auto spec = textbook_flap_job(gamma, p, mu);
    spec["aero"]["reverse_flow"] = true;
    const auto r = run_ok(spec);
    const auto ref = reverse_flow_flap_sigmas(gamma, p, mu, 20000);
    const auto eng = engine_sigmas(r);
    ASSERT_EQ(eng.size(), 2u) << r.at("damping").dump();
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(eng[i], ref[i], 1e-7) << "mu=" << mu;
    for (const auto& m : r.at("damping").at("modes")) {
      const double s = m.at("sigma").get<double>();
      const double nearest = std::abs(s - ref[0]) < std::abs(s - ref[1]) ? ref[0] : ref[1];
      EXPECT_GE(m.at("sigma_error").get<double>(), std::abs(s - nearest)) << "mu=" << mu;
    }
  }
}

}  // namespace
}  // namespace rotorsweep::test
