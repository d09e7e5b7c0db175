/// Root loads consistent with the equations of motion (issue 8 item 2).
///
/// Exact relation, not a comparison of two methods: the moment a blade puts on the hub about
/// its flap hinge equals the moment of its flap spring, K_beta (beta - beta_p) with
/// K_beta = p^2 - 1 for a centrally hinged uniform blade (I_beta = 1), because the hinge
/// transmits nothing else about its axis. A free hinge (p = 1) transmits no flap moment.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Hover, flap only, theta0 10 deg (beta0 ~ 7 deg: the former small-angle loads left a
// spurious -beta0^3 = -2e-3 at the free hinge). The rotating-frame root moment My (right-hand
// about y, toward the leading edge) is -K_beta beta0 (flap up is a rotation about -y).
TEST(RootLoads, FlapHingeMomentIsTheSpringMoment) {
  for (bool small : {true, false}) {
    for (double p : {1.0, 1.15}) {
      auto j = textbook_flap_job(8.0, p, 0.0);
      j["analysis"] = "response";
      j["aero"]["small_angle"] = small;
      j["trim"]["controls_deg"]["theta0"] = 10.0;
      j["rotor"]["precone_deg"] = 2.0;
      const auto r = run_ok(j);
      const auto& resp = r.at("response");
      const double beta0 = resp.at("harmonics").at("flap_deg").at("mean").get<double>() * kDeg;
      const double my = resp.at("root_loads").at("My").at("mean").get<double>();
      const double kb = p * p - 1.0;
      EXPECT_GT(beta0, 0.1);
      EXPECT_NEAR(my, -kb * (beta0 - 2.0 * kDeg), 1e-9) << "small_angle " << small << " p " << p;
    }
  }
}

}  // namespace
}  // namespace rotorsweep::test
