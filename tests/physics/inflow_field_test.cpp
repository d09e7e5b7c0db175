/// The induced velocity field the blade sees: algebraic inflow models against the formulas of
/// REFERENCE section 8 (linear inflow; grade M, the formulas as commonly quoted: Drees 1949,
/// Coleman et al. NACA R-1227, Pitt & Peters 1981, White & Blake 1979, Howlett 1981) and
/// Glauert's momentum theory with shaft tilt (Johnson, Helicopter Theory, section 4.1:
/// lambda = mu tan alpha_s + lambda_i, lambda_i = CT / (2 sqrt(mu^2 + lambda^2))), all
/// written and solved here; and one end-to-end job whose flapping and thrust are those of the
/// textbook flap equation driven by the Drees field (validation).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/inflow/AlgebraicInflow.hpp"
#include "tests/physics/JobFixture.hpp"
#include "tests/physics/TextbookFlap.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kPi = std::numbers::pi, kDeg = kPi / 180.0;

/// Glauert's lambda_i for CT, mu, alpha_s by bisection (independent of the engine's Newton).
double glauert(double CT, double mu, double alpha_s) {
  const double lc = mu * std::tan(alpha_s);
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double li = 0.5 * (lo + hi);
    (2.0 * li * std::hypot(mu, lc + li) > CT ? hi : lo) = li;
  }
  return 0.5 * (lo + hi);
}

/// The first-harmonic gradients of REFERENCE section 8 for the total inflow lambda.
void reference_gradients(inflow::LinearModel m, double mu, double lambda, double& kx, double& ky) {
  const double chi = std::atan(mu / lambda);
  ky = 0.0;
  switch (m) {
    case inflow::LinearModel::kDrees:
      kx = (4.0 / 3.0) * (1.0 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi);
      ky = -2.0 * mu;
      break;
    case inflow::LinearModel::kColeman:
      kx = std::tan(chi / 2.0);
      break;
    case inflow::LinearModel::kPittPeters:
      kx = (15.0 * kPi / 23.0) * std::tan(chi / 2.0);
      break;
    case inflow::LinearModel::kWhiteBlake:
      kx = std::sqrt(2.0) * std::sin(chi);
      break;
    case inflow::LinearModel::kHowlett:
      kx = std::sin(chi) * std::sin(chi);
      break;
  }
}

TEST(InflowField, LinearInflowIsTheReferenceDistribution) {
  const inflow::LinearModel models[] = {
      inflow::LinearModel::kDrees, inflow::LinearModel::kColeman, inflow::LinearModel::kPittPeters,
      inflow::LinearModel::kWhiteBlake, inflow::LinearModel::kHowlett};
  for (const auto model : models) {
    for (double mu : {0.05, 0.2, 0.4}) {
      for (double alpha_deg : {0.0, 4.0, -3.0}) {  // lambda > 0: chi < 90 deg
        inflow::InflowParams p;
        p.kind = inflow::InflowKind::kLinear;
        p.linear_model = model;
        const double a = alpha_deg * kDeg, li = 0.03;
        const inflow::AlgebraicInflow in(p, mu, a);
        const double lam = mu * std::tan(a) + li;
        double kx = 0.0, ky = 0.0;
        reference_gradients(model, mu, lam, kx, ky);
        for (double r : {0.2, 0.7, 1.0})
          for (double psi_deg : {0.0, 37.0, 90.0, 180.0, 250.0}) {
            const double psi = psi_deg * kDeg;
            const double want =
                mu * std::tan(a) + li * (1.0 + kx * r * std::cos(psi) + ky * r * std::sin(psi));
            EXPECT_NEAR(in.lambda(r, psi, li), want, 1e-15)
                << static_cast<int>(model) << " mu=" << mu << " alpha=" << alpha_deg;
          }
      }
    }
  }
  // The field is fore-aft asymmetric as the wake skews: Drees at mu = 0.2 takes more inflow
  // at the rear of the disk (psi = 0) than at the front.
  inflow::InflowParams p;
  p.kind = inflow::InflowKind::kLinear;
  const inflow::AlgebraicInflow in(p, 0.2, 0.0);
  EXPECT_GT(in.lambda(1.0, 0.0, 0.01), 1.5 * in.lambda(1.0, kPi, 0.01));
}

