/// \file sweep_cache_test.cpp
/// Cache semantics: a re-run computes nothing, a grown study only the new points, --force
/// everything, --retry-failed the failed ones; two studies share results; invalid points
/// write nothing.

#include <gtest/gtest.h>

#include "TestKinds.hpp"
#include "scheduler/Database.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_registry;
using testing::echo_study;
using testing::query_int;
using testing::quiet;
using testing::TempDir;

TEST(SweepCache, ReRunComputesNothing) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2,3,4,5,6]}])");
  const SweepReport first = Sweep(kinds, quiet()).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(first.exit_code(), 0);
  EXPECT_EQ(first.computed_ok, 6u);
  EXPECT_EQ(counters->runs, 6);
  const SweepReport second = Sweep(kinds, quiet()).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(second.exit_code(), 0);
  EXPECT_EQ(second.plan.cached_ok, 6u);
  EXPECT_EQ(second.computed_ok, 0u);
  EXPECT_EQ(counters->runs, 6);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM runs"), 2);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM results"), 6);
}

TEST(SweepCache, GrownStudyComputesOnlyNewPoints) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  Sweep(kinds, quiet())
      .run(echo_study("s", R"("axes":[{"path":"/x","values":[1,2,3]}])"), dir.file("db.sqlite"));
  ASSERT_EQ(counters->runs, 3);
  const SweepReport grown =
      Sweep(kinds, quiet())
          .run(echo_study("s", R"("axes":[{"path":"/x","values":[0,1,2,3,4]}])"),
               dir.file("db.sqlite"));
  EXPECT_EQ(grown.exit_code(), 0);
  EXPECT_EQ(grown.plan.cached_ok, 3u);
  EXPECT_EQ(grown.plan.new_jobs, 2u);
  EXPECT_EQ(counters->runs, 5);
  // The study's points were rewritten: 5 points, indices 0..4, all ok.
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM study_points"), 5);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM study_s WHERE status = 'ok'"),
            5);
}

TEST(SweepCache, ForceRecomputes) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2,3]}])");
  Sweep(kinds, quiet()).run(study, dir.file("db.sqlite"));
  SweepOptions force = quiet();
  force.force = true;
  const SweepReport forced = Sweep(kinds, force).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(forced.computed_ok, 3u);
  EXPECT_EQ(counters->runs, 6);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT sum(attempts) FROM jobs"), 6);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM results"), 3);  // replaced
}

TEST(SweepCache, TwoStudiesSharingPointsShareResults) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  Sweep(kinds, quiet())
      .run(echo_study("a", R"("axes":[{"path":"/x","values":[1,2,3]}])"), dir.file("db.sqlite"));
  // Same jobs spelled differently (1.0, explicit default scale) plus one new point.
  const SweepReport b = Sweep(kinds, quiet())
                            .run(echo_study("b", R"("axes":[{"path":"/x","values":[3,1.0,2e0,7]},
                                 {"path":"/scale","values":[1]}])"),
                                 dir.file("db.sqlite"));
  EXPECT_EQ(b.plan.cached_ok, 3u);
  EXPECT_EQ(b.plan.new_jobs, 1u);
  EXPECT_EQ(counters->runs, 4);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM jobs"), 4);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM studies"), 2);
}

TEST(SweepCache, DuplicatePointsRunOnce) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  // scale 1 is the default: both values normalize to the same job.
  const SweepReport r = Sweep(kinds, quiet())
                            .run(echo_study("s", R"("axes":[{"path":"/scale","values":[1, 1.0]}])"),
                                 dir.file("db.sqlite"));
  EXPECT_EQ(r.plan.points.size(), 2u);
  EXPECT_EQ(r.plan.distinct_jobs, 1u);
  EXPECT_EQ(counters->runs, 1);
}

TEST(SweepCache, ModelVersionChangesEveryKey) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2]}])");
  JobKindRegistry v1;
  v1.add(testing::echo_kind(counters, "m1"));
  JobKindRegistry v2;
  v2.add(testing::echo_kind(counters, "m2"));
  Sweep(v1, quiet()).run(study, dir.file("db.sqlite"));
  const SweepReport r = Sweep(v2, quiet()).run(study, dir.file("db.sqlite"));
  EXPECT_EQ(r.plan.new_jobs, 2u);
  EXPECT_EQ(counters->runs, 4);
}

TEST(SweepCache, InvalidPointWritesNothing) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("s", R"("axes":[{"path":"/x","values":[1,2,"three",4]}])");
  try {
    Sweep(kinds, quiet()).run(study, dir.file("db.sqlite"));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "point 2 (x=\"three\"): /x: a number");
  }
  EXPECT_EQ(counters->runs, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("db.sqlite")));
  // With an existing store, the study is not recorded either.
  Sweep(kinds, quiet())
      .run(echo_study("other", R"("axes":[{"path":"/x","values":[1]}])"), dir.file("db.sqlite"));
  EXPECT_THROW(Sweep(kinds, quiet()).run(study, dir.file("db.sqlite")), std::runtime_error);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM studies WHERE name = 's'"), 0);
  EXPECT_EQ(query_int(dir.file("db.sqlite"), "SELECT count(*) FROM runs"), 1);
}

TEST(SweepCache, UnknownJobKindIsInvalidInput) {
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = Study::from_json(
      nlohmann::json::parse(
          R"({"schema":"rotorsweep.study/1","name":"u","base":{"schema":"nope/1"},"axes":[]})"),
      "");
  TempDir dir;
  try {
    Sweep(kinds, quiet()).plan(study, dir.file("db.sqlite"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("point 0 (no axes): /schema: unknown job kind", 0), 0u)
        << e.what();
  }
}

TEST(SweepCache, DryRunWritesNothing) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  SweepOptions dry = quiet();
  dry.dry_run = true;
  const SweepReport r =
      Sweep(kinds, dry)
          .run(echo_study("s", R"("axes":[{"path":"/x","values":[1,2]}])"), dir.file("db.sqlite"));
  EXPECT_EQ(r.plan.new_jobs, 2u);
  EXPECT_EQ(r.plan.to_run.size(), 2u);
  EXPECT_EQ(counters->runs, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("db.sqlite")));
}

TEST(SweepThreads, OpenMpThreadsTimesWorkersNeverExceedCores) {
  JobKindRegistry none;
  for (int cores : {1, 2, 3, 8}) {
    for (int workers : {1, 2, 3, 8, 16}) {
      SweepOptions o;
      o.cores = cores;
      o.workers = workers;
      const auto [w, t] = Sweep(none, o).threads();
      EXPECT_EQ(w, workers);
      EXPECT_GE(t, 1);
      if (workers <= cores) {
        EXPECT_LE(w * t, cores);
      }
      EXPECT_EQ(t, std::max(1, cores / workers));
    }
  }
}

}  // namespace
}  // namespace rotorsweep::sched
