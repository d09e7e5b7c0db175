/// \file merge_test.cpp
/// Merging stores (consistency checks of the merge against a local run of the same study,
/// not physics validation): shards merged equal the local run job by job; a second merge
/// changes no byte; ok is never replaced by failed and replaces it; two differing ok results
/// of one key are a recorded conflict; runs, builds and provenance come along; a shard that
/// started from a copy of the main store adds only its new jobs and runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "TestKinds.hpp"
#include "scheduler/Shard.hpp"
#include "scheduler/StoreMerge.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_kind;
using testing::echo_registry;
using testing::echo_study;
using testing::query_int;
using testing::query_text;
using testing::quiet;
using testing::TempDir;

/// key -> "status|error|result" of every job of a store: the physics fields and job state.
std::map<std::string, std::string> physics(const std::string& db) {
  Database d(db, Database::Mode::read_only);
  Statement st = d.prepare(
      "SELECT j.job_key, j.status || '|' || COALESCE(j.error, '') || '|' || r.result FROM jobs "
      "j JOIN results r ON r.job_id = j.job_id");
  std::map<std::string, std::string> out;
  while (st.step()) out[st.column_text(0)] = st.column_text(1);
  return out;
}

/// Every row of every table, in rowid order: equal dumps are equal stores.
std::string dump(const std::string& db) {
  Database d(db, Database::Mode::read_only);
  std::vector<std::string> tables;
  {
    Statement st = d.prepare("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
    while (st.step()) tables.push_back(st.column_text(0));
  }
  std::string out;
  for (const std::string& t : tables) {
    Statement st = d.prepare("SELECT * FROM \"" + t + "\"");
    out += "[" + t + "]\n";
    while (st.step()) {
      for (int c = 0; c < st.column_count(); ++c) {
        out += st.is_null(c) ? "NULL" : st.column_text(c);
        out += "\t";
      }
      out += "\n";
    }
  }
  return out;
}

SweepOptions shard_options(std::uint32_t k, std::uint32_t n) {
  SweepOptions o = quiet();
  const Shard shard{k, n};
  o.job_filter = [shard](const std::string& key) { return in_shard(key, shard); };
  return o;
}

/// x from -2 (two failed jobs) to 37.
const char* kAxes = R"("axes":[{"path":"/x","range":{"start":-2,"stop":37,"step":1}}])";

TEST(Merge, ShardsMergedEqualALocalRunJobByJob) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("m", kAxes);
  const std::string local = dir.file("local.sqlite");
  EXPECT_EQ(Sweep(kinds, quiet(1)).run(study, local).exit_code(), 1);  // x < 0 fails

  const std::string main_db = dir.file("main.sqlite");
  Store main = Store::open_for_writing(main_db);
  std::uint64_t added = 0;
  for (std::uint32_t k = 0; k < 3; ++k) {
    const std::string shard = dir.file("s" + std::to_string(k) + ".sqlite");
    Sweep(kinds, shard_options(k, 3)).run(study, shard);
    const MergeReport r = merge_store(main, shard);
    EXPECT_TRUE(r.changed);
    EXPECT_EQ(r.conflicts, 0u);
    EXPECT_EQ(r.runs_added, 1u);
    added += r.jobs_added;
  }
  EXPECT_EQ(added, 40u);
  EXPECT_EQ(physics(main_db), physics(local));
  // The study and its view, as a local run leaves them.
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM study_m WHERE status = 'ok'"), 38);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM study_m WHERE status = 'failed'"), 2);
  EXPECT_EQ(query_text(main_db, "SELECT points_hash FROM studies"),
            query_text(local, "SELECT points_hash FROM studies"));
  const std::string view_sql =
      "SELECT group_concat(point_index || ':' || x || ':' || status || ':' || job_key, ' ') FROM "
      "(SELECT * FROM study_m ORDER BY point_index)";
  EXPECT_EQ(query_text(main_db, view_sql), query_text(local, view_sql));
  // Provenance of every job, pointing at the run of its own shard (3 runs, one build).
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM provenance"), 40);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM runs"), 3);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM builds"), 1);
  EXPECT_EQ(query_int(main_db, "SELECT count(DISTINCT run_id) FROM job_provenance"), 3);
  EXPECT_EQ(query_int(main_db,
                      "SELECT count(*) FROM jobs j JOIN job_provenance p ON p.job_id = j.job_id "
                      "WHERE p.run_id IS NOT j.last_run_id"),
            0);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM merges"), 3);
  EXPECT_EQ(query_text(main_db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(main_db, "PRAGMA foreign_key_check"), "<no row>");
}

