/// \file peters_he_inflow_test.cpp
/// The Peters-He wake as an inflow model (inflow::PetersHeInflow) and on the rotor.
///
/// Validation: the pressure forcing of a known loading against its closed-form
/// coefficients; the one-state hover model against its closed form (the Galerkin value
/// derived in PetersHeMatrices.hpp: V_T alpha / Gamma_11 = tau / 2 with nu0 = sqrt(3) alpha,
/// i.e. nu0^2 = (9/16) CT, 9/8 of momentum theory's CT / 2: the elliptic (0,1) pressure's
/// nu-weighted mean inflow) with the blade-element thrust of the textbook blade
/// (REFERENCE section 2); in hover, rotating the loading rotates the steady inflow (the
/// wake is axisymmetric).
/// Consistency: the precomputed gain equals the closed form; a forward-flight trim and
/// Floquet analysis with every blade simulated converge. (Convergence of the steady inflow
/// with harmonics and radial terms is not tested: on the textbook rotor it is slow and not
/// monotone, see engine/DESIGN.md.)

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/Units.hpp"
#include "engine/inflow/PetersHeInflow.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

using inflow::InflowForcing;
using inflow::PetersHeInflow;
constexpr double kPi = std::numbers::pi;

TEST(PetersHeInflow, PrecomputedGainEqualsClosedForm) {
  const PetersHeInflow ph(6, 0.2, 0.0);
  for (double X : {0.0, 0.25, 0.9})
    EXPECT_LT((ph.gain(X) - inflow::peters_he_gain(ph.terms(), X)).norm(), 1e-14) << X;
  for (int i = 0; i < ph.num_states(); ++i)
    EXPECT_NEAR(ph.shape(i, 0.63), inflow::peters_he_shape(ph.terms()[i].n, ph.terms()[i].m, 0.63),
                1e-13);
}

// A loading L(r, psi) = r (1 + 0.3 cos psi + 0.2 sin 2 psi) on Q blade azimuths (Q = 64,
// exact for these harmonics), 32-point Gauss in r: tau_n^m = (1 / pi) sum_q int L phi cos mpsi
// (1 / 2 pi for m = 0) equals Q / pi * int r phi_n^m dr times the harmonic's amplitude (x Q / 2
// for a cosine, Q for the mean with the 1 / 2 pi).
TEST(PetersHeInflow, PressureForcingOfAKnownLoading) {
  const PetersHeInflow ph(3, 0.0, 0.0);
  InflowForcing F;
  const int Q = 64, R = 32;
  std::vector<double> x, w;
  {  // Gauss-Legendre on [0, 1] by Newton (independent of the engine's rule).
    x.resize(R);
    w.resize(R);
    for (int i = 0; i < R; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (R + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= R; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = R * (z * p1 - p0) / (z * z - 1.0);
        z -= p1 / dp;
      }
      x[i] = 0.5 * (1.0 + z);
      w[i] = 1.0 / ((1.0 - z * z) * dp * dp);
    }
  }
  for (int q = 0; q < Q; ++q) {
    const double psi = 2.0 * kPi * q / Q;
    for (int i = 0; i < R; ++i)
      ph.add_station(x[i], psi,
                     w[i] * x[i] * (1.0 + 0.3 * std::cos(psi) + 0.2 * std::sin(2.0 * psi)), F);
  }
  for (int i = 0; i < ph.num_states(); ++i) {
    const auto& t = ph.terms()[i];
    double moment = 0.0;  // int r phi dr
    for (int k = 0; k < R; ++k) moment += w[k] * x[k] * ph.shape(i, x[k]);
    double amp = 0.0;
    if (t.m == 0) amp = Q / (2.0 * kPi);
    if (t.m == 1 && !t.sine) amp = 0.3 * Q / (2.0 * kPi);
    if (t.m == 2 && t.sine) amp = 0.2 * Q / (2.0 * kPi);
    EXPECT_NEAR(F.tau[i], amp * moment, 1e-12) << t.m << "," << t.n << (t.sine ? "s" : "c");
  }
}

