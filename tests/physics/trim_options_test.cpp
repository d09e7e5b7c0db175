/// \file trim_options_test.cpp
/// trim.tolerance and trim.max_iterations mean what the job schema says: they govern the
/// wind-tunnel trim's Newton problem, loosening as well as tightening it, and
/// numerics.periodic_tolerance governs a fixed-control response. Checks of the contract
/// (no physics reference).

#include <gtest/gtest.h>

#include "tests/physics/JobFixture.hpp"

namespace rotorsweep::test {
namespace {

nlohmann::json soft_inplane_trim() {
  auto spec = load_example("soft_inplane_mu03.job.json");
  spec["analysis"] = "trim";
  return spec;
}

TEST(TrimOptions, ToleranceLoosensAndTightens) {
  auto loose = soft_inplane_trim(), tight = soft_inplane_trim();
  loose["trim"]["tolerance"] = 1e-3;
  tight["trim"]["tolerance"] = 1e-12;
  const auto a = run_ok(loose), b = run_ok(tight);
  EXPECT_LE(a["trim"]["residual"].get<double>(), 1e-3);
  EXPECT_LE(b["trim"]["residual"].get<double>(), 1e-12);
  // A loose tolerance stops earlier (the default 1e-8 used to override it).
  EXPECT_LT(a["summary"]["iterations"].get<int>(), b["summary"]["iterations"].get<int>());
  EXPECT_GT(a["trim"]["residual"].get<double>(), 1e-10);
}

TEST(TrimOptions, MaxIterationsIsTheTrimsLimit) {
  auto spec = soft_inplane_trim();
  spec["trim"]["max_iterations"] = 1;
  spec["numerics"]["periodic_method"] = "shooting";  // no harmonic-balance fallback
  jobs::RunOptions opt;
  const auto r = jobs::run_job(spec, opt);
  EXPECT_EQ(r["status"], "failed");
  EXPECT_LE(r["summary"]["iterations"].get<int>(), 1);
}

TEST(TrimOptions, FixedControlsUsePeriodicTolerance) {
  auto spec = soft_inplane_trim();
  spec["trim"] = {{"type", "fixed_controls"}, {"controls_deg", {{"theta0", 8.0}}}};
  spec["numerics"]["periodic_tolerance"] = 1e-3;
  const auto loose = run_ok(spec);
  spec["numerics"]["periodic_tolerance"] = 1e-12;
  const auto tight = run_ok(spec);
  EXPECT_LE(tight["trim"]["residual"].get<double>(), 1e-12);
  EXPECT_LT(loose["summary"]["iterations"].get<int>(), tight["summary"]["iterations"].get<int>());
}

}  // namespace
}  // namespace rotorsweep::test

namespace rotorsweep::test {
namespace {

bool has_warning(const nlohmann::json& r, const std::string& text) {
  for (const auto& w : r["warnings"])
    if (w.get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

// Inputs that are accepted but not used as a user may expect are said so in the result.
TEST(Warnings, UnusedAndSubstitutedInputsAndFallbacksAreReported) {
  auto plain = soft_inplane_trim();
  const auto ok = run_ok(plain);
  EXPECT_TRUE(ok["warnings"].empty()) << ok["warnings"].dump();

  auto mach = soft_inplane_trim();
  mach["condition"]["tip_mach"] = 0.6;
  EXPECT_TRUE(has_warning(run_ok(mach), "/condition/tip_mach"));

  auto cw = soft_inplane_trim();
  cw["condition"].erase("CT");
  cw["condition"]["CW"] = 0.005;
  const auto rcw = run_ok(cw);
  EXPECT_TRUE(has_warning(rcw, "/condition/CW"));
  EXPECT_NEAR(rcw["trim"]["CT"].get<double>(), 0.005, 1e-9);

  auto fallback = soft_inplane_trim();
  fallback["trim"]["max_iterations"] = 1;  // the balance cannot converge in one iteration
  fallback["trim"]["tolerance"] = 1e-8;
  jobs::RunOptions opt;
  const auto rf = jobs::run_job(fallback, opt);
  EXPECT_TRUE(has_warning(rf, "fell back on shooting")) << rf.dump();
}

}  // namespace
}  // namespace rotorsweep::test
