/// \file store_test.cpp
/// The store: schema version and migrations, read-only connections, readers during writes,
/// study views (SQL selectors agree with the C++ ones), writer batching.

#include <gtest/gtest.h>

#include <thread>

#include "TestKinds.hpp"
#include "scheduler/Database.hpp"
#include "scheduler/StoreSchema.hpp"
#include "scheduler/StoreWriter.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched {
namespace {

using testing::Counters;
using testing::echo_registry;
using testing::echo_study;
using testing::TempDir;

JobRecord record(int i) {
  JobRecord r;
  r.key = "key" + std::to_string(i);
  r.kind = "test.echo/1";
  r.model_version = "m1";
  r.spec = R"({"x":)" + std::to_string(i) + "}";
  r.status = "ok";
  r.result = R"({"status":"ok","value":)" + std::to_string(i) + "}";
  r.started_at = r.ended_at = "2026-01-01T00:00:00.000Z";
  return r;
}

TEST(Store, SchemaVersionAndMigrations) {
  TempDir dir;
  { Store s = Store::open_for_writing(dir.file("a.sqlite")); }
  { Store again = Store::open_for_writing(dir.file("a.sqlite")); }  // no-op
  Database db(dir.file("a.sqlite"), Database::Mode::read_only);
  Statement v = db.prepare("PRAGMA user_version");
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.column_int(0), latest_store_schema_version());
  Statement m = db.prepare("SELECT count(*), max(version) FROM schema_migrations");
  ASSERT_TRUE(m.step());
  EXPECT_EQ(m.column_int(0), latest_store_schema_version());
  Statement wal = db.prepare("PRAGMA journal_mode");
  ASSERT_TRUE(wal.step());
  EXPECT_EQ(wal.column_text(0), "wal");
}

TEST(Store, RefusesANewerSchema) {
  TempDir dir;
  { Store s = Store::open_for_writing(dir.file("a.sqlite")); }
  {
    Database db(dir.file("a.sqlite"), Database::Mode::read_write);
    db.exec("PRAGMA user_version = 999");
  }
  EXPECT_THROW(Store::open_for_writing(dir.file("a.sqlite")), std::runtime_error);
  EXPECT_THROW(Store::open_read_only(dir.file("a.sqlite")), std::runtime_error);
}

TEST(Store, ReadOnlyConnectionCannotWrite) {
  TempDir dir;
  { Store s = Store::open_for_writing(dir.file("a.sqlite")); }
  Store ro = Store::open_read_only(dir.file("a.sqlite"));
  EXPECT_THROW(ro.db().exec("DELETE FROM jobs"), std::runtime_error);
  EXPECT_THROW(Store::open_read_only(dir.file("missing.sqlite")), std::runtime_error);
}

TEST(Store, OkResultIsNotOverwrittenUnlessForced) {
  TempDir dir;
  Store s = Store::open_for_writing(dir.file("a.sqlite"));
  s.begin_immediate();
  EXPECT_TRUE(s.record_job(record(1), false));
  JobRecord again = record(1);
  again.result = R"({"status":"ok","value":"changed"})";
  EXPECT_FALSE(s.record_job(again, false));
  s.commit();
  Statement st = s.db().prepare("SELECT result FROM results");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_text(0), R"({"status":"ok","value":1})");
  st.reset();
  s.begin_immediate();
  EXPECT_TRUE(s.record_job(again, true));
  s.commit();
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_text(0), R"({"status":"ok","value":"changed"})");
}

TEST(StoreWriter, BatchesRecordsIntoFewTransactions) {
  TempDir dir;
  std::uint64_t transactions = 0;
  {
    StoreWriter w(dir.file("a.sqlite"), false);
    for (int i = 0; i < 5000; ++i) w.submit(record(i));
    w.flush();
    EXPECT_EQ(w.committed(), 5000u);
    transactions = w.transactions();
  }
  EXPECT_LT(transactions, 5000u);
  Store s = Store::open_read_only(dir.file("a.sqlite"));
  Statement st = s.db().prepare("SELECT count(*) FROM jobs JOIN results USING(job_key)");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_int(0), 5000);
}

