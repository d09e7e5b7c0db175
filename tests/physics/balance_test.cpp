/// \file balance_test.cpp
/// Harmonic balance (the default periodic method) against Newton shooting on CVODE
/// integrations, which is independent of it: different discretisation (adaptive multistep
/// in time vs Fourier collocation), different Newton (KINSOL on the periodicity defect vs
/// dense Newton on all collocation equations) and a different monodromy (variational
/// integrations of the model vs the Magnus product of the interpolated Jacobian).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/jobs/JobSpec.hpp"
#include "engine/rotor/RotorTrim.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

nlohmann::json with_numerics(nlohmann::json spec, const nlohmann::json& numerics) {
  for (auto it = numerics.begin(); it != numerics.end(); ++it) spec["numerics"][it.key()] = *it;
  return spec;
}

double control(const nlohmann::json& r, const char* name) {
  return r.at("trim").at("controls_deg").at(name).get<double>();
}
double sigma(const nlohmann::json& r, const char* label) {
  return mode(r, label).at("sigma").get<double>();
}

struct Errors {
  double controls = 0.0;  ///< deg, max over theta0, theta1c, theta1s
  double sigma_lag = 0.0, sigma_flap = 0.0, sigma_torsion = 0.0;  ///< 1/rev
};
Errors errors(const nlohmann::json& a, const nlohmann::json& ref) {
  Errors e;
  for (const char* c : {"theta0", "theta1c", "theta1s"})
    e.controls = std::max(e.controls, std::abs(control(a, c) - control(ref, c)));
  e.sigma_lag = std::abs(sigma(a, "lag1") - sigma(ref, "lag1"));
  e.sigma_flap = std::abs(sigma(a, "flap1") - sigma(ref, "flap1"));
  e.sigma_torsion = std::abs(sigma(a, "torsion1") - sigma(ref, "torsion1"));
  return e;
}

// The seed-000 rigid soft-in-plane rotor at mu = 0.3 (exact kinematics and aerodynamics,
// reverse flow on the inboard retreating blade). The loads there are only once
// differentiable in azimuth where U_T changes sign, so the balance converges algebraically,
// and oversampling is what controls the aliasing error. With the defaults (H = 16, q = 3)
// it must agree with shooting (rtol 1e-10) to 1e-5 deg in the controls and 5e-6 /rev in
// the exponents (0.3 % of the lag damping, far below the differences between aerodynamic
// models); oversampling must reduce the error.
TEST(HarmonicBalance, AgreesWithShootingOnTheSoftInplaneRotor) {
  const auto spec = load_example("soft_inplane_mu03.job.json");
  const auto ref = run_ok(with_numerics(spec, {{"periodic_method", "shooting"}}));
  const auto hb = run_ok(spec);
  ASSERT_EQ(hb.at("trim").at("method"), "harmonic_balance");
  EXPECT_EQ(hb.at("trim").at("harmonic_balance").at("harmonics"), 16);
  const Errors e3 = errors(hb, ref);
  // Fixed oversampling (the aliasing tolerance out of the way) to see the convergence in q.
  auto fixed_q = [&](int q) {
    return with_numerics(spec, {{"balance_oversampling", q}, {"aliasing_tolerance", 1e-2}});
  };
  const Errors e1 = errors(run_ok(fixed_q(1)), ref);
  const Errors e7 = errors(run_ok(fixed_q(7)), ref);
  // Measured: q = 1: controls 2.1e-4 deg, sigma_lag 1.0e-5; q = 3: 2.4e-6, 1.3e-6;
  // q = 7: 4.6e-7, 6.4e-8, before the span integral was split at the reverse-flow boundary
  // (rotor/SpanQuadrature.hpp). Since, the stations no longer cross the boundary, the
  // exponents agree to ~1e-10 at every q (measured sigma_lag 7.9e-11, 1.1e-10, 9.3e-11: the
  // shooting reference's own accuracy at rtol 1e-10), so only the controls still show the
  // convergence in q.
  EXPECT_LT(e3.controls, 1e-5);
  EXPECT_LT(e3.sigma_lag, 5e-6);
  EXPECT_LT(e3.sigma_flap, 5e-6);
  EXPECT_LT(e3.sigma_torsion, 5e-6);
  EXPECT_GT(e1.controls, 3.0 * e3.controls);
  EXPECT_GT(e3.controls, 3.0 * e7.controls);
  // The damping summary counts the model evaluations of both parts.
  EXPECT_LT(hb.at("summary").at("rhs_evaluations").get<long>(),
            ref.at("summary").at("rhs_evaluations").get<long>() / 5);
}

