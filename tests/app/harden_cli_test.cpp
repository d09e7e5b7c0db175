/// \file harden_cli_test.cpp
/// Hostile input, foreign files, store faults and runaway jobs through the real binary
/// (issue 9): each test reproduces one defect of the probe.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The soft-in-plane example with fixed controls theta0 = -40 deg at mu = 0.5: schema-valid,
/// and its trim takes 10 s to 90 s to fail (harmonic balance, then shooting).
nlohmann::json runaway_job() {
  const std::string example =
      std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/examples/soft_inplane_mu03.job.json";
  std::ifstream in(example);
  nlohmann::json job = nlohmann::json::parse(in);
  job["condition"]["advance_ratio"] = 0.5;
  job["trim"] = {{"type", "fixed_controls"}, {"controls_deg", {{"theta0", -40}}}};
  return job;
}

std::string runaway_study(const std::string& name) {
  return nlohmann::json{{"schema", "rotorsweep.study/1"},
                        {"name", name},
                        {"base", runaway_job()},
                        {"axes", {{{"path", "/condition/advance_ratio"}, {"values", {0.5}}}}}}
      .dump();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Defect 2: --timeout stored a runaway engine job `failed` after it ran to its end (minutes).
// The budget inside the solvers now ends it within a second of its limit, stored `timeout`.
TEST(HardenCli, RunawayEngineJobEndsWithinASecondOfItsTimeoutAndIsStoredTimeout) {
  Workdir w;
  const std::string db = w.path("t.sqlite");
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = w.run({"run", w.write("s.json", runaway_study("runaway")), "--db", db, "--timeout",
                        "1", "-j", "1", "--progress", "none"});
  const double elapsed = seconds_since(t0);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_EQ(scalar(db, "SELECT status FROM jobs"), "timeout");
  EXPECT_TRUE(contains(r.out, "timeout: stopped after")) << r.out;
  // The job's own wall time (measured by the scheduler around the run) is within a second of
  // the limit; the whole process adds start-up and the store.
  const double wall = std::atof(scalar(db, "SELECT wall_s FROM provenance").c_str());
  EXPECT_GT(wall, 1.0);
  EXPECT_LT(wall, 2.0);
  EXPECT_LT(elapsed, 5.0);
}

// Defect 2: Ctrl-C waited for the running engine jobs to finish (minutes). Now the stop request
// reaches the solvers; the stopped job is not stored (its failure is no property of the spec).
TEST(HardenCli, SigintStopsARunningEngineJobAtOnce) {
  Workdir w;
  const std::string db = w.path("i.sqlite");
  auto child = w.start({"run", w.write("s.json", runaway_study("intr")), "--db", db, "-j", "1",
                        "--progress", "none"});
  ASSERT_TRUE(eventually([&] { return scalar(db, "SELECT status FROM runs") == "running"; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto t0 = std::chrono::steady_clock::now();
  child->signal(SIGINT);
  EXPECT_EQ(child->wait(), 130) << child->err();
  EXPECT_LT(seconds_since(t0), 2.0);
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM jobs"), "0");
  EXPECT_EQ(scalar(db, "SELECT status FROM runs"), "interrupted");
}

}  // namespace
}  // namespace rotorsweep::study_test