// Hover, axisymmetric wake: a loading rotated by delta gives the steady inflow rotated by
// delta (lambda'(r, psi) = lambda(r, psi - delta)). Steady states: L tau / (2 V) with V from
// the uniform part, solved by fixed-point iteration on nu0.
TEST(PetersHeInflow, RotatingTheLoadingRotatesTheInflow) {
  const PetersHeInflow ph(4, 0.0, 0.0);
  auto steady = [&](double delta) {
    InflowForcing F;
    const int Q = 48;
    for (int q = 0; q < Q; ++q) {
      const double psi = 2.0 * kPi * q / Q;
      for (double r : {0.3, 0.55, 0.8, 0.95})
        ph.add_station(
            r, psi,
            0.004 * r * (1.0 + 0.4 * std::cos(psi - delta) + 0.25 * std::sin(3.0 * (psi - delta))),
            F);
    }
    Eigen::VectorXd s = Eigen::VectorXd::Constant(ph.num_states(), 0.0);
    s(0) = 0.05;
    Eigen::VectorXd sd(ph.num_states());
    for (int it = 0; it < 20000; ++it) {  // pseudo-time to the steady state
      ph.derivative(F, s.data(), sd.data());
      s += 0.05 * sd;
      if (sd.norm() < 1e-15) break;
    }
    return s;
  };
  const double delta = 0.7;
  const Eigen::VectorXd a = steady(0.0), b = steady(delta);
  for (double r : {0.2, 0.6, 0.9})
    for (double psi : {0.0, 1.0, 2.5, 4.0})
      EXPECT_NEAR(ph.lambda(r, psi, b.data()), ph.lambda(r, psi - delta, a.data()), 1e-12)
          << r << " " << psi;
}

nlohmann::json textbook_peters_he(int harmonics, double theta_deg) {
  auto job = textbook_flap_job(6.0, 1.1, 0.0);
  job["inflow"] = {{"model", "peters_he"}, {"harmonics", harmonics}};
  job["aero"]["stations"] = 10;
  job["trim"]["controls_deg"]["theta0"] = theta_deg;
  job["analysis"] = "trim";
  job["numerics"] = {{"periodic_tolerance", 1e-12}};
  return job;
}

// One state in hover: nu0^2 = (9/16) CT with the blade-element thrust of uniform inflow
// CT = (sigma a / 2)(theta / 3 - nu0 / 2): (9/16)(sa / 2)(theta / 3 - nu / 2) = nu^2.
TEST(PetersHeInflow, OneStateHoverClosedForm) {
  const double theta = 8.0, sa = 0.07 * 2.0 * kPi, th = units::deg(theta);
  const auto r = run_ok(textbook_peters_he(0, theta));
  ASSERT_EQ(r.at("status"), "ok");
  const double a = 1.0, b = (9.0 / 16.0) * (sa / 4.0), c = -(9.0 / 16.0) * (sa / 2.0) * th / 3.0;
  const double nu = (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  EXPECT_NEAR(r["trim"]["lambda_mean"].get<double>(), nu, 1e-10);
  EXPECT_NEAR(r["trim"]["CT"].get<double>(), (16.0 / 9.0) * nu * nu, 1e-10);
}

// Consistency: the rigid flap-lag rotor at mu = 0.3 trims and its N-blade Floquet analysis
// converges with the 6-state wake; 4 x 2 pairs + 6 inflow states.
TEST(PetersHeInflow, ForwardFlightTrimAndFloquetConverge) {
  auto job = load_example("soft_inplane_mu03.job.json");
  job["rotor"]["blade"]["dofs"] = {"flap", "lag"};
  job["inflow"] = {{"model", "peters_he"}, {"harmonics", 2}};
  job["numerics"] = {{"balance_harmonics", 16}};  // fixed H: a fast test (truncation not checked)
  const auto r = run_ok(job);
  ASSERT_EQ(r.at("status"), "ok");
  EXPECT_NEAR(r["trim"]["CT"].get<double>(), 0.005, 1e-8);
  int states = 0;
  for (const auto& m : r["damping"]["modes"])
    states += m["multiplier_im"].get<double>() != 0.0 ? 2 : 1;
  EXPECT_EQ(states, 4 * 4 + 6);
  EXPECT_EQ(r["inflow"]["states"].size(), 6u);
  for (const char* l : {"flap1", "lag1"}) EXPECT_LT(mode(r, l)["sigma"].get<double>(), 0.0) << l;
}

}  // namespace
}  // namespace rotorsweep::test