TEST(Merge, MergingTwiceChangesNoByte) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("m", kAxes);
  const std::string main_db = dir.file("main.sqlite");
  const std::string a = dir.file("a.sqlite");
  const std::string b = dir.file("b.sqlite");
  Sweep(kinds, shard_options(0, 2)).run(study, a);
  Sweep(kinds, shard_options(1, 2)).run(study, b);
  {
    Store main = Store::open_for_writing(main_db);
    merge_store(main, a);
    merge_store(main, b);
  }
  const std::string before = dump(main_db);
  Store main = Store::open_for_writing(main_db);
  for (const std::string& s : {a, b, a}) {
    const MergeReport again = merge_store(main, s);
    EXPECT_FALSE(again.changed);
    EXPECT_EQ(again.jobs_added + again.jobs_replaced + again.runs_added + again.builds_added, 0u);
    EXPECT_GT(again.jobs_kept, 0u);
  }
  EXPECT_EQ(dump(main_db), before);
}

/// test.echo/1 under the same name and model version (so the same keys) that succeeds for
/// x < 0 too and adds `shift` to its value: another build that computes other numbers.
JobKindRegistry variant_registry(double shift) {
  JobKind k = echo_kind(std::make_shared<Counters>());
  k.run = [shift](const nlohmann::json& spec, int) {
    return nlohmann::json{{"schema", "rotorsweep.result/1"},
                          {"status", "ok"},
                          {"value", spec.value("x", 0.0) + shift}};
  };
  JobKindRegistry r;
  r.add(k);
  return r;
}

TEST(Merge, OkIsNeverReplacedByFailedAndReplacesIt) {
  TempDir dir;
  const Study study = echo_study("m", R"("axes":[{"path":"/x","values":[-1, 1]}])");
  const std::string failing = dir.file("failing.sqlite");  // x = -1 failed
  const std::string fixed = dir.file("fixed.sqlite");      // x = -1 ok
  EXPECT_EQ(
      Sweep(echo_registry(std::make_shared<Counters>()), quiet()).run(study, failing).exit_code(),
      1);
  EXPECT_EQ(Sweep(variant_registry(0), quiet()).run(study, fixed).exit_code(), 0);
  const std::string key_sql = "SELECT job_key FROM jobs WHERE json_extract(spec, '$.x') = -1";
  const std::string key = query_text(failing, key_sql);
  ASSERT_EQ(key, query_text(fixed, key_sql));
  const std::string status_sql = "SELECT status FROM jobs WHERE job_key = '" + key + "'";

  const std::string ok_first = dir.file("ok_first.sqlite");
  {
    Store main = Store::open_for_writing(ok_first);
    merge_store(main, fixed);
    const MergeReport r = merge_store(main, failing);
    EXPECT_EQ(r.jobs_replaced, 0u);
  }
  EXPECT_EQ(query_text(ok_first, status_sql), "ok");
  const std::string failed_first = dir.file("failed_first.sqlite");
  {
    Store main = Store::open_for_writing(failed_first);
    merge_store(main, failing);
    EXPECT_EQ(query_text(failed_first, status_sql), "failed");
    const MergeReport r = merge_store(main, fixed);
    EXPECT_EQ(r.jobs_replaced, 1u);
  }
  EXPECT_EQ(query_text(failed_first, status_sql), "ok");
  EXPECT_EQ(query_int(failed_first, "SELECT error IS NULL FROM jobs WHERE job_key = '" + key + "'"),
            1);
  // The replaced job's result and provenance are the ok source's.
  EXPECT_EQ(query_text(failed_first,
                       "SELECT r.result FROM results r JOIN jobs j USING(job_id) "
                       "WHERE j.job_key = '" +
                           key + "'"),
            query_text(fixed,
                       "SELECT r.result FROM results r JOIN jobs j USING(job_id) "
                       "WHERE j.job_key = '" +
                           key + "'"));
  EXPECT_EQ(query_int(failed_first,
                      "SELECT count(*) FROM jobs WHERE status = 'ok' AND error "
                      "IS NOT NULL"),
            0);
  EXPECT_EQ(query_text(failed_first,
                       "SELECT r.command_line FROM job_provenance p JOIN jobs j USING(job_id) "
                       "JOIN runs r ON r.run_id = p.run_id WHERE j.job_key = '" +
                           key + "'"),
            query_text(fixed, "SELECT command_line FROM runs"));
}

