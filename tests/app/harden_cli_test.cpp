/// \file harden_cli_test.cpp
/// Hostile input, foreign files, store faults and runaway jobs through the real binary
/// (issue 9): each test reproduces one defect of the probe.

#include <gtest/gtest.h>
#include <sys/stat.h>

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

namespace rotorsweep::study_test {
namespace {

std::string ref_study(const std::string& ref) {
  return nlohmann::json{{"schema", "rotorsweep.study/1"},
                        {"name", "ref"},
                        {"base", {{"$ref", ref}}},
                        {"axes", nlohmann::json::array()}}
      .dump();
}

// Defect 5: absolute paths, `..` out of the root, symlinks out of it, devices (/dev/zero until
// memory ran out), FIFOs (a hang) and NUL-truncated names were followed and copied into the
// store. Each is refused at /base/$ref; nothing is written.
TEST(HardenCli, BaseRefIsConfinedToTheRootAndToRegularFiles) {
  Workdir w;
  w.write("job.json", R"({"schema":"rotorsweep.testjob/1"})");
  std::filesystem::create_directories(w.path("studies/figures"));
  std::filesystem::create_symlink("/etc/passwd", w.path("passwd_link.json"));
  ASSERT_EQ(::mkfifo(w.path("fifo.json").c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"/etc/passwd", "absolute path"},
      {"../../../../../../../etc/passwd", "outside the reference root"},
      {"passwd_link.json", "outside the reference root"},
      {"fifo.json", "not a regular file"},
      {std::string("job.json\0.x", 10), "NUL character"},
      {"missing.json", "cannot read"},
  };
  const std::string dev_zero_rel = "../../../../../../../../../dev/zero";
  for (const auto& [ref, why] : refused) {
    const std::string study = w.write("s.json", ref_study(ref));
    for (const std::vector<std::string>& args : {std::vector<std::string>{"validate", study},
                                                 {"run", study, "--db", w.path("r.sqlite")}}) {
      const auto r = w.run(args);
      EXPECT_EQ(r.code, 2) << args[0] << " " << ref;
      EXPECT_TRUE(contains(r.err, "/base/$ref: ")) << r.err;
      EXPECT_TRUE(contains(r.err, why)) << ref << ": " << r.err;
    }
  }
  // A device under an explicit root is still not a regular file.
  const auto dev =
      w.run({"validate", w.write("d.json", ref_study(dev_zero_rel)), "--ref-root", "/"});
  EXPECT_EQ(dev.code, 2);
  EXPECT_TRUE(contains(dev.err, "not a regular file")) << dev.err;
  EXPECT_FALSE(std::filesystem::exists(w.path("r.sqlite")));
  // Inside the root: a study in studies/figures may use ../../job.json (the root is the working
  // directory, not the study's folder).
  const std::string nested = w.write("studies/figures/f.json", ref_study("../../job.json"));
  EXPECT_EQ(w.run({"validate", nested}).code, 0);
  // Another root must be given explicitly: from the figures folder, ../../job.json leaves it.
  const auto narrow = w.run({"validate", nested, "--ref-root", w.path("studies")});
  EXPECT_EQ(narrow.code, 2);
  EXPECT_TRUE(contains(narrow.err, "outside the reference root")) << narrow.err;
}

// Defect 11: --timeout nan and explain --limit -1 were accepted.
TEST(HardenCli, NonFiniteTimeoutAndNegativeLimitAreUsageErrors) {
  Workdir w;
  const std::string study = w.write("s.json", sleep_study("u", 1, 0));
  for (const char* bad : {"nan", "inf", "-1"}) {
    const auto r = w.run({"run", study, "--db", w.path("u.sqlite"), "--timeout", bad});
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_TRUE(contains(r.err, "--timeout")) << r.err;
  }
  const auto e = w.run({"explain", study, "--limit", "-1"});
  EXPECT_EQ(e.code, 2);
  EXPECT_TRUE(contains(e.err, "--limit")) << e.err;
  EXPECT_FALSE(std::filesystem::exists(w.path("u.sqlite")));
}

}  // namespace
}  // namespace rotorsweep::study_test

