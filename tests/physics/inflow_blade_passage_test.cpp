/// \file inflow_blade_passage_test.cpp
/// Blade-count aliasing of the Peters-He pressure harmonics on the full rotor in hover
/// (INFLOW.md section 5): N identical, equally spaced blades with an axisymmetric steady load
/// L(r) give tau_n^mc = (1 / pi) int L phi_n^m dr sum_q cos(m (psi + 2 pi q / N)), which is
/// exactly zero unless m is a multiple of N (sum_q e^{i m 2 pi q / N} = 0), and for m = kN
/// oscillates at kN/rev with zero mean. So the states of harmonics m != kN stay zero, those of
/// m = kN carry only the blade passage, and the thrust changes with the truncation only when
/// it gains m = 0 or m = kN terms: exact relations, tested to the solver's tolerance.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

using nlohmann::json;

json hover_job(int M) {
  auto job = textbook_flap_job(6.0, 1.1, 0.0);
  job["analysis"] = "trim";
  job["rotor"]["twist_deg"] = -8.0;
  job["aero"]["stations"] = 10;
  job["inflow"] = {{"model", "peters_he"}, {"harmonics", M}};
  job["trim"]["controls_deg"]["theta0"] = 8.0;
  return job;
}

/// The harmonic m of a Peters-He state name "inflow.alpha<m>_<n>" / "inflow.beta<m>_<n>".
int harmonic_of(const std::string& name) {
  const auto p = name.find_first_of("0123456789");
  return std::stoi(name.substr(p, name.find('_', p) - p));
}

TEST(PetersHeBladePassage, OnlyMultiplesOfTheBladeCountAreForcedInHover) {
  const auto r4 = run_ok(hover_job(4));
  ASSERT_EQ(r4.at("status"), "ok");
  const auto& states = r4.at("inflow").at("states");
  ASSERT_EQ(states.size(), 15u);
  const double a10 = std::abs(states[0].at("mean").get<double>());
  ASSERT_GT(a10, 1e-3);
  int forced = 0;
  for (const auto& s : states) {
    const int m = harmonic_of(s.at("name"));
    const double mean = s.at("mean"), c = s.at("cos_N"), sn = s.at("sin_N");
    if (m % 4 != 0) {  // not forced: zero
      EXPECT_LT(std::abs(mean) + std::abs(c) + std::abs(sn), 1e-10 * a10) << s.dump();
    } else if (m == 4) {  // the blade passage only: 4/rev, zero mean
      EXPECT_LT(std::abs(mean), 1e-10 * a10) << s.dump();
      forced += std::hypot(c, sn) > 1e-6 * a10;
    } else {  // m = 0: steady
      EXPECT_LT(std::abs(c) + std::abs(sn), 1e-10 * a10) << s.dump();
    }
  }
  EXPECT_EQ(forced, 2);  // the m = 4 states of M = 4 (n = 5): cosine and sine
  // M = 2 -> 3 and 4 -> 5 add only harmonics m != 0, 4 (and radial terms of m = 1, 3): the
  // thrust is unchanged; M = 2 -> 4 adds m = 4 and (0, 5): it changes.
  const double CT2 = run_ok(hover_job(2))["trim"]["CT"];
  const double CT3 = run_ok(hover_job(3))["trim"]["CT"];
  const double CT4 = r4["trim"]["CT"];
  const double CT5 = run_ok(hover_job(5))["trim"]["CT"];
  EXPECT_NEAR(CT3, CT2, 1e-10 * CT2);
  EXPECT_NEAR(CT5, CT4, 1e-10 * CT4);
  EXPECT_GT(std::abs(CT4 - CT2), 1e-4 * CT2);
}

}  // namespace
}  // namespace rotorsweep::test