TEST(Merge, DifferingOkResultsOfOneKeyAreAConflictBothKept) {
  TempDir dir;
  const Study study = echo_study("m", R"("axes":[{"path":"/x","values":[1, 2, 3]}])");
  const std::string a = dir.file("a.sqlite");
  const std::string b = dir.file("b.sqlite");
  Sweep(variant_registry(0), quiet()).run(study, a);
  Sweep(variant_registry(1e-12), quiet()).run(study, b);  // every result differs in /value
  const std::string main_db = dir.file("main.sqlite");
  Store main = Store::open_for_writing(main_db);
  EXPECT_EQ(merge_store(main, a).conflicts, 0u);
  const MergeReport r = merge_store(main, b);
  EXPECT_EQ(r.conflicts, 3u);
  EXPECT_EQ(r.conflicts_new, 3u);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM merge_conflicts"), 3);
  // The store keeps its own results; both texts are in the record, with the other's run.
  EXPECT_EQ(physics(main_db), physics(a));
  EXPECT_EQ(query_int(main_db,
                      "SELECT count(*) FROM merge_conflicts c JOIN results r ON r.job_key = "
                      "c.job_key WHERE c.kept_result = r.result AND c.other_result <> r.result "
                      "AND c.other_run_id IS NOT NULL AND c.other_host IS NOT NULL"),
            3);
  // Known conflicts are reported again, but not recorded twice.
  const std::string before = dump(main_db);
  const MergeReport again = merge_store(main, b);
  EXPECT_EQ(again.conflicts, 3u);
  EXPECT_EQ(again.conflicts_new, 0u);
  EXPECT_EQ(dump(main_db), before);
  // A store merged from shards hands its recorded conflicts on (a merge tree keeps them).
  const std::string top = dir.file("top.sqlite");
  Store top_store = Store::open_for_writing(top);
  const MergeReport up = merge_store(top_store, main_db);
  EXPECT_EQ(up.conflicts, 3u);
  EXPECT_EQ(query_int(top, "SELECT count(*) FROM merge_conflicts"), 3);
}

TEST(Merge, ShardStartedFromACopyOfMainAddsOnlyItsNewWork) {
  TempDir dir;
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const std::string main_db = dir.file("main.sqlite");
  Sweep(kinds, quiet())
      .run(echo_study("m", R"("axes":[{"path":"/x","values":[1,2,3,4]}])"), main_db);
  const std::string copy = dir.file("copy.sqlite");
  std::filesystem::copy_file(main_db, copy);  // the store closed: its file is complete
  const Study grown = echo_study("m", R"("axes":[{"path":"/x","values":[1,2,3,4,5,6,7,8]}])");
  const int before = counters->runs;
  const SweepReport shard = Sweep(kinds, quiet()).run(grown, copy);
  EXPECT_EQ(shard.plan.cached_ok, 4u);
  EXPECT_EQ(counters->runs - before, 4);
  Store main = Store::open_for_writing(main_db);
  const MergeReport r = merge_store(main, copy);
  EXPECT_EQ(r.jobs_added, 4u);
  EXPECT_EQ(r.jobs_kept, 4u);
  EXPECT_EQ(r.runs_added, 1u) << "the copied run is the same run";
  EXPECT_EQ(r.builds_added, 0u);
  EXPECT_EQ(r.studies_changed, 1u) << "the grown definition is the newer one";
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM runs"), 2);
  EXPECT_EQ(query_int(main_db, "SELECT num_points FROM studies"), 8);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM study_m WHERE status = 'ok'"), 8);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM study_history"), 1);
  EXPECT_EQ(physics(main_db), physics(copy));
}

TEST(Merge, TheSourceIsNeverWritten) {
  // Merging a store into a fresh one (how a Slurm shard starts from the main store) leaves
  // the source as it was: its study view too, which the new store creates under the same name.
  TempDir dir;
  const std::string source = dir.file("source.sqlite");
  Sweep(echo_registry(std::make_shared<Counters>()), quiet()).run(echo_study("m", kAxes), source);
  const std::string before = dump(source);
  const std::string view_sql = "SELECT count(*) FROM study_m";
  ASSERT_EQ(query_int(source, view_sql), 40);
  {
    Store fresh = Store::open_for_writing(dir.file("fresh.sqlite"));
    EXPECT_EQ(merge_store(fresh, source).jobs_added, 40u);
  }
  EXPECT_EQ(dump(source), before);
  EXPECT_EQ(query_int(source, view_sql), 40);
  EXPECT_EQ(query_int(dir.file("fresh.sqlite"), view_sql), 40);
}

TEST(Merge, RefusesWhatIsNotAStoreAndWritesNothing) {
  TempDir dir;
  const std::string main_db = dir.file("main.sqlite");
  Store main = Store::open_for_writing(main_db);
  EXPECT_THROW(merge_store(main, dir.file("missing.sqlite")), std::runtime_error);
  { Database empty(dir.file("empty.sqlite"), Database::Mode::read_write); }
  EXPECT_THROW(merge_store(main, dir.file("empty.sqlite")), std::runtime_error);
  EXPECT_EQ(query_int(main_db, "SELECT count(*) FROM merges"), 0);
}

}  // namespace
}  // namespace rotorsweep::sched