namespace rotorsweep::study_test {
namespace {

// Defect 6: an axis path with array index 99,999,999 allocated 3.9 GB (999,999,999 died in
// bad_alloc); a 10^9-point product was planned in memory (about 120 GB projected).
TEST(HardenCli, ArrayIndexPastTheEndAndHugeProductsAreRefusedBeforePlanning) {
  Workdir w;
  for (const char* path : {"/list/99999999", "/missing/999999999"}) {
    const auto r = w.run(
        {"validate",
         w.write("i.json",
                 nlohmann::json{{"schema", "rotorsweep.study/1"},
                                {"name", "idx"},
                                {"base", {{"schema", "rotorsweep.testjob/1"}, {"list", {1, 2}}}},
                                {"axes", {{{"path", path}, {"values", {1}}}}}}
                     .dump())});
    EXPECT_EQ(r.code, 2) << path;
    EXPECT_TRUE(contains(r.err, "/axes/0/path: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "index")) << r.err;
  }
  // Appending with "-" and an index inside the array stay valid.
  for (const char* path : {"/list/-", "/list/1"}) {
    const auto r = w.run(
        {"validate",
         w.write("a.json",
                 nlohmann::json{{"schema", "rotorsweep.study/1"},
                                {"name", "idx"},
                                {"base", {{"schema", "rotorsweep.testjob/1"}, {"list", {1, 2}}}},
                                {"axes", {{{"path", path}, {"values", {1}}}}}}
                     .dump())});
    EXPECT_EQ(r.code, 0) << path << r.err;
  }
  const std::string huge = w.write("h.json", R"({"schema":"rotorsweep.study/1","name":"huge",
      "base":{"schema":"rotorsweep.testjob/1"},
      "axes":[{"path":"/a","range":{"start":0,"stop":1,"num":1000}},
              {"path":"/b","range":{"start":0,"stop":1,"num":1000}},
              {"path":"/x","range":{"start":0,"stop":1,"num":1000}}]})");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"validate", huge}, {"run", huge, "--db", w.path("h.sqlite")}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = w.run(args);
    EXPECT_EQ(r.code, 2) << args[0];
    EXPECT_TRUE(contains(r.err, "/axes: the study has 1000000000 points")) << r.err;
    EXPECT_TRUE(contains(r.err, "--max-points")) << r.err;
    EXPECT_LT(seconds_since(t0), 5.0);  // refused before anything is expanded
  }
  EXPECT_FALSE(std::filesystem::exists(w.path("h.sqlite")));
}

}  // namespace
}  // namespace rotorsweep::study_test

namespace rotorsweep::study_test {
namespace {

// Defect 9: the WAL reached 24 times the data (67 MB for 2.75 MB of results): small batches
// rewrite their index pages and the WAL was checkpointed only at 64 MiB, never truncated.
TEST(HardenCli, WalStaysWithinASmallMultipleOfABatch) {
  Workdir w;
  const std::string db = w.path("wal.sqlite");
  auto child = w.start({"run", w.write("s.json", sleep_study("wal", 3000, 0)), "--db", db, "-j",
                        "2", "--progress", "none"});
  std::uintmax_t largest = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (int poll = 1; std::chrono::steady_clock::now() < deadline; ++poll) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(db + "-wal", ec);
    if (!ec) largest = std::max(largest, size);
    // A reader now and then only (a reader holds back the checkpoint while it reads).
    if (poll % 100 == 0 && scalar(db, "SELECT count(*) FROM jobs") == "3000") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(child->wait(), 0);
  EXPECT_LT(largest, std::uintmax_t{16} << 20) << "largest WAL " << largest << " bytes";
}

}  // namespace
}  // namespace rotorsweep::study_test

namespace rotorsweep::study_test {
namespace {

// Defect 13: SIGINT while `run` waited on a database locked by another process was ignored
// for up to the 30 s busy timeout.
TEST(HardenCli, SigintWhileWaitingOnALockedDatabaseEndsAtOnce) {
  Workdir w;
  const std::string db = w.path("l.sqlite");
  const std::string study = w.write("s.json", sleep_study("lock", 2, 0));
  ASSERT_EQ(w.run({"run", study, "--db", db}).code, 0);
  sched::Database holder(db, sched::Database::Mode::read_write);
  holder.exec("BEGIN IMMEDIATE");  // the write lock, held by this process
  auto child = w.start({"run", study, "--db", db, "--force", "--progress", "none"});
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // it is waiting on the lock
  const auto t0 = std::chrono::steady_clock::now();
  child->signal(SIGINT);
  const int code = child->wait(std::chrono::seconds(40));
  EXPECT_LT(seconds_since(t0), 2.0);
  EXPECT_TRUE(code == 130 || code == 2) << code << child->err();
  holder.exec("ROLLBACK");
}

}  // namespace
}  // namespace rotorsweep::study_test

namespace rotorsweep::study_test {
namespace {

// Defect 7: a run whose writer failed printed "2000 ok" while 802 results were stored, and its
// run row stayed `running`. Now the summary counts what was stored and the run is `error`.
TEST(HardenCli, StoreErrorSummaryCountsWhatWasStoredAndMarksTheRunError) {
  Workdir w;
  const std::string db = w.path("e.sqlite");
  ASSERT_EQ(w.run({"run", w.write("a.json", sleep_study("first", 1, 0)), "--db", db}).code, 0);
  {
    // A store that refuses results after the 4th (as a full disk would).
    sched::Database d(db, sched::Database::Mode::read_write);
    d.exec(
        "CREATE TRIGGER full BEFORE INSERT ON results WHEN (SELECT count(*) FROM results) "
        ">= 4 BEGIN SELECT RAISE(ABORT, 'simulated full disk'); END");
  }
  const auto r = w.run({"run", w.write("s.json", sleep_study("err", 200, 1)), "--db", db, "-j", "2",
                        "--progress", "none"});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err + r.out, "simulated full disk")) << r.out << r.err;
  const std::string stored =
      scalar(db,
             "SELECT count(*) FROM results r JOIN jobs j USING(job_id) WHERE "
             "j.first_run_id = (SELECT max(run_id) FROM runs)");
  EXPECT_TRUE(contains(r.out, ": " + stored + " ok, 0 failed"))
      << "stored " << stored << ": " << r.out;
  EXPECT_EQ(scalar(db, "SELECT status || ' ' || computed_ok FROM runs ORDER BY run_id DESC"),
            "error " + stored);
}

}  // namespace
}  // namespace rotorsweep::study_test