// The balance orbit is the orbit the ODE integrates to: the response histories at the 72
// output azimuths agree with the shooting solution's to 2e-4 of each history's range
// (measured: flap 3e-6 of 4.7 deg, lag 1.8e-5 of 0.26 deg, torsion 1.4e-6 of 0.03 deg). The
// lag is the most sensitive: with 0.2 % critical damping it responds most to the aliasing
// error of the in-plane loads. The reported aliasing estimate bounds that error. (It was within
// a factor 3 of the largest difference before the span integral was split at the reverse-flow
// boundary, rotor/SpanQuadrature.hpp; since, the difference dropped to 1.8e-9 rad against
// shooting at rtol 1e-10 or 1e-12 alike, while the estimate is 3.4e-8 rad, 20 times above it;
// why it is that conservative now was not investigated.)
TEST(HarmonicBalance, ResponseHistoriesMatchTimeIntegration) {
  auto spec = load_example("soft_inplane_mu03.job.json");
  spec["analysis"] = "response";
  const auto hb = run_ok(spec);
  const auto ref = run_ok(with_numerics(spec, {{"periodic_method", "shooting"}}));
  double largest = 0.0;  // rad
  for (const char* dof : {"flap", "lag", "torsion"}) {
    const auto& a = hb.at("response").at("tip").at(dof);
    const auto& b = ref.at("response").at("tip").at(dof);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0.0, lo = 1e300, hi = -1e300;
    for (std::size_t k = 0; k < a.size(); ++k) {
      worst = std::max(worst, std::abs(a[k].get<double>() - b[k].get<double>()));
      lo = std::min(lo, b[k].get<double>());
      hi = std::max(hi, b[k].get<double>());
    }
    EXPECT_LT(worst, 2e-4 * (hi - lo)) << dof << " (deg), range " << hi - lo;
    largest = std::max(largest, worst * std::numbers::pi / 180.0);
  }
  const double estimate = hb.at("trim").at("harmonic_balance").at("aliasing").get<double>();
  EXPECT_GT(estimate, largest);
  // ... and is not uselessly pessimistic: measured 20 times the difference; a factor 50 still
  // catches an estimate that no longer measures the aliasing (e.g. one that stays at the
  // unsplit-span level of 4e-7 rad, 200 times the difference).
  EXPECT_LT(estimate, 50.0 * largest);
}

// With smooth coefficients (the textbook flap equation: small angles, no reverse flow) the
// balance converges spectrally: each doubling of H gains orders of magnitude until roundoff.
TEST(HarmonicBalance, SmoothProblemConvergesSpectrally) {
  auto spec = textbook_flap_job(6.0, 1.0, 0.8);
  spec["analysis"] = "response";
  spec["numerics"]["harmonics"] = 8;
  const auto ref = run_ok(
      with_numerics(spec, {{"periodic_method", "shooting"}, {"rtol", 1e-12}, {"atol", 1e-14}}));
  auto beta2 = [](const nlohmann::json& r) {
    return r.at("response").at("harmonics").at("flap_deg").at("cos")[1].get<double>();
  };
  std::vector<double> err;
  for (int H : {2, 4, 8}) {
    const auto r = run_ok(with_numerics(spec, {{"balance_harmonics", H}}));
    err.push_back(std::abs(beta2(r) - beta2(ref)));  // measured 9e-2, 9e-5, 7e-12 deg
  }
  EXPECT_GT(err[0], 100.0 * err[1]);
  EXPECT_LT(err[2], 1e-8);
}

// If the balance cannot converge the trim falls back on shooting, and says so.
TEST(HarmonicBalance, FallsBackOnShootingWhenItDoesNotConverge) {
  const jobs::JobSpec s = jobs::parse_job_spec(load_example("soft_inplane_mu03.job.json"));
  rotor::RotorModel model(jobs::rotor_config(s));
  rotor::TrimProblem problem;
  problem.wind_tunnel = true;
  problem.CT_target = 0.005;
  rotor::TrimOptions opt;
  opt.balance_max_iterations = 1;
  const rotor::TrimSolution t = rotor::trim_rotor(model, problem, {}, opt);
  EXPECT_TRUE(t.converged);
  EXPECT_EQ(t.method, "shooting");
  EXPECT_NE(t.summary.message.find("fell back on shooting"), std::string::npos)
      << t.summary.message;
  EXPECT_NEAR(t.performance.CT, 0.005, 1e-9);
}

}  // namespace
}  // namespace rotorsweep::test
