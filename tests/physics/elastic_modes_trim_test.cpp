/// The elastic blade's modes at the trimmed collective (issue 10; seed 000: "these modes are
/// calculated at a fixed pitch dependent only on advance ratio", the trim's): the fixed-point
/// iteration of jobs/ElasticModesTrim.hpp.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/jobs/ElasticModesTrim.hpp"
#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

/// The seed 000 soft-in-plane elastic rotor at mu = 0.3 (studies/examples), trim only.
nlohmann::json soft_trim_job() {
  auto spec = load_example("seed000_soft_inplane_elastic_mu03.job.json");
  spec["analysis"] = "trim";
  return spec;
}

double theta0_deg(const nlohmann::json& r) {
  return r.at("trim").at("controls_deg").at("theta0").get<double>();
}

// Exact property of the fixed point: the converged modes' pitch is the trimmed collective
// within the iteration's tolerance (0.001 deg), in a few trims (the guess, 8 deg, is about
// 1.5 deg from the trim, so at least one re-trim).
TEST(ElasticModesTrim, ModesAtTheTrimmedCollective) {
  const auto r = run_ok(soft_trim_job());
  const auto& em = r.at("trim").at("elastic_modes");
  EXPECT_EQ(em.at("source"), "trim");
  const double tol_deg = jobs::kModesPitchTolerance * 180.0 / M_PI;
  EXPECT_NEAR(em.at("pitch_deg").get<double>(), theta0_deg(r), tol_deg);
  EXPECT_LT(em.at("change_deg").get<double>(), tol_deg);
  EXPECT_GE(em.at("trims").get<int>(), 2);
  EXPECT_LE(em.at("trims").get<int>(), 4);
  EXPECT_GT(std::abs(theta0_deg(r) - 8.0), 0.1) << "the guess must be away from the trim";
}

// Consistency (the two ways of giving the pitch): modes given at the converged pitch give the
// same trim, within the tolerance, in one trim; and the result no longer depends on the
// collective guess (6 and 10 deg): within twice the tolerance (each stops within it).
TEST(ElasticModesTrim, FixedPointIsIndependentOfTheGuess) {
  const auto a = run_ok(soft_trim_job());
  const double pitch = a.at("trim").at("elastic_modes").at("pitch_deg").get<double>();
  const double tol_deg = jobs::kModesPitchTolerance * 180.0 / M_PI;
  auto given = soft_trim_job();
  given["rotor"]["blade"]["modes_pitch"] = pitch;
  const auto g = run_ok(given);
  EXPECT_EQ(g.at("trim").at("elastic_modes").at("source"), "given");
  EXPECT_EQ(g.at("trim").at("elastic_modes").at("trims"), 1);
  EXPECT_NEAR(theta0_deg(g), theta0_deg(a), tol_deg);
  for (double guess : {6.0, 10.0}) {
    auto other = soft_trim_job();
    other["trim"]["controls_deg"]["theta0"] = guess;
    EXPECT_NEAR(theta0_deg(run_ok(other)), theta0_deg(a), 2.0 * tol_deg) << guess;
  }
}

// A given modes pitch that is not the trim's stays where it is given (the previous behaviour
// with the guess): its frequencies differ from the trim's modes (cos 2 theta of the principal
// bending axes couples flap and lag), and the trim moves.
TEST(ElasticModesTrim, GivenPitchIsKept) {
  auto spec = soft_trim_job();
  spec["rotor"]["blade"]["modes_pitch"] = 0.0;
  const auto r = run_ok(spec);
  const auto& em = r.at("trim").at("elastic_modes");
  EXPECT_EQ(em.at("pitch_deg").get<double>(), 0.0);
  EXPECT_GT(em.at("change_deg").get<double>(), 1.0);
}

}  // namespace
}  // namespace rotorsweep::test
