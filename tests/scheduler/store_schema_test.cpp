/// \file store_schema_test.cpp
/// Store schema version 2: a version-1 store migrates with its provenance intact (read
/// through the `provenance` view), a sweep writes one `builds` row shared by all its jobs,
/// the writer's cache of build ids survives neither a rollback nor a new connection.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestKinds.hpp"
#include "scheduler/Database.hpp"
#include "scheduler/Store.hpp"
#include "scheduler/StoreLookupSchema.hpp"
#include "scheduler/StoreSchema.hpp"
#include "scheduler/Sweep.hpp"
#include "scheduler/SystemFacts.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_registry;
using testing::echo_study;
using testing::query_int;
using testing::query_text;
using testing::quiet;
using testing::TempDir;

/// Every row of a query, each column as SQL text (quote(): type and value), plus a header
/// row of the column names.
std::vector<std::vector<std::string>> rows_of(Database& db, const std::string& sql) {
  Statement st = db.prepare(sql);
  std::vector<std::vector<std::string>> rows(1);
  for (int c = 0; c < st.column_count(); ++c) rows[0].push_back(st.column_name(c));
  while (st.step()) {
    std::vector<std::string> row;
    for (int c = 0; c < st.column_count(); ++c) {
      switch (st.column_type(c)) {
        case SQLITE_NULL:
          row.push_back("NULL");
          break;
        case SQLITE_INTEGER:
          row.push_back("int " + std::to_string(st.column_int(c)));
          break;
        case SQLITE_FLOAT:
          row.push_back("real " + std::to_string(st.column_double(c)));
          break;
        default:
          row.push_back("text " + st.column_text(c));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

/// A store as rotorsweep wrote it with schema version 1: three finished jobs, two of them
/// from the same build, the third from a dirty build on another host with no engine info.
void write_version1_store(const std::string& path) {
  Database db(path, Database::Mode::read_write);
  migrate_store(db, 1);
  db.exec(R"sql(
    INSERT INTO runs(run_id, command_line, study, started_at, host, workers, omp_threads,
                     rotorsweep_version)
      VALUES(1, 'rotorsweep run a.json', 'a', '2026-01-01T00:00:00.000Z', 'h1', 2, 1, '0.1.0');
    INSERT INTO jobs(job_id, job_key, kind, analysis, model_version, spec, spec_hash, status,
                     error, attempts, first_run_id, last_run_id, created_at, updated_at)
      VALUES(1, 'k1', 'test.echo/1', NULL, 'm1', '{"x":1}', 'h', 'ok', NULL, 1, 1, 1, 't', 't'),
            (2, 'k2', 'test.echo/1', NULL, 'm1', '{"x":2}', 'h', 'ok', NULL, 1, 1, 1, 't', 't'),
            (3, 'k3', 'test.echo/1', NULL, 'm1', '{"x":-1}', 'h', 'failed', 'no trim', 2, 1,
             1, 't', 't');
    INSERT INTO results(job_id, job_key, result)
      VALUES(1, 'k1', '{"value":1}'), (2, 'k2', '{"value":2}'), (3, 'k3', '{"status":"failed"}');
    INSERT INTO provenance VALUES
      (1, 'k1', 1, '0.1.0', 'm1', 'abc', 0, 'GNU 12', '-O3', 'Release', '3.4', '6.4', '3.40.1',
       '3.11', 'h1', 2, 1, '2026-01-01T00:00:00.000Z', '2026-01-01T00:00:01.000Z', 1.5, 1.25,
       1.0, '{"iterations":3,"wall_s":1.0}', '{"version":"0.1.0"}'),
      (2, 'k2', 1, '0.1.0', 'm1', 'abc', 0, 'GNU 12', '-O3', 'Release', '3.4', '6.4', '3.40.1',
       '3.11', 'h1', 2, 1, '2026-01-01T00:00:01.000Z', '2026-01-01T00:00:02.000Z', 0.5, 0.25,
       NULL, NULL, '{"version":"0.1.0"}'),
      (3, 'k3', NULL, '0.1.0', 'm1', 'abc', NULL, 'GNU 12', '-O3', 'Release', '3.4', '6.4',
       '3.40.1', '3.11', 'h2', 1, 2, '2026-01-01T00:00:02.000Z', '2026-01-01T00:00:03.000Z',
       2.0, 2.0, NULL, NULL, NULL);
  )sql");
}

TEST(StoreSchema, Version1StoreMigratesWithItsProvenanceIntact) {
  TempDir dir;
  const std::string path = dir.file("v1.sqlite");
  write_version1_store(path);
  const char* all = "SELECT * FROM provenance ORDER BY job_id";
  const char* unordered = "SELECT * FROM provenance";  // job_id order, as the table gave it
  const char* jobs = "SELECT * FROM study_jobs ORDER BY job_key";
  std::vector<std::vector<std::string>> before;
  std::vector<std::vector<std::string>> before_unordered;
  {
    Database db(path, Database::Mode::read_only);
    EXPECT_EQ(query_int(path, "PRAGMA user_version"), 1);
    before = rows_of(db, all);
    before_unordered = rows_of(db, unordered);
  }
  ASSERT_EQ(before.size(), 4u);  // header + 3 rows

  { Store store = Store::open_for_writing(path); }  // migrates

  Database db(path, Database::Mode::read_only);
  EXPECT_EQ(query_int(path, "PRAGMA user_version"), latest_store_schema_version());
  EXPECT_EQ(query_int(path, "SELECT count(*) FROM schema_migrations"),
            latest_store_schema_version());
  EXPECT_EQ(query_text(path, "SELECT type FROM sqlite_schema WHERE name = 'provenance'"), "view");
  // Same column names in the same order, same values with the same types.
  EXPECT_EQ(rows_of(db, all), before);
  EXPECT_EQ(rows_of(db, unordered), before_unordered);
  EXPECT_EQ(query_int(path, "SELECT count(*) FROM builds"), 2);
  EXPECT_EQ(query_int(path, "SELECT count(DISTINCT build_id) FROM job_provenance WHERE job_id < 3"),
            1);
  EXPECT_EQ(query_text(path, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(path, "PRAGMA foreign_key_check"), "<no row>");
  // study_jobs joins the per-job facts.
  EXPECT_EQ(rows_of(db, jobs).front().size(), 13u);
}

TEST(StoreSchema, FreshAndMigratedStoresHaveTheSameSchema) {
  TempDir dir;
  write_version1_store(dir.file("old.sqlite"));
  { Store migrated = Store::open_for_writing(dir.file("old.sqlite")); }
  { Store fresh = Store::open_for_writing(dir.file("new.sqlite")); }
  const char* schema =
      "SELECT group_concat(type || ' ' || name || ': ' || sql, char(10)) FROM "
      "(SELECT * FROM sqlite_schema ORDER BY name)";
  EXPECT_EQ(query_text(dir.file("old.sqlite"), schema), query_text(dir.file("new.sqlite"), schema));
}

TEST(StoreSchema, ASweepStoresOneBuildSharedByAllItsJobs) {
  TempDir dir;
  const std::string db = dir.file("a.sqlite");
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const std::string axes = R"("axes":[{"path":"/x","range":{"start":-1,"stop":3,"num":20}}])";
  Sweep(kinds, quiet(2)).run(echo_study("s", axes), db);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM job_provenance"), 20);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM builds"), 1);
  EXPECT_EQ(query_int(db,
                      "SELECT count(*) FROM provenance WHERE engine_version = 'test' AND "
                      "eigen_version = 'none' AND workers = 2 AND sqlite_version = '" +
                          std::string(sqlite3_libversion()) + "'"),
            20);
  EXPECT_EQ(query_text(db, "SELECT json_extract(engine_info, '$.version') FROM builds"), "test");
  // A new connection finds the stored build; other facts (here: -j) are another build.
  Sweep(kinds, quiet(2)).run(echo_study("t", R"("axes":[{"path":"/x","values":[7, 8]}])"), db);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM builds"), 1);
  Sweep(kinds, quiet(1)).run(echo_study("u", R"("axes":[{"path":"/x","values":[9]}])"), db);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM builds"), 2);
  EXPECT_EQ(query_int(db, "SELECT count(*) FROM provenance"), 23);
  EXPECT_EQ(query_text(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(query_text(db, "PRAGMA foreign_key_check"), "<no row>");
}

JobRecord record(int i, std::shared_ptr<const EngineFacts> engine) {
  JobRecord r;
  r.key = "key" + std::to_string(i);
  r.kind = "test.echo/1";
  r.model_version = "m1";
  r.spec = R"({"x":)" + std::to_string(i) + "}";
  r.status = "ok";
  r.result = R"({"value":)" + std::to_string(i) + "}";
  r.engine = std::move(engine);
  r.host = "h";
  r.started_at = r.ended_at = "2026-01-01T00:00:00.000Z";
  return r;
}

TEST(StoreSchema, BuildsAreMatchedByContentAndForgottenOnRollback) {
  TempDir dir;
  const std::string path = dir.file("a.sqlite");
  const nlohmann::json info = {{"version", "1.0"}, {"git_dirty", true}};
  {
    Store s = Store::open_for_writing(path);
    s.begin_immediate();
    ASSERT_TRUE(s.record_job(record(1, EngineFacts::from_info(info)), false));
    s.rollback();  // takes the builds row with it
    s.begin_immediate();
    ASSERT_TRUE(s.record_job(record(2, EngineFacts::from_info(info)), false));
    ASSERT_TRUE(s.record_job(record(3, EngineFacts::from_info(info)), false));  // equal facts
    ASSERT_TRUE(s.record_job(record(4, nullptr), false));  // unknown facts: another build
    s.commit();
  }
  EXPECT_EQ(query_int(path, "SELECT count(*) FROM builds"), 2);
  EXPECT_EQ(query_int(path, "SELECT count(*) FROM provenance WHERE git_dirty = 1"), 2);
  EXPECT_EQ(query_int(path,
                      "SELECT count(*) FROM provenance WHERE git_dirty IS NULL AND "
                      "engine_info IS NULL"),
            1);
  EXPECT_EQ(query_text(path, "PRAGMA foreign_key_check"), "<no row>");
}

TEST(SystemFacts, Iso8601Utc) {
  using std::chrono::milliseconds;
  const auto at = [](std::int64_t ms) {
    return iso8601_utc(std::chrono::system_clock::time_point(milliseconds(ms)));
  };
  EXPECT_EQ(at(0), "1970-01-01T00:00:00.000Z");
  EXPECT_EQ(at(951782399999), "2000-02-28T23:59:59.999Z");
  EXPECT_EQ(at(951782400000 + 86400000 + 7), "2000-03-01T00:00:00.007Z");  // after Feb 29
  EXPECT_EQ(at(1781452482123), "2026-06-14T15:54:42.123Z");
  EXPECT_EQ(at(4102444800000), "2100-01-01T00:00:00.000Z");
}

}  // namespace
}  // namespace rotorsweep::sched

namespace rotorsweep::sched {
namespace {

/// The cache lookup of every planned point reads the covering index alone (store schema step
/// 6): SQLite's own plan for find_job's statement says COVERING INDEX, so the jobs row with its
/// spec is never read for it.
TEST(StoreSchema, CacheLookupReadsTheCoveringIndexOnly) {
  TempDir dir;
  Store store = Store::open_for_writing(dir.file("lookup_plan.sqlite"));
  Statement plan = store.db().prepare(std::string("EXPLAIN QUERY PLAN ") + kFindJobSql);
  ASSERT_TRUE(plan.step());
  EXPECT_NE(plan.column_text(3).find("COVERING INDEX jobs_cache_lookup"), std::string::npos)
      << plan.column_text(3);
  EXPECT_FALSE(store.find_job(std::string(64, 'a')).has_value());
}

/// A plan reads the store read-only before the writer migrates it: on a version-5 store,
/// without the index, the lookup still works (through the UNIQUE index of job_key).
TEST(StoreSchema, CacheLookupWorksOnAStoreBeforeTheIndex) {
  TempDir dir;
  const std::string path = dir.file("v5.sqlite");
  {
    Database db(path, Database::Mode::read_write);
    migrate_store(db, 5);
  }
  Store store = Store::open_read_only(path);
  EXPECT_FALSE(store.find_job(std::string(64, 'a')).has_value());
  EXPECT_EQ(query_int(path, "PRAGMA user_version"), 5);
}

}  // namespace
}  // namespace rotorsweep::sched
