/// Limits and invariants a physicist checks: the centrifugal spring limit, conservative in-vacuo
/// dynamics, fixed-frame harmonics, linear range, quadrature convergence, determinism.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/SpecError.hpp"
#include "engine/rotor/RotorModel.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

nlohmann::json modes_job(const std::vector<std::string>& dofs, double e) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["analysis"] = "modes";
  j["rotor"]["blade"]["dofs"] = dofs;
  j["rotor"]["blade"]["hinge_offset"] = e;
  return j;
}

// Spring sizing against closed forms: tests/physics/rigid_blade_test.cpp (SpringSizing,
// CentrifugalFrequency); the former check here, that each dof alone has its input
// frequency, held by construction.

// Centrifugal stiffening: a hinged blade with zero spring has nu_beta^2 = 1 + (3/2) e/(1-e)
// (uniform mass) and nu_zeta^2 = (3/2) e/(1-e); asking for less needs a negative spring,
// which is a spec error naming the field.
TEST(SpringSizing, FrequencyBelowCentrifugalIsASpecError) {
  const double e = 0.05;
  auto j = modes_job({"flap"}, e);
  j["rotor"]["blade"]["flap_frequency_per_rev"] = std::sqrt(1.0 + 1.5 * e / (1 - e)) + 1e-9;
  EXPECT_NO_THROW(jobs::validate_job(j));
  j["rotor"]["blade"]["flap_frequency_per_rev"] = std::sqrt(1.0 + 1.5 * e / (1 - e)) - 1e-6;
  try {
    jobs::validate_job(j);
    FAIL() << "expected SpecError";
  } catch (const SpecError& err) {
    EXPECT_EQ(err.pointer(), "/rotor/blade/flap_frequency_per_rev");
  }
  auto l = modes_job({"lag"}, e);
  // (the chordwise mass distribution changes the lag value by ~ k_m^2 c^2 ~ 1e-4)
  l["rotor"]["blade"]["lag_frequency_per_rev"] = std::sqrt(1.5 * e / (1 - e)) - 1e-2;
  EXPECT_THROW(jobs::validate_job(l), SpecError);
}

// In vacuo, undamped, the rotating blade is a conservative gyroscopic system: every
// exponent is purely imaginary even with chordwise cg offset coupling flap, lag and torsion.
TEST(Energy, InVacuoCoupledModesAreUndamped) {
  auto j = modes_job({"flap", "lag", "torsion"}, 0.04);
  j["rotor"]["blade"]["cg_offset_chord"] = 0.1;
  j["rotor"]["blade"]["pitch_radius_of_gyration_chord"] = 0.3;
  j["rotor"]["precone_deg"] = 2.5;
  const auto r = run_ok(j);
  ASSERT_EQ(r.at("modes").size(), 3u);
  for (const auto& m : r.at("modes")) {
    EXPECT_NEAR(m.at("sigma").get<double>(), 0.0, 1e-8) << m.dump();
    EXPECT_GT(m.at("frequency_per_rev").get<double>(), 0.1);
  }
}

// N identical blades in a periodic steady state: the fixed-frame hub loads contain only the
// harmonics p N (Johnson's filtering); harmonics 1..N-1 vanish to roundoff.
TEST(HubLoads, OnlyMultiplesOfTheBladeNumberReachTheFixedFrame) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["analysis"] = "response";
  const auto r = run_ok(j);
  const auto& hub = r.at("response").at("hub_loads");
  double pass = 0.0, block = 0.0;
  for (const char* c : {"CT", "CH", "CY", "CMx", "CMy", "CQ"}) {
    for (int n = 1; n <= 8; ++n) {
      const double a = std::hypot(hub.at(c).at("cos")[n - 1].get<double>(),
                                  hub.at(c).at("sin")[n - 1].get<double>());
      (n % 4 == 0 ? pass : block) = std::max(n % 4 == 0 ? pass : block, a);
    }
  }
  EXPECT_LT(block, 1e-15);
  EXPECT_GT(pass, 1e-7);  // 4/rev vibratory loads are present
  // The sampled mean hub thrust (72 samples of force summation) equals the trimmed CT (an
  // exact azimuthal quadrature) to the aliasing error of the samples: the loads have a kink
  // where reverse flow begins, so their harmonics decay only as n^-2 (~1e-8 at n = 72).
  EXPECT_NEAR(hub.at("CT").at("mean").get<double>(), r.at("trim").at("CT").get<double>(), 1e-7);
}

