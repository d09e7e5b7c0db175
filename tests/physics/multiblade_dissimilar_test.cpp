/// \file multiblade_dissimilar_test.cpp
/// Dissimilar blades (rotor.blade_overrides) on the N-blade path.
///
/// Consistency (two paths of the engine): overriding every blade with the same frequency and
/// damping gives exactly the isotropic rotor defined with those values (the override path
/// builds each blade from its own parameters; the isotropic one shares one blade). (A
/// lock_number override scales the blade's aerodynamic loads at the rotor's inertia, so it is
/// not the isotropic rotor with that Lock number, whose inertia changes instead.) With constant
/// (algebraic) inflow the blades are uncoupled, so the N-blade Floquet spectrum of a rotor with one
/// dissimilar blade is the union of the single-blade (reference-blade) spectra: N - 1 copies of
/// the rotor's and one of the dissimilar blade's (the issue's "each with its N multiblade
/// copies", split by the dissimilarity). The split of the degenerate lag multiplier goes to zero
/// with the dissimilarity, linearly (d s / d nu_zeta is finite): halving the lag-frequency
/// change halves the split to O(delta^2).

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/JobSpec.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

using nlohmann::json;

/// Four soft-in-plane flap-lag textbook blades, fixed controls.
json flap_lag_job(double mu, const std::string& inflow) {
  auto job = textbook_flap_job(6.0, 1.1, mu);
  job["rotor"]["blade"]["dofs"] = {"flap", "lag"};
  job["rotor"]["blade"]["lag_frequency_per_rev"] = 0.7;
  job["rotor"]["blade"]["damping"] = {{"lag", 0.01}};
  job["aero"]["stations"] = 8;
  job["trim"]["controls_deg"] = {{"theta0", 8.0}, {"theta1s", mu > 0 ? -3.0 : 0.0}};
  job["numerics"] = {{"stability_method", "floquet"}, {"balance_harmonics", 10}};
  if (inflow != "constant") job["inflow"] = {{"model", inflow}};
  return job;
}

/// All Floquet multipliers of a result, conjugates included.
std::vector<std::complex<double>> multipliers(const json& r) {
  std::vector<std::complex<double>> out;
  for (const auto& m : r.at("damping").at("modes")) {
    const std::complex<double> z(m.at("multiplier_re").get<double>(),
                                 m.at("multiplier_im").get<double>());
    out.push_back(z);
    if (z.imag() != 0.0) out.push_back(std::conj(z));
  }
  return out;
}

/// How many of `zs` lie within tol of z.
int count_near(const std::vector<std::complex<double>>& zs, std::complex<double> z, double tol) {
  return static_cast<int>(
      std::count_if(zs.begin(), zs.end(), [&](auto w) { return std::abs(w - z) < tol; }));
}

/// The largest distance from a multiplier of `a` to the nearest of `b`.
double farthest(const std::vector<std::complex<double>>& a,
                const std::vector<std::complex<double>>& b) {
  double worst = 0.0;
  for (auto z : a) {
    double best = 1e300;
    for (auto w : b) best = std::min(best, std::abs(w - z));
    worst = std::max(worst, best);
  }
  return worst;
}

/// The lag1 mode's multiplier.
std::complex<double> lag_multiplier(const json& r) {
  const json m = mode(r, "lag1");
  return {m.at("multiplier_re").get<double>(), m.at("multiplier_im").get<double>()};
}

TEST(BladeOverrides, OverridingEveryBladeIsTheIsotropicRotor) {
  auto base = flap_lag_job(0.0, "pitt_peters");
  auto changed = base;
  changed["rotor"]["blade"]["lag_frequency_per_rev"] = 0.8;
  changed["rotor"]["blade"]["damping"]["lag"] = 0.02;
  auto overridden = base;
  for (int k = 0; k < 4; ++k)
    overridden["rotor"]["blade_overrides"].push_back(
        {{"blade", k}, {"lag_frequency_per_rev", 0.8}, {"damping", {{"lag", 0.02}}}});
  const auto a = run_ok(changed), b = run_ok(overridden);
  ASSERT_EQ(a.at("status"), "ok");
  ASSERT_EQ(b.at("status"), "ok");
  EXPECT_EQ(a["damping"]["modes"], b["damping"]["modes"]);  // exactly: the same equations
  EXPECT_EQ(a["trim"]["CT"], b["trim"]["CT"]);
}

