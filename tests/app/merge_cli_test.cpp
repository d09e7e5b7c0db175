/// \file merge_cli_test.cpp
/// `rotorsweep merge` as a subprocess (consistency checks against a local run, no physics):
/// shards of `run --shard` merged equal the local run; a second merge says nothing new; a
/// missing shard exits 2 while the others merge; a tampered result is reported as a
/// determinism violation (exit 1); SIGKILL mid-merge leaves the main store sound with whole
/// shards only, and a re-merge completes it while a reader queries throughout.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

/// key|status|result of every job, in key order.
std::string physics(const std::string& db) {
  return scalar(db,
                "SELECT group_concat(x, char(10)) FROM (SELECT j.job_key || '|' || j.status || "
                "'|' || r.result AS x FROM jobs j JOIN results r ON r.job_id = j.job_id ORDER BY "
                "j.job_key)");
}

/// "K/N" (appended piecewise: GCC 12 warns falsely about to_string(k) + "/N").
std::string shard_arg(int k, int n) {
  std::string out = std::to_string(k);
  out += '/';
  out += std::to_string(n);
  return out;
}

/// "sK.sqlite" in the working directory.
std::string shard_db(const Workdir& w, int k) {
  std::string name = "s";
  name += std::to_string(k);
  name += ".sqlite";
  return w.path(name);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(MergeCli, ShardsMergedEqualTheLocalRunAndASecondMergeIsANoOp) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("mc", 30, 0));
  ASSERT_EQ(w.run({"run", study, "--db", w.path("local.sqlite"), "--progress", "none"}).code, 0);
  std::vector<std::string> merge{"merge", "--db", w.path("main.sqlite")};
  for (int k = 0; k < 3; ++k) {
    const std::string shard = shard_db(w, k);
    const auto r =
        w.run({"run", study, "--shard", shard_arg(k, 3), "--db", shard, "--progress", "none"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "(shard " + shard_arg(k, 3) + ")")) << r.out;
    merge.push_back(shard);
  }
  const auto first = w.run(merge);
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  EXPECT_EQ(physics(w.path("main.sqlite")), physics(w.path("local.sqlite")));
  EXPECT_EQ(scalar(w.path("main.sqlite"), "SELECT count(*) FROM study_mc WHERE status = 'ok'"),
            "30");
  const auto second = w.run(merge);
  EXPECT_EQ(second.code, 0);
  EXPECT_EQ(std::count(second.out.begin(), second.out.end(), '\n'), 3);
  EXPECT_TRUE(contains(second.out, "nothing new")) << second.out;
  const auto status = w.run({"status", "--db", w.path("main.sqlite")});
  EXPECT_TRUE(contains(status.out, "merged stores")) << status.out;
  EXPECT_TRUE(contains(status.out, "s2.sqlite")) << status.out;

  // A missing shard: exit 2 naming it; the others still merge (here: nothing new).
  const auto missing =
      w.run({"merge", "--db", w.path("main.sqlite"), w.path("nope.sqlite"), w.path("s0.sqlite")});
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.err, "nope.sqlite")) << missing.err;
  EXPECT_TRUE(contains(missing.out, "s0.sqlite: nothing new")) << missing.out;
}

TEST(MergeCli, ATamperedResultIsReportedAsADeterminismViolation) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("mt", 4, 0));
  ASSERT_EQ(w.run({"run", study, "--db", w.path("a.sqlite"), "--progress", "none"}).code, 0);
  ASSERT_EQ(w.run({"run", study, "--db", w.path("b.sqlite"), "--progress", "none"}).code, 0);
  {
    sched::Database b(w.path("b.sqlite"), sched::Database::Mode::read_write);
    b.exec(
        "UPDATE results SET result = json_set(result, '$.value', 1e-300) WHERE job_id = (SELECT "
        "min(job_id) FROM results)");
  }
  const auto r = w.run({"merge", "--db", w.path("a.sqlite"), w.path("b.sqlite")});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "DETERMINISM VIOLATION: 1 job")) << r.out;
  EXPECT_EQ(scalar(w.path("a.sqlite"), "SELECT count(*) FROM merge_conflicts"), "1");
  EXPECT_EQ(scalar(w.path("a.sqlite"),
                   "SELECT json_extract(other_result, '$.value') FROM merge_conflicts"),
            "1.0e-300");
}