// Linear range: at small pitch and inflow the exact kinematics and the small-angle model give
// the same flap-lag-torsion exponents to second order in the angles (~ (1 deg)^2 = 3e-4).
TEST(LinearRange, SmallAngleAgreesWithExactAtSmallPitch) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"]["advance_ratio"] = 0.2;
  j["condition"]["CT"] = 0.0005;  // theta0 ~ 1 deg
  j["rotor"]["airfoil"]["cd0"] = 0.0;
  auto s = j;
  s["aero"]["small_angle"] = true;
  const auto exact = run_ok(j), small = run_ok(s);
  for (const char* label : {"flap1", "lag1", "torsion1"}) {
    const auto a = mode(exact, label), b = mode(small, label);
    EXPECT_NEAR(a.at("frequency_per_rev").get<double>(), b.at("frequency_per_rev").get<double>(),
                3e-3)
        << label;
    EXPECT_NEAR(a.at("sigma").get<double>(), b.at("sigma").get<double>(),
                3e-3 * std::abs(a.at("sigma").get<double>()) + 1e-4)
        << label;
  }
}

// Quadrature convergence. Small angles: the section loads are polynomials in r, so Gauss
// points are exact once there are enough; 12 and 24 stations agree to roundoff. Exact
// kinematics: the inflow angle atan(lambda / r) has complex singularities at r = +- i lambda,
// so Gauss quadrature converges geometrically (error ~ rho^-2n) but not instantly: the change
// per doubling must shrink, and shrink faster each time (6-12-24-48 gave 8e-4, 9e-5, 8e-9 deg).
TEST(Convergence, SpanwiseStations) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"]["advance_ratio"] = 0.0;
  auto theta0 = [](const nlohmann::json& r) {
    return r.at("trim").at("controls_deg").at("theta0").get<double>();
  };
  auto small = j;
  small["aero"]["small_angle"] = true;
  auto small24 = small;
  small24["aero"]["stations"] = 24;
  const auto a = run_ok(small), b = run_ok(small24);
  for (const char* label : {"flap1", "lag1", "torsion1"}) {
    EXPECT_NEAR(mode(a, label).at("sigma").get<double>(), mode(b, label).at("sigma").get<double>(),
                1e-10);
  }
  EXPECT_NEAR(theta0(a), theta0(b), 1e-10);

  std::vector<double> t;
  for (int n : {6, 12, 24, 48}) {
    auto k = j;
    k["aero"]["stations"] = n;
    t.push_back(theta0(run_ok(k)));
  }
  const double d1 = std::abs(t[1] - t[0]), d2 = std::abs(t[2] - t[1]), d3 = std::abs(t[3] - t[2]);
  EXPECT_GT(d1, 5 * d2);
  EXPECT_GT(d2, 100 * d3);
  EXPECT_LT(d3, 1e-7);  // degrees
}

// Apparent mass adds the noncirculatory pitch damping of thin-airfoil theory
// (-pi rho b^2 U b (1/2 - a) alpha'): the torsion mode is more damped with it.
TEST(ApparentMass, AddsTorsionDamping) {
  auto j = load_example("soft_inplane_mu03.job.json");
  j["condition"]["advance_ratio"] = 0.0;
  auto k = j;
  k["aero"]["apparent_mass"] = true;
  const double without = mode(run_ok(j), "torsion1").at("sigma").get<double>();
  const double with = mode(run_ok(k), "torsion1").at("sigma").get<double>();
  EXPECT_LT(with, without - 1e-3);
}

// The same job gives byte-identical physics on 1 and 2 OpenMP threads.
TEST(Determinism, OneAndTwoThreadsAgreeByteForByte) {
  auto j = load_example("soft_inplane_mu03.job.json");
  auto a = run_ok(j, 1), b = run_ok(j, 2);
  a.erase("summary");
  b.erase("summary");
  EXPECT_EQ(a.dump(), b.dump());
}

}  // namespace
}  // namespace rotorsweep::test