// Momentum theory with shaft tilt: the engine's lambda_i solves Glauert's equation to
// roundoff (1e-14 of the ~1e-2 values) for CT from 1e-3 to 1.2e-2, forward and aft tilt.
TEST(InflowField, ShaftTiltedMomentumInflowIsGlauerts) {
  inflow::InflowParams p;  // uniform
  for (double mu : {0.0, 0.1, 0.3}) {
    for (double alpha_deg : {0.0, 5.0, -8.0}) {
      const inflow::AlgebraicInflow in(p, mu, alpha_deg * kDeg);
      for (double CT : {0.001, 0.005, 0.012}) {
        const double li = in.momentum_lambda_i(CT);
        EXPECT_NEAR(li, glauert(CT, mu, alpha_deg * kDeg), 1e-14)
            << "mu=" << mu << " alpha=" << alpha_deg << " CT=" << CT;
        EXPECT_NEAR(in.lambda(0.5, 1.0, li), mu * std::tan(alpha_deg * kDeg) + li, 1e-16);
      }
    }
  }
  // Hover: lambda_i = sqrt(CT / 2) exactly.
  const inflow::AlgebraicInflow hover(p, 0.0, 0.0);
  EXPECT_NEAR(hover.momentum_lambda_i(0.008), std::sqrt(0.004), 1e-16);
}

// End to end: the textbook flap-only blade in a Drees linear inflow with shaft tilt, fixed
// controls. The test solves the coupled problem itself: flap equation with the inflow forcing
// lambda_u = mu tan alpha_s + lambda_i and the gradients kx, ky of REFERENCE section 8
// (TextbookFlap.hpp), its thrust CT = sigma a <int F_z dr>, and lambda_i = Glauert(CT),
// iterated to a fixed point. The engine's lambda_i, CT and flapping must be the same. The
// job's trim tolerance is 1e-12 (the momentum equation is one of its residuals); tolerances
// as the cyclic-pitch response test: 1e-10 rad on the flapping (RK4 reference ~5e-12,
// spectral harmonic balance), 1e-11 on CT and lambda_i.
TEST(InflowField, TextbookBladeInDreesInflowWithShaftTilt) {
  const double gamma = 6.0, p = 1.05, mu = 0.25, alpha_s = -3.0 * kDeg, sa = 0.07 * 2 * kPi;
  TextbookFlapCase k;
  k.gamma = gamma;
  k.p = p;
  k.mu = mu;
  k.theta0 = 8.0 * kDeg;
  k.theta1c = 1.0 * kDeg;
  k.theta1s = -3.0 * kDeg;
  double li = 0.01;
  TextbookFlapSolution sol;
  for (int it = 0; it < 60; ++it) {
    const double lam = mu * std::tan(alpha_s) + li;
    k.lambda_u = lam;
    k.lambda0 = li;
    reference_gradients(inflow::LinearModel::kDrees, mu, lam, k.kx, k.ky);
    sol = solve_textbook_flap(k);
    li = glauert(sa * sol.CT_over_sigma_a, mu, alpha_s);
  }
  auto spec = textbook_flap_job(gamma, p, mu);
  spec["analysis"] = "response";
  spec["inflow"] = {{"model", "linear"}, {"linear_model", "drees"}};
  spec["condition"]["shaft_angle_deg"] = -3.0;
  spec["trim"]["controls_deg"] = {{"theta0", 8.0}, {"theta1c", 1.0}, {"theta1s", -3.0}};
  spec["aero"]["pitch_rate_lift"] = false;
  spec["trim"]["tolerance"] = 1e-12;
  const auto r = run_ok(spec);
  const auto& t = r.at("trim");
  EXPECT_NEAR(t.at("lambda_i").get<double>(), li, 1e-11);
  EXPECT_NEAR(t.at("CT").get<double>(), sa * sol.CT_over_sigma_a, 1e-11);
  EXPECT_NEAR(t.at("lambda_mean").get<double>(), mu * std::tan(alpha_s) + li, 1e-11);
  const auto& h = r.at("response").at("harmonics").at("flap_deg");
  const double tol = 1e-10 / kDeg;
  EXPECT_NEAR(h.at("mean").get<double>(), sol.mean / kDeg, tol);
  for (int n = 1; n <= 4; ++n) {
    EXPECT_NEAR(h.at("cos")[n - 1].get<double>(), sol.cos[n - 1] / kDeg, tol) << n;
    EXPECT_NEAR(h.at("sin")[n - 1].get<double>(), sol.sin[n - 1] / kDeg, tol) << n;
  }
  // The gradients matter here: without them (uniform inflow) the lateral flapping differs.
  TextbookFlapCase u = k;
  u.kx = u.ky = 0.0;
  EXPECT_GT(std::abs(solve_textbook_flap(u).cos[0] - sol.cos[0]), 1e-4);
}

}  // namespace
}  // namespace rotorsweep::test
