/// Flap stability of the rigid blade against REFERENCE section 2 (grade A: exact).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Hover: s = -gamma/16 +- i sqrt(p^2 - (gamma/16)^2) exactly; the eigen-analysis of the
// linear constant-coefficient system reproduces it to roundoff, the Floquet analysis to the
// integration tolerance (rtol 1e-10), so 1e-6 (the bound) is conservative for both.
TEST(HoverFlap, ExponentsMatchClosedFormBothMethods) {
  for (double p : {1.0, 1.15}) {
    for (double gamma : {6.0, 8.0}) {
      const double sigma = -gamma / 16.0;
      const double omega = std::sqrt(p * p - sigma * sigma);
      for (const char* method : {"eigen", "floquet"}) {
        auto spec = textbook_flap_job(gamma, p, 0.0);
        spec["numerics"]["stability_method"] = method;
        const auto r = run_ok(spec);
        const auto m = mode(r, "flap1");
        EXPECT_NEAR(m.at("sigma").get<double>(), sigma, 1e-6) << method << " p=" << p;
        // The physical frequency (> 1/2 rev for p = 1.15), not the principal value.
        EXPECT_NEAR(m.at("frequency_per_rev").get<double>(), omega, 1e-6)
            << method << " p=" << p << " gamma=" << gamma;
        EXPECT_EQ(r.at("damping").at("method"), method);
      }
    }
  }
}

/// Monodromy of the textbook flap equation by classical RK4, written here independently of
/// the engine: beta'' + (g/8)(1 + 4/3 mu sin psi) beta' +
/// [p^2 + (g/8)(4/3 mu cos psi + mu^2 sin 2 psi)] beta = 0.
std::array<std::complex<double>, 2> textbook_multipliers(double g, double p, double mu,
                                                         double& det) {
  auto f = [&](double psi, const std::array<double, 2>& y) {
    const double c = (g / 8.0) * (1.0 + 4.0 / 3.0 * mu * std::sin(psi));
    const double k =
        p * p + (g / 8.0) * (4.0 / 3.0 * mu * std::cos(psi) + mu * mu * std::sin(2.0 * psi));
    return std::array<double, 2>{y[1], -c * y[1] - k * y[0]};
  };
  const int n = 20000;
  const double h = 2.0 * kPi / n;
  double phi[2][2];
  for (int col = 0; col < 2; ++col) {
    std::array<double, 2> y{col == 0 ? 1.0 : 0.0, col == 1 ? 1.0 : 0.0};
    for (int i = 0; i < n; ++i) {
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
  const double tr = phi[0][0] + phi[1][1];
  det = phi[0][0] * phi[1][1] - phi[0][1] * phi[1][0];
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr / 4.0 - det));
  return {tr / 2.0 + disc, tr / 2.0 - disc};
}

// Forward flight: the engine's Floquet exponents match the independent integration for mu
// from 0 to 1.6, through the onset of the flap instability (gamma = 6: between mu = 1.2 and
// 1.4). RK4 with 20000 steps/rev has a global error ~ (h^4) ~ 1e-13, the engine's CVODE
// rtol 1e-10, so 1e-5 (the bound) on sigma leaves a wide margin.
TEST(ForwardFlightFlap, FloquetMatchesIndependentIntegration) {
  const double gamma = 6.0, p = 1.0;
  bool saw_stable = false, saw_unstable = false;
  for (double mu : {0.0, 0.3, 0.6, 1.0, 1.2, 1.3, 1.4, 1.6}) {
    double det = 0.0;
    const auto lam = textbook_multipliers(gamma, p, mu, det);
    auto spec = textbook_flap_job(gamma, p, mu);
    spec["numerics"]["stability_method"] = "floquet";
    const auto r = run_ok(spec);
    // Liouville: det Phi = exp(integral of trace A) = exp(-gamma pi / 4) for every mu.
    EXPECT_NEAR(r.at("damping").at("determinant").get<double>(), std::exp(-gamma * kPi / 4.0), 1e-9)
        << "mu=" << mu;
    EXPECT_NEAR(det, std::exp(-gamma * kPi / 4.0), 1e-9);
    // Exponents: expand the engine's modes (a complex pair is reported once) and compare
    // the sorted real parts.
    std::vector<double> engine, reference;
    for (const auto& m : r.at("damping").at("modes")) {
      const std::complex<double> z(m.at("multiplier_re").get<double>(),
                                   m.at("multiplier_im").get<double>());
      engine.push_back(m.at("sigma").get<double>());
      if (std::abs(z.imag()) > 1e-12) engine.push_back(m.at("sigma").get<double>());
      EXPECT_NEAR(m.at("sigma").get<double>(), std::log(std::abs(z)) / (2 * kPi), 1e-12);
    }
    for (const auto& l : lam) reference.push_back(std::log(std::abs(l)) / (2 * kPi));
    std::sort(engine.begin(), engine.end());
    std::sort(reference.begin(), reference.end());
    ASSERT_EQ(engine.size(), 2u) << r.at("damping").dump();
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(engine[i], reference[i], 1e-5) << "mu=" << mu;
    // Frequencies: the engine's (resolved) frequency agrees with arg(Lambda)/2pi modulo 1/2.
    if (std::abs(lam[0].imag()) > 1e-9) {
      const double f_ref = std::abs(std::arg(lam[0])) / (2 * kPi);
      const double f_eng = r.at("damping").at("modes")[0].at("frequency_per_rev").get<double>();
      const double d = std::remainder(f_eng - f_ref, 1.0);
      const double d2 = std::remainder(f_eng + f_ref, 1.0);
      EXPECT_LT(std::min(std::abs(d), std::abs(d2)), 1e-5) << "mu=" << mu;
    }
    const double max_sigma = std::max(reference[0], reference[1]);
    (max_sigma > 0 ? saw_unstable : saw_stable) = true;
    EXPECT_EQ(engine[1] > 0, max_sigma > 0) << "stability verdict differs at mu=" << mu;
  }
  EXPECT_TRUE(saw_stable);
  EXPECT_TRUE(saw_unstable) << "the sweep must include the onset of the instability";
}

// In hover the flap-lag-torsion blade has constant coefficients: the eigenvalues of the
// Jacobian and the Floquet exponents of the same job (integrated over 2 pi) must agree to the
// integration tolerance; 1e-8 is the bound.
TEST(HoverFlapLagTorsion, EigenEqualsFloquet) {
  auto spec = load_example("soft_inplane_mu03.job.json");
  spec["condition"]["advance_ratio"] = 0.0;
  auto eigen = spec, floq = spec;
  eigen["numerics"]["stability_method"] = "eigen";
  floq["numerics"]["stability_method"] = "floquet";
  const auto re = run_ok(eigen), rf = run_ok(floq);
  ASSERT_EQ(re.at("damping").at("modes").size(), 3u);
  for (const char* label : {"flap1", "lag1", "torsion1"}) {
    const auto a = mode(re, label), b = mode(rf, label);
    EXPECT_NEAR(a.at("sigma").get<double>(), b.at("sigma").get<double>(), 1e-8) << label;
    EXPECT_NEAR(a.at("frequency_per_rev").get<double>(), b.at("frequency_per_rev").get<double>(),
                1e-8)
        << label;
  }
}

}  // namespace
}  // namespace rotorsweep::test
