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

namespace rotorsweep::study_test {
namespace {

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// Defect 1: JSON nested 70,000 deep segfaulted `job` and `validate` (the validator's error
// printer recursed on the value). A fixed nesting limit with an error naming the pointer.
TEST(HardenCli, DeeplyNestedJobIsRefusedWithItsPointer) {
  Workdir w;
  const std::string job =
      w.write("deep.json", R"({"schema":"rotorsweep.job/1","rotor":)" + nested(70000) + "}");
  for (const char* command : {"job", "validate"}) {
    const auto r = w.run({command, job});
    EXPECT_EQ(r.code, 2) << command << r.err;
    EXPECT_TRUE(contains(r.err, "/rotor/0/0/0")) << r.err;
    EXPECT_TRUE(contains(r.err, "nested deeper than 64 levels")) << r.err;
  }
}

// Defect 1: a study axis value 30,000 deep segfaulted `validate` and `run`.
TEST(HardenCli, DeeplyNestedAxisValueIsRefusedByValidateAndRun) {
  Workdir w;
  const std::string study = w.write(
      "s.json",
      R"({"schema":"rotorsweep.study/1","name":"deep","base":{"schema":"rotorsweep.testjob/1"},
                   "axes":[{"path":"/v","values":[)" +
          nested(30000) + "]}]}");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"validate", study}, {"run", study, "--db", w.path("d.sqlite")}}) {
    const auto r = w.run(args);
    EXPECT_EQ(r.code, 2) << args[0] << r.err;
    EXPECT_TRUE(contains(r.err, "/axes/0/values/0/0/0")) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(w.path("d.sqlite")));
}

// Defect 1: a stored spec 20,000 deep (a hostile or corrupted database) segfaulted `explain`.
TEST(HardenCli, DeeplyNestedStoredSpecIsAnErrorNotACrash) {
  Workdir w;
  const std::string db = w.path("e.sqlite");
  ASSERT_EQ(w.run({"run", w.write("a.json", sleep_study("ex", 1, 0)), "--db", db}).code, 0);
  {
    sched::Database d(db, sched::Database::Mode::read_write);
    d.exec("UPDATE jobs SET spec = '" + nested(20000) + "'");
  }
  const auto r = w.run({"explain", w.write("b.json", sleep_study("ex", 2, 0)), "--db", db});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "nested deeper than 64 levels")) << r.err;
}

// Defect 10 (with the parser): a number too large for a double named no field.
TEST(HardenCli, NumberOverflowNamesItsField) {
  Workdir w;
  const auto r = w.run({"validate", w.write("o.json", R"({"schema":"rotorsweep.job/1",
      "condition":{"advance_ratio":1e309}})")});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "/condition/advance_ratio: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "1e309")) << r.err;
}

// Defect 11: duplicate member names were accepted (the last one won silently).
TEST(HardenCli, DuplicateMemberIsRefused) {
  Workdir w;
  const auto r = w.run({"validate", w.write("d.json", R"({"schema":"rotorsweep.job/1",
      "condition":{"advance_ratio":0.1,"advance_ratio":0.3}})")});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "/condition/advance_ratio: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "duplicate member")) << r.err;
}

}  // namespace
}  // namespace rotorsweep::study_test

namespace rotorsweep::study_test {
namespace {

// Defect 3: `query` ran `VACUUM INTO` (writing a new file) and ATTACH of a `mode=rwc` URI
// (creating one); statements after the first were dropped silently.
TEST(HardenCli, QueryRunsOneStatementThatOnlyReads) {
  Workdir w;
  const std::string db = w.path("q.sqlite");
  ASSERT_EQ(w.run({"run", w.write("s.json", sleep_study("q", 2, 0)), "--db", db}).code, 0);
  const std::string copy = w.path("copy.sqlite");
  for (const std::string& sql :
       {"VACUUM INTO '" + copy + "'", "ATTACH 'file:" + copy + "?mode=rwc' AS x",
        std::string("SELECT 1; DELETE FROM jobs"), std::string("CREATE TEMP TABLE t(a)"),
        std::string("PRAGMA user_version = 7"), std::string("PRAGMA journal_mode = DELETE")}) {
    const auto r = w.run({"query", "--db", db, "--sql", sql});
    EXPECT_EQ(r.code, 2) << sql << "\n" << r.out;
    EXPECT_TRUE(contains(r.err, "not allowed") || contains(r.err, "one SQL statement only"))
        << sql << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(copy)) << sql;
  }
  EXPECT_EQ(scalar(db, "SELECT count(*) FROM jobs"), "2");
  // Reads still work: views (json_each inside), CTEs, read-only pragmas, a trailing comment.
  for (const std::string& sql :
       {std::string("SELECT count(*) FROM study_q"),
        std::string("WITH t(n) AS (SELECT 1) SELECT n FROM t; -- done"),
        std::string("PRAGMA table_info(jobs)"), std::string("PRAGMA integrity_check")}) {
    const auto r = w.run({"query", "--db", db, "--sql", sql, "--format", "csv"});
    EXPECT_EQ(r.code, 0) << sql << ": " << r.err;
  }
}

// Defect 4: `run --db other.sqlite` on another application's database added rotorsweep's
// tables and switched its journal to WAL. Refused, the file unchanged byte for byte.
TEST(HardenCli, ForeignDatabaseIsRefusedAndLeftUnchanged) {
  Workdir w;
  const std::string db = w.path("other.sqlite");
  {
    sched::Database d(db, sched::Database::Mode::read_write);
    d.exec(
        "PRAGMA journal_mode=DELETE; CREATE TABLE contacts(name TEXT); "
        "INSERT INTO contacts VALUES ('ada')");
  }
  const std::string before = Child::slurp(db);
  const auto r = w.run({"run", w.write("s.json", sleep_study("f", 2, 0)), "--db", db});
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.err, "not a rotorsweep store")) << r.err;
  EXPECT_TRUE(contains(r.err, "contacts")) << r.err;
  EXPECT_EQ(Child::slurp(db), before);
  EXPECT_FALSE(std::filesystem::exists(db + "-wal"));
  // A file that is no database at all is refused too.
  const std::string junk = w.write("junk.sqlite", "this is not a database, but my notes");
  const auto j = w.run({"run", w.path("s.json"), "--db", junk});
  EXPECT_EQ(j.code, 2);
  EXPECT_EQ(Child::slurp(junk), "this is not a database, but my notes");
}

}  // namespace
}  // namespace rotorsweep::study_test
