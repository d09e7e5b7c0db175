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
