/// Flap stability of the rigid blade against REFERENCE section 2 (grade A: exact).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "tests/physics/JobFixture.hpp"
#include "tests/physics/Rk4Monodromy2.hpp"
#include "tests/physics/TextbookFlap.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi;

// Hover: s = -gamma/16 +- i sqrt(p^2 - (gamma/16)^2) exactly; the eigen-analysis of the
// linear constant-coefficient system reproduces it to roundoff (1e-12), the Floquet analysis
// to its documented accuracy (Magnus product of the harmonic-balance Jacobians, 1e-10 in
// sigma; measured up to 1.7e-10 here), hence 1e-12 and 1e-9.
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
        const double tol = std::string(method) == "eigen" ? 1e-12 : 1e-9;
        EXPECT_NEAR(m.at("sigma").get<double>(), sigma, tol) << method << " p=" << p;
        // The physical frequency (> 1/2 rev for p = 1.15), not the principal value.
        EXPECT_NEAR(m.at("frequency_per_rev").get<double>(), omega, tol)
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
  return multipliers2(rk4_monodromy2(f, 20000), det);
}

// Forward flight: the engine's Floquet exponents match the independent integration for mu
// from 0 to 1.6, through the onset of the flap instability (gamma = 6: between mu = 1.2 and
// 1.4). RK4 with 20000 steps/rev has a global error ~ (h^4) ~ 1e-13; the engine's Floquet
// exponents are accurate to ~1e-10 (measured up to 3e-11 here), so 1e-9 on sigma and on the
// frequency.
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
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(engine[i], reference[i], 1e-9) << "mu=" << mu;
    // Frequencies: the engine's (resolved) frequency agrees with arg(Lambda)/2pi modulo 1/2.
    if (std::abs(lam[0].imag()) > 1e-9) {
      const double f_ref = std::abs(std::arg(lam[0])) / (2 * kPi);
      const double f_eng = r.at("damping").at("modes")[0].at("frequency_per_rev").get<double>();
      const double d = std::remainder(f_eng - f_ref, 1.0);
      const double d2 = std::remainder(f_eng + f_ref, 1.0);
      EXPECT_LT(std::min(std::abs(d), std::abs(d2)), 1e-9) << "mu=" << mu;
    }
    const double max_sigma = std::max(reference[0], reference[1]);
    (max_sigma > 0 ? saw_unstable : saw_stable) = true;
    EXPECT_EQ(engine[1] > 0, max_sigma > 0) << "stability verdict differs at mu=" << mu;
  }
  EXPECT_TRUE(saw_stable);
  EXPECT_TRUE(saw_unstable) << "the sweep must include the onset of the instability";
}

// Forced response in forward flight with collective and cyclic pitch against Johnson's flap
// equation with its pitch and inflow forcing (TextbookFlap.hpp, integrated independently).
// The textbook strip theory takes the angle of attack at the feathering axis, so the job
// turns the three-quarter-chord pitch-rate lift off (`aero.pitch_rate_lift: false`); with it
// on, the cyclic pitch rate adds (gamma/2) theta' d34 int r U_T dr to the forcing and the
// response differs by ~1e-3 rad, which the second half shows. The problem is linear with
// smooth coefficients, so the engine's harmonic balance converges spectrally (measured
// agreement 4e-15 rad at mu = 0.15); the RK4 reference's global error is ~ (2 pi / 4096)^4 ~
// 5e-12 of the response, so 1e-10 rad bounds the difference, and 1e-12 the thrust.
TEST(ForwardFlightFlap, CyclicPitchResponseIsJohnsonsFlapEquation) {
  constexpr double kDeg = kPi / 180.0;
  for (double mu : {0.15, 0.35}) {
    TextbookFlapCase k;
    k.gamma = 6.0;
    k.p = 1.08;
    k.mu = mu;
    k.theta0 = 7.0 * kDeg;
    k.theta1c = 1.5 * kDeg;
    k.theta1s = -4.0 * kDeg;
    k.lambda_u = 0.03;  // the fixture's constant inflow
    const TextbookFlapSolution ref = solve_textbook_flap(k);
    auto spec = textbook_flap_job(k.gamma, k.p, mu);
    spec["analysis"] = "response";
    spec["trim"]["controls_deg"] = {{"theta0", 7.0}, {"theta1c", 1.5}, {"theta1s", -4.0}};
    spec["aero"]["pitch_rate_lift"] = false;
    const auto r = run_ok(spec);
    const auto& h = r.at("response").at("harmonics").at("flap_deg");
    const double tol = 1e-10 / kDeg;
    EXPECT_NEAR(h.at("mean").get<double>(), ref.mean / kDeg, tol) << "mu=" << mu;
    for (int n = 1; n <= 4; ++n) {
      EXPECT_NEAR(h.at("cos")[n - 1].get<double>(), ref.cos[n - 1] / kDeg, tol) << n;
      EXPECT_NEAR(h.at("sin")[n - 1].get<double>(), ref.sin[n - 1] / kDeg, tol) << n;
    }
    // Thrust of the same strip theory: CT = sigma a <int F_z dr>.
    EXPECT_NEAR(r.at("trim").at("CT").get<double>(), 0.07 * 2 * kPi * ref.CT_over_sigma_a, 1e-12)
        << "mu=" << mu;

    // The default (pitch-rate lift on) is a different model: its 1/rev flapping moves.
    spec["aero"]["pitch_rate_lift"] = true;
    const auto with = run_ok(spec);
    const auto& g = with.at("response").at("harmonics").at("flap_deg");
    const double d = std::hypot(g.at("cos")[0].get<double>() - ref.cos[0] / kDeg,
                                g.at("sin")[0].get<double>() - ref.sin[0] / kDeg);
    EXPECT_GT(d, 1e-4 / kDeg) << "pitch-rate lift has no effect at mu=" << mu;
  }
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
