/// \file StoreMerge.cpp
#include "scheduler/StoreMerge.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

#include "scheduler/OutputSelector.hpp"
#include "scheduler/StoreSchema.hpp"
#include "scheduler/SystemFacts.hpp"

namespace rotorsweep::sched {
namespace {

/// The facts that identify a run in any store: the same invocation merged from two shards
/// (or from a shard that started as a copy of this store) is one run.
constexpr const char* kRunIdentity =
    "json_array(command_line, study, study_hash, started_at, host, workers, omp_threads, "
    "rotorsweep_version)";

constexpr const char* kRunColumns =
    "command_line, study, study_hash, started_at, ended_at, host, user_tag, workers, omp_threads, "
    "rotorsweep_version, status, exit_code, points, cached, computed_ok, computed_failed";

constexpr const char* kBuildFacts =
    "engine_version, model_version, git_commit, git_dirty, compiler, cxx_flags, build_type, "
    "eigen_version, sundials_version, sqlite_version, nlohmann_json_version, host, workers, "
    "engine_info";

std::int64_t scalar_int(Database& db, const std::string& sql) {
  Statement st = db.prepare(sql);
  return st.step() && !st.is_null(0) ? st.column_int(0) : 0;
}

/// Runs one statement and returns the rows it changed.
std::uint64_t changed_rows(Database& db, const std::string& sql) {
  db.exec(sql);
  return static_cast<std::uint64_t>(db.changes());
}

/// Maps every run of the source to a run of `db` (inserting the new ones) in temp.rs_run_map.
void merge_runs(Database& db, MergeReport& report) {
  db.exec("CREATE TEMP TABLE rs_run_map(src_id INTEGER PRIMARY KEY, main_id INTEGER NOT NULL)");
  std::unordered_map<std::string, std::pair<std::int64_t, bool>> known;  // identity -> id, ended
  {
    Statement st = db.prepare(std::string("SELECT ") + kRunIdentity +
                              ", run_id, ended_at IS NOT NULL FROM main.runs");
    while (st.step()) known[st.column_text(0)] = {st.column_int(1), st.column_int(2) != 0};
  }
  Statement src = db.prepare(std::string("SELECT ") + kRunIdentity +
                             ", run_id, ended_at IS NOT NULL FROM src.runs ORDER BY run_id");
  Statement insert = db.prepare(std::string("INSERT INTO main.runs(") + kRunColumns + ") SELECT " +
                                kRunColumns + " FROM src.runs WHERE run_id = ?");
  Statement finish = db.prepare(
      "UPDATE main.runs AS m SET ended_at = s.ended_at, status = s.status, exit_code = "
      "s.exit_code, points = s.points, cached = s.cached, computed_ok = s.computed_ok, "
      "computed_failed = s.computed_failed FROM src.runs AS s WHERE m.run_id = ?1 AND "
      "s.run_id = ?2");
  Statement map = db.prepare("INSERT INTO temp.rs_run_map(src_id, main_id) VALUES(?, ?)");
  while (src.step()) {
    const std::int64_t src_id = src.column_int(1);
    const bool src_ended = src.column_int(2) != 0;
    std::int64_t main_id = 0;
    if (const auto it = known.find(src.column_text(0)); it != known.end()) {
      main_id = it->second.first;
      if (!it->second.second && src_ended) {  // it ended after this store's copy was made
        finish.reset();
        finish.bind(1, main_id).bind(2, src_id).run();
        it->second.second = true;
        ++report.runs_updated;
      }
    } else {
      insert.reset();
      insert.bind(1, src_id).run();
      main_id = sqlite3_last_insert_rowid(db.handle());
      known[src.column_text(0)] = {main_id, src_ended};
      ++report.runs_added;
    }
    map.reset();
    map.bind(1, src_id).bind(2, main_id).run();
  }
}

/// Maps every build of the source to a build of `db` by its facts, in temp.rs_build_map.
void merge_builds(Database& db, MergeReport& report) {
  db.exec("CREATE TEMP TABLE rs_build_map(src_id INTEGER PRIMARY KEY, main_id INTEGER NOT NULL)");
  report.builds_added =
      changed_rows(db, std::string("INSERT OR IGNORE INTO main.builds(") + kBuildFacts +
                           ") SELECT " + kBuildFacts + " FROM src.builds ORDER BY build_id");
  db.exec(
      "INSERT INTO temp.rs_build_map(src_id, main_id) SELECT s.build_id, (SELECT b.build_id FROM "
      "main.builds b WHERE json_array(b.engine_version, b.model_version, b.git_commit, "
      "b.git_dirty, b.compiler, b.cxx_flags, b.build_type, b.eigen_version, b.sundials_version, "
      "b.sqlite_version, b.nlohmann_json_version, b.host, b.workers, b.engine_info) = "
      "json_array(s.engine_version, s.model_version, s.git_commit, s.git_dirty, s.compiler, "
      "s.cxx_flags, s.build_type, s.eigen_version, s.sundials_version, s.sqlite_version, "
      "s.nlohmann_json_version, s.host, s.workers, s.engine_info)) FROM src.builds s");
}

/// Jobs, results and provenance: new keys added, failed ones replaced by ok ones, differing
/// ok results recorded as conflicts.
void merge_jobs(Database& db, MergeReport& report, std::int64_t merge_id, const std::string& now) {
  report.source_jobs = static_cast<std::uint64_t>(scalar_int(db, "SELECT count(*) FROM src.jobs"));
  const std::int64_t base = scalar_int(db, "SELECT max(job_id) FROM main.jobs");
  // One row per source job: its id here (a new one for new keys, numbered after the last in
  // key order, so that the inserts below, in id order, fill the random job_key index in
  // order: neighbouring keys land on the same pages).
  db.exec(
      "CREATE TEMP TABLE rs_pair(src_id INTEGER PRIMARY KEY, main_id INTEGER NOT NULL, "
      "fresh INTEGER NOT NULL, src_ok INTEGER NOT NULL, main_ok INTEGER NOT NULL)");
  db.exec(
      "INSERT INTO temp.rs_pair(src_id, main_id, fresh, src_ok, main_ok) SELECT s.job_id, "
      "COALESCE(m.job_id, " +
      std::to_string(base) +
      " + row_number() OVER (PARTITION BY m.job_id IS NULL ORDER BY s.job_key)), m.job_id IS NULL, "
      "s.status = 'ok', COALESCE(m.status = 'ok', 0) FROM src.jobs s LEFT JOIN main.jobs m ON "
      "m.job_key = s.job_key");
  report.jobs_added = changed_rows(
      db,
      "INSERT INTO main.jobs(job_id, job_key, kind, analysis, model_version, spec, spec_hash, "
      "status, error, attempts, first_run_id, last_run_id, created_at, updated_at) SELECT "
      "p.main_id, s.job_key, s.kind, s.analysis, s.model_version, s.spec, s.spec_hash, s.status, "
      "s.error, s.attempts, rf.main_id, rl.main_id, s.created_at, s.updated_at FROM temp.rs_pair p "
      "JOIN src.jobs s ON s.job_id = p.src_id LEFT JOIN temp.rs_run_map rf ON rf.src_id = "
      "s.first_run_id LEFT JOIN temp.rs_run_map rl ON rl.src_id = s.last_run_id WHERE p.fresh "
      "ORDER BY p.main_id");
  // A failed or timed-out job here that the source has ok takes the source's state.
  report.jobs_replaced = changed_rows(
      db,
      "UPDATE main.jobs AS j SET status = 'ok', error = NULL, attempts = max(j.attempts, "
      "s.attempts), last_run_id = COALESCE(rl.main_id, j.last_run_id), updated_at = s.updated_at "
      "FROM temp.rs_pair p JOIN src.jobs s ON s.job_id = p.src_id LEFT JOIN temp.rs_run_map rl ON "
      "rl.src_id = s.last_run_id WHERE j.job_id = p.main_id AND NOT p.fresh AND p.src_ok AND NOT "
      "p.main_ok");
  report.jobs_kept = report.source_jobs - report.jobs_added - report.jobs_replaced;
  // Results and provenance of the jobs added or replaced.
  const char* taken = "(p.fresh OR (p.src_ok AND NOT p.main_ok))";
  db.exec(std::string("INSERT INTO main.results(job_id, job_key, result) SELECT p.main_id, "
                      "r.job_key, r.result FROM temp.rs_pair p JOIN src.results r ON r.job_id = "
                      "p.src_id WHERE ") +
          taken +
          " ORDER BY p.main_id ON CONFLICT(job_id) DO UPDATE SET job_key = excluded.job_key, "
          "result = excluded.result");
  db.exec(std::string(
              "INSERT INTO main.job_provenance(job_id, run_id, build_id, omp_threads, started_at, "
              "ended_at, wall_s, cpu_s, solver_wall_s, solver_summary) SELECT p.main_id, "
              "rm.main_id, bm.main_id, q.omp_threads, q.started_at, q.ended_at, q.wall_s, q.cpu_s, "
              "q.solver_wall_s, q.solver_summary FROM temp.rs_pair p JOIN src.job_provenance q ON "
              "q.job_id = p.src_id LEFT JOIN temp.rs_run_map rm ON rm.src_id = q.run_id JOIN "
              "temp.rs_build_map bm ON bm.src_id = q.build_id WHERE ") +
          taken +
          " ORDER BY p.main_id ON CONFLICT(job_id) DO UPDATE SET run_id = excluded.run_id, "
          "build_id = excluded.build_id, omp_threads = excluded.omp_threads, started_at = "
          "excluded.started_at, ended_at = excluded.ended_at, wall_s = excluded.wall_s, cpu_s = "
          "excluded.cpu_s, solver_wall_s = excluded.solver_wall_s, solver_summary = "
          "excluded.solver_summary");
  // Two ok results of one key that differ: the store keeps its own, both go to the record.
  db.exec(
      "CREATE TEMP TABLE rs_conflict AS SELECT p.src_id, p.main_id FROM temp.rs_pair p JOIN "
      "main.results mr ON mr.job_id = p.main_id JOIN src.results sr ON sr.job_id = p.src_id WHERE "
      "NOT p.fresh AND p.src_ok AND p.main_ok AND mr.result IS NOT sr.result");
  report.conflicts = static_cast<std::uint64_t>(scalar_int(db, "SELECT count(*) FROM rs_conflict"));
  Statement conflicts = db.prepare(
      "INSERT OR IGNORE INTO main.merge_conflicts(job_key, merge_id, kept_result, kept_run_id, "
      "kept_build_id, other_result, other_run_id, other_build_id, other_host, detected_at) SELECT "
      "mr.job_key, ?1, mr.result, mp.run_id, mp.build_id, sr.result, rm.main_id, bm.main_id, "
      "sb.host, ?2 FROM temp.rs_conflict c JOIN main.results mr ON mr.job_id = c.main_id JOIN "
      "src.results sr ON sr.job_id = c.src_id LEFT JOIN main.job_provenance mp ON mp.job_id = "
      "c.main_id LEFT JOIN src.job_provenance sp ON sp.job_id = c.src_id LEFT JOIN "
      "temp.rs_run_map rm ON rm.src_id = sp.run_id LEFT JOIN temp.rs_build_map bm ON bm.src_id = "
      "sp.build_id LEFT JOIN src.builds sb ON sb.build_id = sp.build_id ORDER BY c.main_id");
  conflicts.bind(1, merge_id).bind(2, now).run();
  report.conflicts_new = static_cast<std::uint64_t>(db.changes());
}

/// The conflicts an earlier merge recorded in the source (a store merged from shards) come
/// along: a violation found lower in a merge tree is not lost at the top.
void merge_recorded_conflicts(Database& db, MergeReport& report, std::int64_t merge_id) {
  report.conflicts +=
      static_cast<std::uint64_t>(scalar_int(db, "SELECT count(*) FROM src.merge_conflicts"));
  Statement st = db.prepare(
      "INSERT OR IGNORE INTO main.merge_conflicts(job_key, merge_id, kept_result, kept_run_id, "
      "kept_build_id, other_result, other_run_id, other_build_id, other_host, detected_at) SELECT "
      "c.job_key, ?1, c.kept_result, rk.main_id, bk.main_id, c.other_result, ro.main_id, "
      "bo.main_id, c.other_host, c.detected_at FROM src.merge_conflicts c LEFT JOIN "
      "temp.rs_run_map rk ON rk.src_id = c.kept_run_id LEFT JOIN temp.rs_build_map bk ON "
      "bk.src_id = c.kept_build_id LEFT JOIN temp.rs_run_map ro ON ro.src_id = c.other_run_id "
      "LEFT JOIN temp.rs_build_map bo ON bo.src_id = c.other_build_id ORDER BY c.conflict_id");
  st.bind(1, merge_id).run();
  report.conflicts_new += static_cast<std::uint64_t>(db.changes());
}

/// Studies: one the store lacks is added; one defined differently takes the definition that
/// was stored last (by updated_at), the other moving to study_history as a run would.
void merge_studies(Store& main, MergeReport& report) {
  Database& db = main.db();
  Statement src = db.prepare(
      "SELECT s.study_id, s.name, s.definition, s.definition_hash, s.points_hash, s.created_at, "
      "s.updated_at, m.main_id, t.definition_hash, t.points_hash, t.updated_at, t.study_id IS NOT "
      "NULL FROM src.studies s LEFT JOIN temp.rs_run_map m ON m.src_id = s.last_run_id LEFT JOIN "
      "main.studies t ON t.name = s.name ORDER BY s.study_id");
  while (src.step()) {
    const bool here = src.column_int(11) != 0;
    const std::string definition_hash = src.column_text(3);
    const std::string points_hash = src.column_text(4);
    const std::string updated_at = src.column_text(6);
    if (here && src.column_text(8) == definition_hash && src.column_text(9) == points_hash) {
      continue;
    }
    if (here && src.column_text(10) >= updated_at) continue;  // the one here is newer
    nlohmann::json definition = nlohmann::json::parse(src.column_text(2));
    definition.erase("base_ref");  // the base is inline; the name of its file is not a field
    const Study study = Study::from_json(definition, "");
    std::vector<PointKey> points;
    Statement sp = db.prepare(
        "SELECT point_index, job_key FROM src.study_points WHERE study_id = ? ORDER BY "
        "point_index");
    sp.bind(1, src.column_int(0));
    while (sp.step())
      points.push_back({static_cast<std::uint64_t>(sp.column_int(0)), sp.column_text(1)});
    const std::string name = src.column_text(1);
    if (here && src.column_text(8) == definition_hash) {
      // The same definition with other keys (another model version): no history entry.
      Statement same = db.prepare("UPDATE main.studies SET definition_hash = ? WHERE name = ?");
      same.bind(1, study.hash()).bind(2, name).run();
    }
    main.save_study(study, points, points_hash, src.is_null(7) ? 0 : src.column_int(7));
    Statement fix = db.prepare(
        "UPDATE main.studies SET definition = ?, definition_hash = ?, updated_at = ? WHERE name "
        "= ?");
    fix.bind(1, src.column_text(2)).bind(2, definition_hash).bind(3, updated_at).bind(4, name);
    fix.run();
    ++report.studies_changed;
  }
}

/// Drops the temporary tables of a merge.
void drop_temporaries(Database& db) {
  for (const char* t : {"rs_run_map", "rs_build_map", "rs_pair", "rs_conflict"}) {
    sqlite3_exec(db.handle(), (std::string("DROP TABLE IF EXISTS temp.") + t).c_str(), nullptr,
                 nullptr, nullptr);
  }
}

}  // namespace

bool MergeReport::anything() const {
  return runs_added + runs_updated + builds_added + studies_changed + jobs_added + jobs_replaced +
             conflicts_new >
         0;
}

MergeReport merge_store(Store& main, const std::string& source) {
  const auto t0 = std::chrono::steady_clock::now();
  MergeReport report;
  report.source = source;
  if (!std::filesystem::is_regular_file(source)) {
    throw std::runtime_error("no store \"" + source + "\"");
  }
  int source_version = 0;
  {
    Database probe(source, Database::Mode::read_only);
    check_store_readable(probe);
    Statement v = probe.prepare("PRAGMA user_version");
    v.step();
    source_version = static_cast<int>(v.column_int(0));
  }
  if (source_version < 2) {
    throw std::runtime_error("\"" + source + "\" has store schema 1: run any study on it with " +
                             "this rotorsweep once to migrate it, then merge");
  }
  Database& db = main.db();
  drop_temporaries(db);
  // The pairing tables live in memory (the default temp store is a file).
  db.exec("PRAGMA temp_store = MEMORY");
  db.exec("ATTACH DATABASE " + sql_quote(source) + " AS src");
  db.exec("PRAGMA src.cache_size = -65536");
  // A deferred transaction whose first statement writes `main`: the write lock of main is
  // taken (waiting up to the busy timeout) while the source is only read. BEGIN IMMEDIATE
  // would take the write lock of every attached database, so a shard still being written
  // could not be merged, nor two merges read one shard at once.
  db.exec("BEGIN");
  try {
    db.exec("DELETE FROM main.merges WHERE 0");
    const std::string now = now_iso8601_utc();
    Statement log = db.prepare(
        "INSERT INTO main.merges(source, merged_at, host, source_jobs, runs_added, builds_added, "
        "studies_changed, jobs_added, jobs_replaced, jobs_kept, conflicts) "
        "VALUES(?, ?, ?, 0, 0, 0, 0, 0, 0, 0, 0)");
    log.bind(1, source).bind(2, now).bind(3, host_name()).run();
    const std::int64_t merge_id = sqlite3_last_insert_rowid(db.handle());
    merge_runs(db, report);
    merge_builds(db, report);
    merge_jobs(db, report, merge_id, now);
    if (source_version >= 4) merge_recorded_conflicts(db, report, merge_id);
    merge_studies(main, report);
    report.changed = report.anything();
    if (report.changed) {
      Statement counts = db.prepare(
          "UPDATE main.merges SET source_jobs = ?, runs_added = ?, builds_added = ?, "
          "studies_changed = ?, jobs_added = ?, jobs_replaced = ?, jobs_kept = ?, conflicts = ? "
          "WHERE merge_id = ?");
      counts.bind(1, static_cast<std::int64_t>(report.source_jobs));
      counts.bind(2, static_cast<std::int64_t>(report.runs_added));
      counts.bind(3, static_cast<std::int64_t>(report.builds_added));
      counts.bind(4, static_cast<std::int64_t>(report.studies_changed));
      counts.bind(5, static_cast<std::int64_t>(report.jobs_added));
      counts.bind(6, static_cast<std::int64_t>(report.jobs_replaced));
      counts.bind(7, static_cast<std::int64_t>(report.jobs_kept));
      counts.bind(8, static_cast<std::int64_t>(report.conflicts_new));
      counts.bind(9, merge_id).run();
      db.exec("COMMIT");
    } else {
      db.exec("ROLLBACK");  // nothing new: the store is left exactly as it was
    }
  } catch (...) {
    sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    drop_temporaries(db);
    sqlite3_exec(db.handle(), "DETACH DATABASE src", nullptr, nullptr, nullptr);
    throw;
  }
  drop_temporaries(db);
  db.exec("DETACH DATABASE src");
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace rotorsweep::sched
