/// \file sweep_failure_test.cpp
/// Failure isolation, retries, timeouts, interrupts and provenance of a sweep.

#include <gtest/gtest.h>

#include <regex>

#include "TestKinds.hpp"
#include "scheduler/Database.hpp"
#include "scheduler/Interrupt.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_registry;
using testing::echo_study;
using testing::query_text;
using testing::quiet;
using testing::TempDir;

TEST(SweepFailure, PhysicsFailureIsStoredAndTheRestCompletes) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,-2,3,4]}])");
  const SweepReport r = Sweep(kinds, quiet()).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_EQ(r.computed_ok, 3u);
  EXPECT_EQ(r.computed_failed, 1u);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].point, 1u);
  EXPECT_EQ(r.failures[0].error, "trim did not converge at x=-2");
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT error FROM study_s WHERE point_index = 1"),
            "trim did not converge at x=-2");
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT group_concat(status) FROM study_s"),
            "ok,failed,ok,ok");
  // A plain re-run keeps the failure (and still exits 1); --retry-failed runs it again.
  const SweepReport again = Sweep(kinds, quiet()).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(again.exit_code(), 1);
  EXPECT_EQ(counters->runs, 4);
  ASSERT_EQ(again.failures.size(), 1u);
  EXPECT_TRUE(again.failures[0].from_cache);
  SweepOptions retry = quiet();
  retry.retry_failed = true;
  const SweepReport retried = Sweep(kinds, retry).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(counters->runs, 5);
  EXPECT_EQ(retried.plan.to_run.size(), 1u);
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT attempts FROM jobs WHERE status = 'failed'"),
            "2");
}

TEST(SweepFailure, ExceptionIsIsolatedAndRetried) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2]},
                                                  {"path":"/throw","values":[false,true]}])");
  SweepOptions o = quiet();
  o.retries = 2;
  const SweepReport r = Sweep(kinds, o).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(r.exit_code(), 1);
  EXPECT_EQ(r.computed_ok, 2u);
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_EQ(r.failures[0].error, "kaboom at x=1");
  EXPECT_EQ(counters->runs, 2 + 2 * 3);  // two ok, two thrown three times each
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT max(attempts) FROM jobs"), "3");
  EXPECT_EQ(
      query_text(dir.file("db.sqlite"),
                 "SELECT json_extract(result, '$.error') FROM results JOIN jobs USING(job_key) "
                 "WHERE status = 'failed' ORDER BY error LIMIT 1"),
      "kaboom at x=1");
}

TEST(SweepFailure, TimeoutIsRecorded) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/sleep_ms","values":[0,300]}])");
  SweepOptions o = quiet();
  o.timeout_s = 0.15;
  const SweepReport r = Sweep(kinds, o).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(r.exit_code(), 1);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].status, "timeout");
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT status FROM study_s WHERE point_index = 1"),
            "timeout");
  o.retry_failed = true;
  o.timeout_s = 0;
  EXPECT_EQ(Sweep(kinds, o).run(study, dir.file("db.sqlite")).exit_code(), 0);
}

TEST(SweepFailure, InterruptStopsDispatchKeepsCommittedResults) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  JobKindRegistry kinds;
  JobKind k = testing::echo_kind(counters);
  const auto inner = k.run;
  k.run = [inner](const nlohmann::json& spec, int threads) {
    if (spec["x"] == 3) request_interrupt();  // as if Ctrl-C arrived while x=3 runs
    return inner(spec, threads);
  };
  kinds.add(k);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[0,1,2,3,4,5,6,7,8,9]}])");
  const SweepReport r = Sweep(kinds, quiet(1)).run(study, dir.file("db.sqlite"));
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.exit_code(), 130);
  EXPECT_EQ(r.computed_ok, 4u);  // 0..3: the running job finished and was committed
  EXPECT_EQ(r.not_started, 6u);
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT count(*) FROM jobs WHERE status = 'ok'"),
            "4");
  EXPECT_EQ(query_text(dir.file("db.sqlite"), "SELECT status || ' ' || exit_code FROM runs"),
            "interrupted 130");
  clear_interrupt();
  JobKindRegistry plain = echo_registry(counters);
  const SweepReport rest = Sweep(plain, quiet()).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(rest.exit_code(), 0);
  EXPECT_EQ(rest.plan.cached_ok, 4u);
  EXPECT_EQ(rest.computed_ok, 6u);
}

TEST(SweepProvenance, TimingIsProvenanceNotPhysics) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  SweepOptions o = quiet();
  o.command_line = "rotorsweep run s.json";
  o.user_tag = "nightly";
  Sweep(kinds, o).run(echo_study("s", R"("axes":[{"path":"/x","values":[1]}])"),
                      dir.file("db.sqlite"));
  const std::string db = dir.file("db.sqlite");
  EXPECT_EQ(query_text(db, "SELECT json_type(result, '$.summary.wall_s') IS NULL FROM results"),
            "1");
  EXPECT_EQ(query_text(db, "SELECT json_extract(result, '$.summary.iterations') FROM results"),
            "3");
  EXPECT_EQ(query_text(db, "SELECT json_type(solver_summary, '$.wall_s') FROM provenance"), "real");
  EXPECT_EQ(
      query_text(db,
                 "SELECT solver_wall_s = json_extract(solver_summary, '$.wall_s') FROM provenance"),
      "1");
  EXPECT_EQ(query_text(db, "SELECT sqlite_version FROM provenance"), sqlite3_libversion());
  EXPECT_EQ(
      query_text(
          db,
          "SELECT engine_version || '/' || model_version || '/' || eigen_version FROM provenance"),
      "test/m1/none");
  EXPECT_EQ(query_text(db, "SELECT omp_threads * workers <= 2 FROM provenance"), "1");
  EXPECT_EQ(query_text(db, "SELECT wall_s >= 0 AND cpu_s >= 0 FROM provenance"), "1");
  EXPECT_NE(query_text(db, "SELECT git_commit FROM provenance"), "");
  EXPECT_NE(query_text(db, "SELECT compiler FROM provenance"), "");
  const std::regex iso(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)");
  EXPECT_TRUE(std::regex_match(query_text(db, "SELECT started_at FROM provenance"), iso));
  EXPECT_TRUE(std::regex_match(query_text(db, "SELECT ended_at FROM runs"), iso));
  EXPECT_EQ(query_text(db, "SELECT command_line || '|' || user_tag || '|' || status FROM runs"),
            "rotorsweep run s.json|nightly|completed");
  EXPECT_EQ(query_text(db, "SELECT run_id FROM provenance"),
            query_text(db, "SELECT run_id FROM runs"));
}

TEST(SweepDeterminism, OneAndTwoWorkersStoreIdenticalPhysics) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study =
      echo_study("s", R"("axes":[{"path":"/x","range":{"start":-1,"stop":3,"num":41}},
                                                  {"path":"/scale","values":[0.5,2]}])");
  Sweep(kinds, quiet(1)).run(study, dir.file("one.sqlite"));
  Sweep(kinds, quiet(2)).run(study, dir.file("two.sqlite"));
  const char* sql =
      "SELECT group_concat(job_key || ' ' || status || ' ' || result, char(10)) FROM "
      "(SELECT * FROM jobs JOIN results USING(job_key) ORDER BY job_key)";
  const std::string one = query_text(dir.file("one.sqlite"), sql);
  EXPECT_EQ(one, query_text(dir.file("two.sqlite"), sql));
  EXPECT_GT(one.size(), 1000u);
}

}  // namespace
}  // namespace rotorsweep::sched
