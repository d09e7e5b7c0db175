/// Mode labels of coupled flap-lag-torsion blades (issue 8, defect 6): labels come from
/// scale-free participation factors and are assigned one to one, so a blade with one flap,
/// one lag and one torsion dof always has exactly flap1, lag1 and torsion1, and a study that
/// selects label=lag1 never finds it missing. These are the failing cases.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

std::set<std::string> labels(const nlohmann::json& modes) {
  std::set<std::string> out;
  for (const auto& m : modes) out.insert(m.at("label").get<std::string>());
  return out;
}

/// Every mode's participation shares sum to 1, and its label's family holds the largest one.
void expect_consistent_participation(const nlohmann::json& modes) {
  for (const auto& m : modes) {
    double total = 0.0, best = -1.0;
    std::string family;
    for (const auto& [f, share] : m.at("participation").items()) {
      total += share.get<double>();
      if (share.get<double>() > best) {
        best = share.get<double>();
        family = f;
      }
    }
    EXPECT_NEAR(total, 1.0, 1e-12) << m.dump();
    EXPECT_EQ(m.at("label").get<std::string>(), family + "1") << m.dump();
  }
}

// Hover, R = 1, lag 1.3, flap 1.15, torsion 3.5, theta0 2 deg: the labelling by raw
// displacement amplitudes called the 1.30/rev mode torsion1 and had no lag1.
TEST(ModeLabels, CoupledHoverHasOneModeOfEachFamily) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"] = {{"advance_ratio", 0.0}};
  j["rotor"]["blade"]["flap_frequency_per_rev"] = 1.15;
  j["rotor"]["blade"]["lag_frequency_per_rev"] = 1.3;
  j["rotor"]["blade"]["torsion_frequency_per_rev"] = 3.5;
  j["rotor"]["blade"]["flap_lag_coupling"] = 1.0;
  j["trim"] = {{"type", "fixed_controls"}, {"controls_deg", {{"theta0", 2.0}}}};
  const auto r = run_ok(j);
  const auto& modes = r.at("damping").at("modes");
  ASSERT_EQ(modes.size(), 3u) << modes.dump();
  EXPECT_EQ(labels(modes), (std::set<std::string>{"flap1", "lag1", "torsion1"}));
  const auto lag = mode(r, "lag1");
  EXPECT_NEAR(lag.at("frequency_per_rev").get<double>(), 1.30, 0.02) << modes.dump();
  expect_consistent_participation(modes);
}

// In vacuo with 5 deg precone and R = 1: all three modes were labelled torsion.
TEST(ModeLabels, InVacuoWithPreconeHasOneModeOfEachFamily) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["analysis"] = "modes";
  j["rotor"]["precone_deg"] = 5.0;
  j["rotor"]["blade"]["flap_lag_coupling"] = 1.0;
  const auto r = run_ok(j);
  const auto& modes = r.at("modes");
  ASSERT_EQ(modes.size(), 3u) << modes.dump();
  EXPECT_EQ(labels(modes), (std::set<std::string>{"flap1", "lag1", "torsion1"}));
  expect_consistent_participation(modes);
}

// The default forward-flight case keeps its labels, with participation reported per family.
TEST(ModeLabels, ForwardFlightFloquetLabels) {
  const auto r = run_ok(load_example("soft_inplane_mu03.job.json"));
  const auto& modes = r.at("damping").at("modes");
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_EQ(labels(modes), (std::set<std::string>{"flap1", "lag1", "torsion1"}));
  expect_consistent_participation(modes);
}

}  // namespace
}  // namespace rotorsweep::test
