/// \file run_lease_test.cpp
/// Run rows and their processes (issue 9 defects 7 and 8, StoreRunLease.hpp): a run of a dead
/// process is marked `killed` by the next run, on this host by its pid and start identity, on
/// another host by its expired lease; a live run of the same study refuses a second one.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "TestKinds.hpp"
#include "scheduler/Store.hpp"
#include "scheduler/StoreRunLease.hpp"
#include "scheduler/StoreSchema.hpp"
#include "scheduler/SystemFacts.hpp"

namespace rotorsweep::sched {
namespace {

using testing::TempDir;

std::string text(Database& db, const std::string& sql) {
  Statement st = db.prepare(sql);
  return st.step() ? st.column_text(0) : "";
}

/// A run row `running` for study "s" with the given process and lease (seconds from now).
void add_running(Database& db, const std::string& host, std::int64_t pid, const std::string& start,
                 int lease_s) {
  Statement st = db.prepare(
      "INSERT INTO runs(command_line, study, study_hash, started_at, host, workers, omp_threads, "
      "rotorsweep_version, pid, process_start, lease_until) VALUES('x', 's', 'h', "
      "'2026-01-01T00:00:00.000Z', ?, 1, 1, 'v', ?, ?, strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?))");
  st.bind(1, host).bind(2, pid).bind(3, start).bind(4, std::to_string(lease_s) + " seconds").run();
}

/// The pid of a child that has exited and been reaped: no process has it (for now).
std::int64_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(RunLease, ThisProcessIsAliveAndAReusedPidIsNot) {
  const ProcessIdentity self = this_process();
  ASSERT_FALSE(self.start.empty());  // Linux: /proc/self/stat
  EXPECT_TRUE(process_alive(self.pid, self.start));
  EXPECT_FALSE(process_alive(self.pid, self.start + "1"));  // same pid, another start
  EXPECT_FALSE(process_alive(dead_pid(), ""));
}

TEST(RunLease, DeadProcessesAndExpiredLeasesAreKilledLiveOnesKept) {
  TempDir dir;
  Store store = Store::open_for_writing(dir.file("l.sqlite"));
  Database& db = store.db();
  const std::string here = host_name();
  const ProcessIdentity self = this_process();
  add_running(db, here, dead_pid(), "", 60);              // 1: gone, lease still valid
  add_running(db, here, self.pid, self.start + "0", 60);  // 2: its pid reused by us
  add_running(db, here, self.pid, self.start, -60);       // 3: us (lease ignored here)
  add_running(db, "elsewhere.example", 1, "b/1", -1);     // 4: lease ran out
  add_running(db, "elsewhere.example", 1, "b/1", 60);     // 5: lease still valid
  store.begin_immediate();
  EXPECT_EQ(reconcile_killed_runs(db, here), 3);
  store.commit();
  EXPECT_EQ(text(db, "SELECT group_concat(status) FROM (SELECT status FROM runs ORDER BY run_id)"),
            "killed,killed,running,killed,running");
  EXPECT_THROW(refuse_concurrent_run(db, "s"), std::runtime_error);
  EXPECT_NO_THROW(refuse_concurrent_run(db, "another study"));
}

TEST(RunLease, InsertRunRefusesALiveRunOfTheSameStudyAndWritesNothing) {
  TempDir dir;
  Store store = Store::open_for_writing(dir.file("r.sqlite"));
  RunRecord run{"cmd", "s", "h", host_name(), "", 1, 1};
  store.begin_immediate();
  const std::int64_t first = store.insert_run(run);
  store.commit();
  store.begin_immediate();
  try {
    store.insert_run(run);
    ADD_FAILURE() << "a second run of a running study was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("is being run on this database by run " + std::to_string(first) +
                                   " (process " + std::to_string(::getpid())),
        std::string::npos)
        << e.what();
  }
  store.rollback();
  EXPECT_EQ(text(store.db(), "SELECT count(*) FROM runs"), "1");
  store.begin_immediate();
  store.finish_run(first, RunOutcome{});
  EXPECT_GT(store.insert_run(run), first);  // once it ended, the study may run again
  store.commit();
}

TEST(RunLease, LeaseIsRenewedWhileTheRunIsRunning) {
  TempDir dir;
  Store store = Store::open_for_writing(dir.file("n.sqlite"));
  store.begin_immediate();
  store.insert_run(RunRecord{"cmd", "s", "h", host_name(), "", 1, 1});
  store.commit();
  store.db().exec("UPDATE runs SET lease_until = '2000-01-01T00:00:00.000Z'");
  store.renew_run_lease_if_due();  // not due: renewed less than 30 s ago
  EXPECT_EQ(text(store.db(), "SELECT lease_until FROM runs"), "2000-01-01T00:00:00.000Z");
  renew_run_leases(store.db(), this_process());
  EXPECT_GT(text(store.db(), "SELECT lease_until FROM runs"), now_iso8601_utc());
}

TEST(RunLease, Version4StoreMigratesAndAllowsKilledOnly) {
  TempDir dir;
  const std::string path = dir.file("v4.sqlite");
  {
    Database db(path, Database::Mode::read_write);
    migrate_store(db, 4);
    db.exec(
        "INSERT INTO runs(command_line, started_at, host, workers, omp_threads, "
        "rotorsweep_version) VALUES('old', 't', 'h', 1, 1, 'v')");
  }
  Store store = Store::open_for_writing(path);
  Database& db = store.db();
  EXPECT_EQ(text(db, "PRAGMA user_version"), std::to_string(latest_store_schema_version()));
  EXPECT_EQ(text(db, "SELECT status || ' ' || (pid IS NULL) FROM runs"), "running 1");
  EXPECT_EQ(reconcile_killed_runs(db, "h"), 0);  // no pid: written before version 5, left alone
  db.exec("UPDATE runs SET status = 'killed'");
  EXPECT_THROW(db.exec("UPDATE runs SET status = 'bogus'"), std::runtime_error);
  EXPECT_EQ(text(db, "PRAGMA integrity_check"), "ok");
}

}  // namespace
}  // namespace rotorsweep::sched
