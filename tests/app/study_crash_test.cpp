/// \file study_crash_test.cpp
/// The real binary killed mid-sweep: SIGKILL leaves exactly one ok result per finished point
/// and a sound database; SIGINT exits 130 keeping committed results; readers querying while a
/// sweep writes never fail.

#include <gtest/gtest.h>

#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

constexpr int kPoints = 60;

std::string ok_count(const std::string& db) {
  return scalar(db, "SELECT count(*) FROM jobs WHERE status = 'ok'");
}

TEST(StudyCrash, SigkillMidSweepThenReRunLeavesOneOkResultPerPoint) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("crash", kPoints, 40));
  const std::string db = w.path("crash.sqlite");
  auto child = w.start({"run", study, "--db", db, "-j", "2", "--progress", "none"});
  ASSERT_TRUE(eventually([&] { return std::atoi(ok_count(db).c_str()) >= 10; }));
  child->signal(SIGKILL);
  EXPECT_EQ(child->wait(), 128 + SIGKILL);
  const int before = std::atoi(ok_count(db).c_str());
  EXPECT_GE(before, 10);
  EXPECT_LT(before, kPoints);
  EXPECT_EQ(scalar(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(scalar(db, "SELECT status FROM runs"), "running");  // never finished

  const auto rerun = w.run({"run", study, "--db", db, "-j", "2", "--progress", "none"});
  EXPECT_EQ(rerun.code, 0) << rerun.out << rerun.err;
  EXPECT_NE(rerun.out.find(std::to_string(before) + " cached ok"), std::string::npos) << rerun.out;
  EXPECT_EQ(scalar(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM results"), std::to_string(kPoints));
  EXPECT_EQ(scalar(db, "SELECT count(DISTINCT job_key) FROM results"), std::to_string(kPoints));
  EXPECT_EQ(ok_count(db), std::to_string(kPoints));
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM provenance"), std::to_string(kPoints));
  EXPECT_EQ(
      scalar(db, "SELECT count(*) FROM study_crash WHERE status = 'ok' AND value IS NOT NULL"),
      std::to_string(kPoints));
  // Every job ran exactly once: the killed run's results were reused, not recomputed.
  EXPECT_EQ(scalar(db, "SELECT max(attempts) FROM jobs"), "1");
}

TEST(StudyCrash, SigintExits130AndKeepsCommittedResults) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("intr", kPoints, 40));
  const std::string db = w.path("intr.sqlite");
  auto child = w.start({"run", study, "--db", db, "-j", "2", "--progress", "plain"});
  ASSERT_TRUE(eventually([&] { return std::atoi(ok_count(db).c_str()) >= 5; }));
  child->signal(SIGINT);
  EXPECT_EQ(child->wait(), 130) << child->err();
  const int kept = std::atoi(ok_count(db).c_str());
  EXPECT_GE(kept, 5);
  EXPECT_LT(kept, kPoints);
  EXPECT_NE(child->err().find("interrupted"), std::string::npos) << child->err();
  EXPECT_EQ(scalar(db, "SELECT status || ' ' || exit_code FROM runs"), "interrupted 130");
  EXPECT_EQ(scalar(db, "SELECT computed_ok FROM runs"), std::to_string(kept));
  EXPECT_EQ(scalar(db, "PRAGMA integrity_check"), "ok");
  const auto rest = w.run({"run", study, "--db", db, "--progress", "none"});
  EXPECT_EQ(rest.code, 0);
  EXPECT_EQ(ok_count(db), std::to_string(kPoints));
}

TEST(StudyCrash, ReaderQueryingWhileASweepWritesNeverFails) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("busy", 400, 2));
  const std::string db = w.path("busy.sqlite");
  auto child = w.start({"run", study, "--db", db, "-j", "2", "--progress", "none"});
  ASSERT_TRUE(eventually([&] { return !scalar(db, "SELECT count(*) FROM jobs").empty(); }));
  int queries = 0;
  while (std::atoi(ok_count(db).c_str()) < 400 && queries < 200) {
    const auto q =
        w.run({"query", "--db", db, "--sql", "SELECT count(*), sum(status = 'ok') FROM study_busy",
               "--format", "csv"});
    ASSERT_EQ(q.code, 0) << q.err;
    ++queries;
  }
  EXPECT_EQ(child->wait(), 0);
  EXPECT_GT(queries, 0);
}

}  // namespace
}  // namespace rotorsweep::study_test