TEST(MergeCli, SigkillMidMergeLeavesWholeShardsAndAReMergeCompletes) {
  Workdir w;
  constexpr int kShards = 4;
  constexpr int kPoints = 16000;  // 4000 per shard: each merge takes tens of ms
  const std::string study = w.write("s.json", sleep_study("mk", kPoints, 0));
  std::vector<std::string> merge{"merge", "--db", w.path("main.sqlite")};
  std::vector<int> sizes;
  for (int k = 0; k < kShards; ++k) {
    const std::string shard = shard_db(w, k);
    const auto r = w.run(
        {"run", study, "--shard", shard_arg(k, kShards), "--db", shard, "--progress", "none"});
    ASSERT_EQ(r.code, 0) << r.err;
    sizes.push_back(std::atoi(scalar(shard, "SELECT count(*) FROM jobs").c_str()));
    merge.push_back(shard);
  }
  const std::string main_db = w.path("main.sqlite");
  auto child = w.start(merge);
  // Kill as soon as the first shard is committed (polled every millisecond).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::atoi(scalar(main_db, "SELECT count(*) FROM merges").c_str()) < 1 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  child->signal(SIGKILL);
  EXPECT_EQ(child->wait(), 128 + SIGKILL);
  const int merged = std::atoi(scalar(main_db, "SELECT count(*) FROM merges").c_str());
  EXPECT_LT(merged, kShards) << "the kill came after the merge: nothing was interrupted";
  EXPECT_EQ(scalar(main_db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(scalar(main_db, "PRAGMA foreign_key_check"), "");
  // Whole shards only: the jobs are those of the first `merged` shards, each with its result
  // and provenance.
  int expected = 0;
  for (int k = 0; k < merged; ++k) expected += sizes[k];
  EXPECT_EQ(scalar(main_db, "SELECT count(*) FROM jobs"), std::to_string(expected));
  EXPECT_EQ(scalar(main_db, "SELECT count(*) FROM results"), std::to_string(expected));
  EXPECT_EQ(scalar(main_db, "SELECT count(*) FROM job_provenance"), std::to_string(expected));

  // Re-merge while a reader queries the main store all along: it never fails.
  std::atomic<bool> done{false};
  std::atomic<int> reads{0};
  std::atomic<int> failures{0};
  std::thread reader([&] {
    while (!done) {
      try {
        sched::Database d(main_db, sched::Database::Mode::read_only);
        sched::Statement st = d.prepare("SELECT count(*), sum(length(result)) FROM results");
        st.step();
        ++reads;
      } catch (const std::exception&) {
        ++failures;
      }
    }
  });
  const auto again = w.run(merge);
  done = true;
  reader.join();
  EXPECT_EQ(again.code, 0) << again.out << again.err;
  EXPECT_EQ(failures, 0);
  EXPECT_GT(reads, 0);
  EXPECT_EQ(scalar(main_db, "SELECT count(*) FROM jobs"), std::to_string(kPoints));
  EXPECT_EQ(scalar(main_db, "SELECT count(DISTINCT job_key) FROM results"),
            std::to_string(kPoints));
  EXPECT_EQ(scalar(main_db, "SELECT count(*) FROM study_mk WHERE status = 'ok'"),
            std::to_string(kPoints));
  EXPECT_EQ(scalar(main_db, "PRAGMA integrity_check"), "ok");
}

}  // namespace
}  // namespace rotorsweep::study_test
