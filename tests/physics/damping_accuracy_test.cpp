/// Damping accuracy of the default Floquet analysis (about the harmonic-balance orbit, with the
/// per-mode sigma error estimate of engine/analysis/FloquetAccuracy.hpp) over a grid of advance
/// ratio x lag frequency x thrust of the soft-in-plane rotor (studies/examples/
/// soft_inplane_mu03.job.json, flap-lag-torsion, reverse flow, uniform inflow).
///
/// CONSISTENCY CHECK between two methods of the engine, not validation: the reference is the
/// engine's own shooting trim and Floquet analysis of CVODE variational integrations, converged
/// tightly (rtol 1e-11, Newton tolerances 1e-10). Its sigma moves by at most 1.6e-10 when rtol
/// goes from 1e-11 to 1e-12 (measured at mu 0.45, lag 0.7, CT 0.008), far inside the bound
/// tested and inside the estimator's floor (10 rtol = 1e-9 on the defaults), so the difference
/// is the error of the default path. Measured over this grid: at most 7e-10 (it was up to
/// 4.4e-6, 4.4x the bound, before the span integral was split at the reverse-flow boundary).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

nlohmann::json grid_job(double mu, double lag, double ct) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"]["advance_ratio"] = mu;
  j["condition"]["CT"] = ct;
  j["rotor"]["blade"]["lag_frequency_per_rev"] = lag;
  return j;
}

nlohmann::json converged_shooting(nlohmann::json j) {
  j["numerics"] = {{"periodic_method", "shooting"},
                   {"stability_method", "floquet"},
                   {"rtol", 1e-11},
                   {"atol", 1e-13},
                   {"periodic_tolerance", 1e-10}};
  j["trim"]["tolerance"] = 1e-10;
  return j;
}

/// Checks every mode of the default analysis of `j` against converged shooting: the issue-8
/// bound |error| <= max(1e-6, 1 % |sigma|), and the reported sigma_error bounds the error.
void check_point(const nlohmann::json& j, const std::string& where) {
  const auto def = run_ok(j), ref = run_ok(converged_shooting(j));
  for (const char* label : {"flap1", "lag1", "torsion1"}) {
    const auto a = mode(def, label), b = mode(ref, label);
    const double sigma = b.at("sigma").get<double>();
    const double err = std::abs(a.at("sigma").get<double>() - sigma);
    EXPECT_LE(err, std::max(1e-6, 0.01 * std::abs(sigma))) << where << " " << label;
    ASSERT_TRUE(a.at("sigma_error").is_number()) << where << " " << label;
    EXPECT_GE(a.at("sigma_error").get<double>(), err) << where << " " << label;
  }
}

// Issue 8 quoted two misses of the defaults, both at CT 0.008: 2.3 % at mu 0.45, p_zeta 1.4 and
// 9 % at mu 0.35, p_zeta 1.2 (where the lag sigma is small).
TEST(DampingAccuracy, QuotedCasesMeetTheBoundAgainstConvergedShooting) {
  check_point(grid_job(0.45, 1.4, 0.008), "mu 0.45 lag 1.4 CT 0.008");
  check_point(grid_job(0.35, 1.2, 0.008), "mu 0.35 lag 1.2 CT 0.008");
}

TEST(DampingAccuracy, GridMeetsTheBoundAgainstConvergedShooting) {
  for (double mu : {0.25, 0.35, 0.45})
    for (double lag : {0.7, 1.4})
      for (double ct : {0.005, 0.008}) {
        if (ct == 0.008 && mu == 0.45 && lag == 1.4) continue;  // a quoted case, above
        check_point(grid_job(mu, lag, ct), "mu " + std::to_string(mu) + " lag " +
                                               std::to_string(lag) + " CT " + std::to_string(ct));
      }
}

}  // namespace
}  // namespace rotorsweep::test