TEST(BladeOverrides, OneDissimilarBladeSplitsTheDegenerateModes) {
  const double mu = 0.3, tol = 1e-7;  // tol: 100 times the sigma_error estimates (~1e-9)
  auto all = flap_lag_job(mu, "constant");
  all["numerics"]["simulated_blades"] = "all";
  const auto iso = run_ok(all);
  auto single = flap_lag_job(mu, "constant");
  single["numerics"]["simulated_blades"] = "one";
  const auto ref = run_ok(single);
  ASSERT_EQ(iso.at("status"), "ok");
  // Identical blades: the single-blade multipliers, the lag mode's N times.
  const std::complex<double> z0 = lag_multiplier(ref);
  EXPECT_LT(farthest(multipliers(iso), multipliers(ref)), tol);
  EXPECT_LT(farthest(multipliers(ref), multipliers(iso)), tol);
  EXPECT_EQ(count_near(multipliers(iso), z0, tol), 4);

  std::vector<double> split;
  for (double delta : {0.04, 0.02, 0.01}) {
    auto job = flap_lag_job(mu, "constant");
    job["rotor"]["blade_overrides"] = {{{"blade", 2}, {"lag_frequency_per_rev", 0.7 + delta}}};
    const auto r = run_ok(job);
    ASSERT_EQ(r.at("status"), "ok");
    auto other = single;
    other["rotor"]["blade"]["lag_frequency_per_rev"] = 0.7 + delta;
    const auto odd = run_ok(other);
    // Three copies of the rotor's blade and one of the dissimilar blade.
    std::vector<std::complex<double>> expected = multipliers(ref);
    for (auto z : multipliers(odd)) expected.push_back(z);
    EXPECT_LT(farthest(multipliers(r), expected), tol) << delta;
    EXPECT_LT(farthest(expected, multipliers(r)), tol) << delta;
    const std::complex<double> z1 = lag_multiplier(odd);
    EXPECT_EQ(count_near(multipliers(r), z0, tol), 3) << delta;
    EXPECT_EQ(count_near(multipliers(r), z1, tol), 1) << delta;
    split.push_back(std::abs(z1 - z0));
    EXPECT_GT(split.back(), 1e3 * tol) << delta;
  }
  // Linear in the dissimilarity: halving it halves the split (to O(delta) relative).
  EXPECT_NEAR(split[0] / split[1], 2.0, 0.2);
  EXPECT_NEAR(split[1] / split[2], 2.0, 0.1);
}

TEST(BladeOverrides, BadInputNamesTheField) {
  auto job = flap_lag_job(0.0, "pitt_peters");
  auto bad = [&](json o, const std::string& pointer) {
    auto j = job;
    j["rotor"]["blade_overrides"] = json::array({o});
    try {
      (void)jobs::parse_job_spec(j);
      ADD_FAILURE() << "accepted " << o.dump();
    } catch (const SpecError& e) {
      EXPECT_EQ(e.pointer(), pointer) << e.what();
    }
  };
  bad({{"blade", 4}}, "/rotor/blade_overrides/0/blade");
  bad({{"lag_frequency_per_rev", 0.8}}, "/rotor/blade_overrides/0/blade");
  bad({{"blade", 1}, {"lock_number", -1.0}}, "/rotor/blade_overrides/0/lock_number");
  bad({{"blade", 1}, {"chord", 0.1}}, "/rotor/blade_overrides/0/chord");
  auto one = job;
  one["rotor"]["blade_overrides"] = {{{"blade", 1}, {"lag_frequency_per_rev", 0.8}}};
  one["numerics"]["simulated_blades"] = "one";
  EXPECT_THROW((void)jobs::parse_job_spec(one), SpecError);
  // auto: every blade simulated even with algebraic inflow.
  auto alg = flap_lag_job(0.0, "constant");
  alg["rotor"]["blade_overrides"] = {{{"blade", 1}, {"lag_frequency_per_rev", 0.8}}};
  EXPECT_EQ(jobs::rotor_config(jobs::parse_job_spec(alg)).simulated_blades, 4);
}

}  // namespace
}  // namespace rotorsweep::test
