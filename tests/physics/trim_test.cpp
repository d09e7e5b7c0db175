/// Trim against closed-form blade-element / momentum theory.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

nlohmann::json articulated_job(double mu, double CT) {
  nlohmann::json j = textbook_flap_job(6.0, 1.0, mu);
  j["analysis"] = "response";
  j["inflow"] = {{"model", "uniform"}};
  j["condition"]["CT"] = CT;
  j["trim"] = {{"type", "wind_tunnel"}};
  j["rotor"]["airfoil"]["cd0"] = 0.01;
  // The textbook strip theory takes the angle of attack at the feathering axis (no
  // pitch-rate lift from the cyclic pitch rate).
  j["aero"]["pitch_rate_lift"] = false;
  return j;
}

// Hover, uniform inflow, small angles: momentum theory gives lambda = sqrt(CT/2) and blade
// element theory CT = (sigma a / 2)(theta0/3 - lambda/2), both exact for this model (no twist,
// no cutout, B = 1), so the trim must reproduce them to the trim tolerance (default 1e-8 on
// the residuals; the unknowns are O(1) multiples of them).
TEST(WindTunnelTrim, HoverMatchesMomentumAndBladeElementTheory) {
  const double CT = 0.005, sa = 0.07 * 2 * std::numbers::pi;
  const auto r = run_ok(articulated_job(0.0, CT));
  const auto& t = r.at("trim");
  const double lambda = std::sqrt(CT / 2.0);
  EXPECT_NEAR(t.at("lambda_mean").get<double>(), lambda, 1e-8);
  EXPECT_NEAR(t.at("CT").get<double>(), CT, 1e-8);
  EXPECT_NEAR(t.at("controls_deg").at("theta0").get<double>() * kDeg,
              3.0 * (2.0 * CT / sa + t.at("lambda_mean").get<double>() / 2.0), 1e-9);
  // Coning: beta0 = gamma (theta0/8 - lambda/6) for p = 1.
  const double th0 = t.at("controls_deg").at("theta0").get<double>() * kDeg;
  EXPECT_NEAR(t.at("flapping_deg").at("beta0").get<double>() * kDeg,
              6.0 * (th0 / 8.0 - lambda / 6.0), 1e-9);
}

void check_first_harmonic_trim(const nlohmann::json& r, const std::string& method);

// mu = 0.1: the classical first-harmonic wind-tunnel trim of a centrally hinged blade with
// zero tip-path-plane tilt (Johnson, Helicopter Theory, 1980, sections 5.2-5.4; Bramwell,
// Helicopter Dynamics, ch. 3): with lambda from the engine's momentum solution,
//   CT / (sigma a / 2) = theta0 (1/3 + mu^2/2) + mu theta1s / 2 - lambda / 2
//   theta1s = -(8/3) mu (theta0 - 3 lambda / 4) / (1 + 3 mu^2 / 2)
//   beta0 = gamma [theta0 (1 + mu^2) / 8 + mu theta1s / 6 - lambda / 6]
//   theta1c = (4/3) mu beta0 / (1 + mu^2 / 2)
// The closed form truncates the flapping at the first harmonic; the neglected 2/rev
// flapping beta2 feeds back into the 1/rev balance through the mu sin psi and mu cos psi
// terms, so its error is bounded by about 2 mu |beta2|, with beta2 taken from the engine's
// own periodic response. That bound is the tolerance.
// Both periodic methods (harmonic balance by default, and shooting) are held to it.
TEST(WindTunnelTrim, MatchesClassicalFirstHarmonicTrimAtMu01) {
  for (const char* method : {"harmonic_balance", "shooting"}) {
    SCOPED_TRACE(method);
    auto spec = articulated_job(0.1, 0.005);
    spec["numerics"]["periodic_method"] = method;
    check_first_harmonic_trim(run_ok(spec), method);
  }
}

void check_first_harmonic_trim(const nlohmann::json& r, const std::string& method) {
  const double mu = 0.1, CT = 0.005, gamma = 6.0, sa = 0.07 * 2 * std::numbers::pi;
  const auto& t = r.at("trim");
  ASSERT_TRUE(t.at("converged").get<bool>());
  ASSERT_EQ(t.at("method"), method);
  // The converged trim meets its targets, and its orbit is periodic: exactly so for the
  // balance (whose dropped harmonics are below 1e-7 rad), to 1e-7 for shooting.
  EXPECT_NEAR(t.at("CT").get<double>(), CT, 1e-9);
  EXPECT_NEAR(t.at("flapping_deg").at("beta1c").get<double>() * kDeg, 0.0, 1e-8);
  EXPECT_NEAR(t.at("flapping_deg").at("beta1s").get<double>() * kDeg, 0.0, 1e-8);
  if (method == "shooting")
    EXPECT_LT(t.at("periodicity_defect").get<double>(), 1e-7);
  else
    EXPECT_LT(t.at("harmonic_balance").at("truncation").get<double>(), 1e-7);

  const double lam = t.at("lambda_mean").get<double>();
  const double a = 1.0 / 3.0 + mu * mu / 2.0;
  const double k = -(8.0 / 3.0) * mu / (1.0 + 1.5 * mu * mu);
  const double th0 = (2.0 * CT / sa + lam / 2.0 + (mu / 2.0) * k * 0.75 * lam) / (a + mu / 2.0 * k);
  const double th1s = k * (th0 - 0.75 * lam);
  const double b0 = gamma * (th0 / 8.0 * (1.0 + mu * mu) + mu * th1s / 6.0 - lam / 6.0);
  const double th1c = (4.0 / 3.0) * mu * b0 / (1.0 + mu * mu / 2.0);

  const auto& h = r.at("response").at("harmonics").at("flap_deg");
  const double beta2 =
      std::hypot(h.at("cos")[1].get<double>(), h.at("sin")[1].get<double>()) * kDeg;
  ASSERT_GT(beta2, 0.0);
  const double tol = 2.0 * mu * beta2;
  EXPECT_LT(tol, 2e-4) << "truncation bound unexpectedly large";
  const auto& c = t.at("controls_deg");
  EXPECT_NEAR(c.at("theta0").get<double>() * kDeg, th0, tol);
  EXPECT_NEAR(c.at("theta1s").get<double>() * kDeg, th1s, tol);
  EXPECT_NEAR(c.at("theta1c").get<double>() * kDeg, th1c, tol);
  EXPECT_NEAR(t.at("flapping_deg").at("beta0").get<double>() * kDeg, b0, tol);
  // And the sign conventions: aft-tilting thrust needs forward (negative) theta1s, and the
  // coning-induced lateral flapping is cancelled by positive theta1c (Johnson's convention).
  EXPECT_LT(c.at("theta1s").get<double>(), 0.0);
  EXPECT_GT(c.at("theta1c").get<double>(), 0.0);
}

// Momentum consistency in forward flight: lambda_i = CT / (2 sqrt(mu^2 + lambda^2)).
TEST(WindTunnelTrim, UniformInflowSatisfiesGlauert) {
  const auto r = run_ok(load_example("soft_inplane_mu03.job.json"));
  const auto& t = r.at("trim");
  const double mu = 0.3, CT = t.at("CT").get<double>();
  const double lam = t.at("lambda_mean").get<double>();
  // Residuals converge to the trim tolerance (1e-8).
  EXPECT_NEAR(t.at("lambda_i").get<double>(), CT / (2.0 * std::hypot(mu, lam)), 1e-8);
  EXPECT_NEAR(CT, 0.005, 1e-8);
}

}  // namespace
}  // namespace rotorsweep::test