TEST(StoreWriter, TaskErrorsReachTheCaller) {
  TempDir dir;
  StoreWriter w(dir.file("a.sqlite"), false);
  EXPECT_THROW(w.run_sync([](Store& s) { s.db().exec("INSERT INTO nope VALUES(1)"); }),
               std::runtime_error);
  w.run_sync([](Store& s) { s.db().exec("SELECT 1"); });  // still usable
  EXPECT_FALSE(w.error().has_value());
}

TEST(Store, ReaderDuringASweepNeverFails) {
  TempDir dir;
  const std::string db = dir.file("a.sqlite");
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  SweepOptions o;
  o.workers = 2;
  o.cores = 2;
  o.progress = ProgressMode::none;
  // Create the store first so that the reader can open it.
  Sweep(kinds, o).run(echo_study("seed", R"("axes":[{"path":"/x","values":[-1]}])"), db);
  std::atomic<bool> stop{false};
  std::atomic<int> reads{0};
  std::string reader_error;
  std::thread reader([&] {
    try {
      while (!stop) {
        Store ro = Store::open_read_only(db);
        Statement st = ro.db().prepare(
            "SELECT count(*), sum(status = 'ok') FROM jobs JOIN results USING(job_key)");
        st.step();
        Statement v = ro.db().prepare("SELECT count(*) FROM study_jobs");
        v.step();
        ++reads;
      }
    } catch (const std::exception& e) {
      reader_error = e.what();
    }
  });
  const SweepReport r = Sweep(kinds, o).run(
      echo_study("big", R"("axes":[{"path":"/x","range":{"start":0,"stop":1,"num":3000}}])"), db);
  stop = true;
  reader.join();
  EXPECT_EQ(reader_error, "");
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(r.computed_ok, 3000u);
}

TEST(Store, StudyViewMatchesTheCppSelectors) {
  TempDir dir;
  const std::string db = dir.file("a.sqlite");
  auto counters = std::make_shared<Counters>();
  const auto kinds = echo_registry(counters);
  const Study study = echo_study("view-test", R"("axes":[{"path":"/x","values":[0.5,2,-1]},
        {"path":"/scale","label":"gain","values":[1,3]}],
      "outputs":[{"name":"value","select":"/value"},
                 {"name":"b_sigma","select":"/modes/label=b/sigma"},
                 {"name":"first_label","select":"/modes/0/label"},
                 {"name":"missing","select":"/modes/label=zzz/sigma"},
                 {"name":"iterations","select":"/summary/iterations"}])");
  SweepOptions o;
  o.progress = ProgressMode::none;
  Sweep(kinds, o).run(study, db);
  Store ro = Store::open_read_only(db);
  EXPECT_EQ(ro.study_view("view-test"), "study_view_test");
  Statement st = ro.db().prepare(
      "SELECT v.point_index, v.x, v.gain, v.value, v.b_sigma, v.first_label, v.missing, "
      "v.iterations, v.status, r.result FROM study_view_test v "
      "LEFT JOIN results r USING(job_key) ORDER BY point_index");
  int rows = 0;
  while (st.step()) {
    ++rows;
    const std::string status = st.column_text(8);
    if (status != "ok") {
      EXPECT_TRUE(st.is_null(3));  // outputs only for ok results
      continue;
    }
    const nlohmann::json result = nlohmann::json::parse(st.column_text(9));
    EXPECT_DOUBLE_EQ(st.column_double(3), OutputSelector("/value").evaluate(result).get<double>());
    EXPECT_DOUBLE_EQ(st.column_double(4),
                     OutputSelector("/modes/label=b/sigma").evaluate(result).get<double>());
    EXPECT_EQ(st.column_text(5), "a");
    EXPECT_TRUE(st.is_null(6));
    EXPECT_EQ(st.column_int(7), 3);
  }
  EXPECT_EQ(rows, 6);
}

}  // namespace
}  // namespace rotorsweep::sched
