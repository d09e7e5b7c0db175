/// \file Store.cpp
#include "scheduler/Store.hpp"

#include <filesystem>
#include <stdexcept>

#include "rotorsweep/BuildInfo.hpp"
#include "scheduler/CanonicalJson.hpp"
#include "scheduler/JsonInput.hpp"
#include "scheduler/Sha256.hpp"
#include "scheduler/SpecDifference.hpp"
#include "scheduler/StoreError.hpp"
#include "scheduler/StoreLookupSchema.hpp"
#include "scheduler/StoreRunLease.hpp"
#include "scheduler/StoreSchema.hpp"
#include "scheduler/SystemFacts.hpp"

namespace rotorsweep::sched {
namespace {

/// Binds the text, or NULL when it is empty.
void bind_text_or_null(Statement& st, int i, std::string_view text) {
  if (text.empty()) {
    st.bind_null(i);
  } else {
    st.bind(i, text);
  }
}

/// Binds the record's error message, NULL for an ok job.
void bind_error(Statement& st, int i, const JobRecord& r) {
  if (r.status == "ok") {
    st.bind_null(i);
  } else {
    st.bind(i, r.error);
  }
}

/// Binds a row id, or NULL when it is not positive (none).
void bind_id_or_null(Statement& st, int i, std::int64_t id) {
  if (id > 0) {
    st.bind(i, id);
  } else {
    st.bind_null(i);
  }
}

}  // namespace

std::string study_view_name(const std::string& study_name) {
  std::string out = "study_";
  for (char c : study_name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    out.push_back(ok ? c : '_');
  }
  return out;
}

Store::Store(std::unique_ptr<Database> db) : db_(std::move(db)) {}
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;
Store::~Store() { rollback(); }

namespace {

/// Refuses, before anything is written, an existing non-empty file that is not a rotorsweep
/// store: another application's SQLite database (tables but no schema_migrations) or a file
/// that is no SQLite database at all. Opening it for writing would add our tables and switch
/// its journal to WAL.
void refuse_foreign_database(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0 || ec) return;
  std::string tables;
  bool ours = false;
  try {
    Database probe(path, Database::Mode::read_only);
    Statement st = probe.prepare("SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY 1");
    while (st.step()) {
      const std::string name = st.column_text(0);
      if (name == "schema_migrations") ours = true;
      if (tables.size() < 200) tables += (tables.empty() ? "" : ", ") + name;
    }
  } catch (const std::exception& e) {
    throw StoreError("\"" + path + "\" is not a rotorsweep store (" + e.what() +
                     "); nothing was written to it");
  }
  if (!tables.empty() && !ours) {
    throw StoreError("\"" + path +
                     "\" is another application's SQLite database, not a rotorsweep "
                     "store (tables: " +
                     tables + "); nothing was written to it; give --db a new file");
  }
}

}  // namespace

Store Store::open_for_writing(const std::string& path, int busy_timeout_ms) {
  refuse_foreign_database(path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  Store store(std::make_unique<Database>(path, Database::Mode::read_write, busy_timeout_ms));
  migrate_store(store.db());
  return store;
}

Store Store::open_read_only(const std::string& path, int busy_timeout_ms) {
  if (!std::filesystem::exists(path)) throw StoreError("no database \"" + path + "\"");
  Store store(std::make_unique<Database>(path, Database::Mode::read_only, busy_timeout_ms));
  check_store_readable(store.db());
  return store;
}

Statement& Store::cached(std::unique_ptr<Statement>& slot, const char* sql) {
  if (!slot) slot = std::make_unique<Statement>(db_->prepare(sql));
  slot->reset();
  return *slot;
}

void Store::begin_immediate() {
  db_->exec("BEGIN IMMEDIATE");
  in_transaction_ = true;
}

void Store::commit() {
  db_->exec("COMMIT");
  in_transaction_ = false;
}

void Store::rollback() noexcept {
  if (db_ && in_transaction_) sqlite3_exec(db_->handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  in_transaction_ = false;
  known_builds_.clear();  // a builds row inserted in the transaction is gone
}

std::int64_t Store::insert_run(const RunRecord& run) {
  // A run row left `running` by a dead process is `killed`; a live run of the same study
  // would compute every job a second time, so this one is refused (issue 9 defects 7, 8).
  reconcile_killed_runs(*db_, run.host);
  refuse_concurrent_run(*db_, run.study);
  const ProcessIdentity self = this_process();
  Statement st = db_->prepare(
      "INSERT INTO runs(command_line, study, study_hash, started_at, host, user_tag, workers, "
      "omp_threads, rotorsweep_version, pid, process_start, lease_until) "
      "VALUES(?,?,?,?,?,?,?,?,?,?,?, strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?))");
  st.bind(1, run.command_line).bind(2, run.study).bind(3, run.study_hash);
  st.bind(4, now_iso8601_utc()).bind(5, run.host);
  if (run.user_tag.empty()) {
    st.bind_null(6);
  } else {
    st.bind(6, run.user_tag);
  }
  st.bind(7, run.workers).bind(8, run.omp_threads).bind(9, build::kVersion);
  st.bind(10, self.pid);
  bind_text_or_null(st, 11, self.start);
  st.bind(12, run_lease_modifier());
  st.run();
  lease_renewed_ = std::chrono::steady_clock::now();
  holds_run_lease_ = true;
  return sqlite3_last_insert_rowid(db_->handle());
}

void Store::renew_run_lease_if_due() {
  if (!holds_run_lease_ || std::chrono::steady_clock::now() - lease_renewed_ < kRunLeaseRenewal) {
    return;
  }
  lease_renewed_ = std::chrono::steady_clock::now();  // a failed renewal is tried next period
  begin_immediate();
  try {
    renew_run_leases(*db_, this_process());
    commit();
  } catch (...) {
    rollback();
    throw;
  }
}

void Store::finish_run(std::int64_t run_id, const RunOutcome& outcome) {
  Statement st = db_->prepare(
      "UPDATE runs SET ended_at = ?, status = ?, exit_code = ?, points = ?, cached = ?, "
      "computed_ok = ?, computed_failed = ? WHERE run_id = ?");
  st.bind(1, now_iso8601_utc()).bind(2, outcome.status).bind(3, outcome.exit_code);
  st.bind(4, static_cast<std::int64_t>(outcome.points));
  st.bind(5, static_cast<std::int64_t>(outcome.cached));
  st.bind(6, static_cast<std::int64_t>(outcome.computed_ok));
  st.bind(7, static_cast<std::int64_t>(outcome.computed_failed)).bind(8, run_id);
  st.run();
}

std::string Store::study_view_sql(const Study& study, std::int64_t study_id,
                                  const std::string& view_name) {
  std::string sql = "CREATE VIEW " + sql_identifier(view_name) + " AS\nSELECT sp.point_index";
  for (const Axis& axis : study.axes()) {
    sql += ",\n  json_extract(sp.axis_values, " + sql_quote("$.\"" + axis.label + "\"") + ") AS " +
           sql_identifier(axis.label);
  }
  int n = 0;
  for (const StudyOutput& out : study.outputs()) {
    sql +=
        ",\n  " +
        out.selector.to_sql("r.result", std::string("o").append(std::to_string(n++)).append("_")) +
        " AS " + sql_identifier(out.name);
  }
  sql +=
      ",\n  COALESCE(j.status, 'pending') AS status,\n  j.error AS error,\n  sp.job_key AS "
      "job_key\nFROM study_points sp\nLEFT JOIN jobs j ON j.job_key = sp.job_key\n"
      "LEFT JOIN results r ON r.job_id = j.job_id AND j.status = 'ok'\nWHERE sp.study_id = " +
      std::to_string(study_id);
  return sql;
}

std::int64_t Store::save_study(const Study& study, const std::vector<PointKey>& points,
                               const std::string& points_hash, std::int64_t run_id) {
  const std::string now = now_iso8601_utc();
  std::int64_t study_id = 0;
  std::string old_hash;
  std::string old_points_hash;
  std::string view;
  {
    Statement st = db_->prepare(
        "SELECT study_id, definition_hash, points_hash, view_name FROM studies WHERE name = ?");
    st.bind(1, study.name());
    if (st.step()) {
      study_id = st.column_int(0);
      old_hash = st.column_text(1);
      old_points_hash = st.column_text(2);
      view = st.column_text(3);
    }
  }
  if (study_id != 0 && old_hash != study.hash()) keep_definition(study, study_id, now, run_id);
  if (study_id != 0 && old_hash == study.hash() && old_points_hash == points_hash) {
    Statement st =
        db_->prepare("UPDATE studies SET last_run_id = ?, updated_at = ? WHERE study_id = ?");
    st.bind(1, run_id).bind(2, now).bind(3, study_id).run();
    return study_id;
  }
  nlohmann::json axes = nlohmann::json::array();
  for (const Axis& a : study.axes()) axes.push_back({{"label", a.label}, {"path", a.path}});
  nlohmann::json outputs = nlohmann::json::array();
  for (const StudyOutput& o : study.outputs()) {
    outputs.push_back({{"name", o.name}, {"select", o.selector.text()}});
  }
  if (study_id == 0) {
    view = study_view_name(study.name());
    {
      Statement taken = db_->prepare("SELECT 1 FROM studies WHERE view_name = ?");
      taken.bind(1, view);
      if (taken.step()) view.append("_").append(Sha256::hex(study.name()).substr(0, 8));
    }
    Statement st = db_->prepare(
        "INSERT INTO studies(name, description, definition, definition_hash, points_hash, axes, "
        "outputs, num_points, view_name, created_at, updated_at, last_run_id) "
        "VALUES(?,?,?,?,?,?,?,?,?,?,?,?)");
    st.bind(1, study.name()).bind(2, study.description()).bind(3, study.definition().dump());
    st.bind(4, study.hash()).bind(5, points_hash).bind(6, axes.dump()).bind(7, outputs.dump());
    st.bind(8, static_cast<std::int64_t>(points.size())).bind(9, view).bind(10, now);
    st.bind(11, now).bind(12, run_id);
    st.run();
    study_id = sqlite3_last_insert_rowid(db_->handle());
  } else {
    Statement st = db_->prepare(
        "UPDATE studies SET description = ?, definition = ?, definition_hash = ?, points_hash = ?, "
        "axes = ?, outputs = ?, num_points = ?, updated_at = ?, last_run_id = ? WHERE study_id = "
        "?");
    st.bind(1, study.description()).bind(2, study.definition().dump()).bind(3, study.hash());
    st.bind(4, points_hash).bind(5, axes.dump()).bind(6, outputs.dump());
    st.bind(7, static_cast<std::int64_t>(points.size())).bind(8, now).bind(9, run_id);
    st.bind(10, study_id);
    st.run();
    Statement del = db_->prepare("DELETE FROM study_points WHERE study_id = ?");
    del.bind(1, study_id).run();
  }
  Statement ins = db_->prepare(
      "INSERT INTO study_points(study_id, point_index, axis_values, job_key) VALUES(?,?,?,?)");
  for (const PointKey& p : points) {
    ins.reset();
    ins.bind(1, study_id).bind(2, static_cast<std::int64_t>(p.index));
    ins.bind(3, study.axis_values(p.index).dump()).bind(4, p.key);
    ins.run();
  }
  db_->exec("DROP VIEW IF EXISTS main." + sql_identifier(view));  // never an attached one
  db_->exec(study_view_sql(study, study_id, view));
  return study_id;
}

void Store::keep_definition(const Study& study, std::int64_t study_id, const std::string& now,
                            std::int64_t run_id) {
  Statement old = db_->prepare(
      "SELECT s.description, s.definition, s.definition_hash, s.points_hash, s.num_points, "
      "COALESCE((SELECT max(h.replaced_at) FROM study_history h WHERE h.study_id = s.study_id), "
      "s.created_at), s.last_run_id FROM studies s WHERE s.study_id = ?");
  old.bind(1, study_id);
  if (!old.step()) return;
  nlohmann::json changes = nlohmann::json::array();
  for (const SpecDifference& d : spec_differences(
           parse_json_input(old.column_text(1), "studies.definition"), study.definition())) {
    changes.push_back({{"path", d.pointer},
                       {"old", d.from ? *d.from : nlohmann::json()},
                       {"new", d.to ? *d.to : nlohmann::json()},
                       {"old_absent", !d.from.has_value()},
                       {"new_absent", !d.to.has_value()}});
  }
  Statement ins = db_->prepare(
      "INSERT INTO study_history(study_id, name, description, definition, definition_hash, "
      "points_hash, num_points, defined_at, replaced_at, last_run_id, replaced_by_run_id, "
      "changes) VALUES(?,?,?,?,?,?,?,?,?,?,?,?)");
  ins.bind(1, study_id).bind(2, study.name());
  if (old.column_type(0) == SQLITE_NULL) {
    ins.bind_null(3);
  } else {
    ins.bind(3, old.column_text(0));
  }
  ins.bind(4, old.column_text(1)).bind(5, old.column_text(2)).bind(6, old.column_text(3));
  ins.bind(7, old.column_int(4)).bind(8, old.column_text(5)).bind(9, now);
  if (old.column_type(6) == SQLITE_NULL) {
    ins.bind_null(10);
  } else {
    ins.bind(10, old.column_int(6));
  }
  bind_id_or_null(ins, 11, run_id);
  ins.bind(12, changes.dump()).run();
}

std::optional<StoredStudy> Store::find_study(const std::string& name) {
  Statement st = db_->prepare(
      "SELECT study_id, definition, definition_hash, view_name, last_run_id, updated_at FROM "
      "studies WHERE name = ?");
  st.bind(1, name);
  if (!st.step()) return std::nullopt;
  StoredStudy out;
  out.study_id = st.column_int(0);
  out.definition = parse_json_input(st.column_text(1), "studies.definition of " + name);
  out.definition_hash = st.column_text(2);
  out.view_name = st.column_text(3);
  out.last_run_id = st.column_type(4) == SQLITE_NULL ? 0 : st.column_int(4);
  out.updated_at = st.column_text(5);
  return out;
}

bool Store::record_job(const JobRecord& r, bool force) {
  const std::string now = r.ended_at.empty() ? now_iso8601_utc() : r.ended_at;
  // A new key is inserted; a stored one is updated unless it is ok (and not forced). Two
  // statements rather than one upsert with RETURNING, which builds a temporary table per row.
  Statement& insert = cached(
      insert_job_,
      "INSERT INTO jobs(job_key, kind, analysis, model_version, spec, spec_hash, status, error, "
      "attempts, first_run_id, last_run_id, created_at, updated_at) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?10, ?11, ?11) "
      "ON CONFLICT(job_key) DO NOTHING");
  insert.bind(1, r.key).bind(2, r.kind);
  bind_text_or_null(insert, 3, r.analysis);
  insert.bind(4, r.model_version).bind(5, r.spec);
  if (r.spec_hash.empty()) {
    insert.bind(6, Sha256::hex(r.spec));
  } else {
    insert.bind(6, r.spec_hash);
  }
  insert.bind(7, r.status);
  bind_error(insert, 8, r);
  insert.bind(9, r.attempts);
  bind_id_or_null(insert, 10, r.run_id);
  insert.bind(11, now);
  insert.run();
  std::int64_t job_id = 0;
  if (db_->changes() == 1) {
    job_id = sqlite3_last_insert_rowid(db_->handle());
  } else {
    Statement& update = cached(
        update_job_,
        "UPDATE jobs SET status = ?2, error = ?3, attempts = attempts + ?4, last_run_id = ?5, "
        "updated_at = ?6 WHERE job_key = ?1 AND (status <> 'ok' OR ?7) RETURNING job_id");
    update.bind(1, r.key).bind(2, r.status);
    bind_error(update, 3, r);
    update.bind(4, r.attempts);
    bind_id_or_null(update, 5, r.run_id);
    update.bind(6, now).bind(7, force ? 1 : 0);
    if (!update.step()) return false;  // already ok (another run finished it first)
    job_id = update.column_int(0);
    update.run();
  }

  // Upserts rather than INSERT OR REPLACE: a REPLACE may delete a row, which with foreign
  // keys on makes every insert a multi-row write with a statement journal (3x slower).
  Statement& res =
      cached(upsert_result_,
             "INSERT INTO results(job_id, job_key, result) VALUES(?, ?, ?) ON CONFLICT(job_id) "
             "DO UPDATE SET job_key = excluded.job_key, result = excluded.result");
  res.bind(1, job_id).bind(2, r.key).bind(3, r.result).run();

  Statement& prov = cached(
      upsert_provenance_,
      "INSERT INTO job_provenance(job_id, run_id, build_id, omp_threads, started_at, ended_at, "
      "wall_s, cpu_s, solver_wall_s, solver_summary) VALUES(?,?,?,?,?,?,?,?,?,?) "
      "ON CONFLICT(job_id) DO UPDATE SET run_id = excluded.run_id, build_id = excluded.build_id, "
      "omp_threads = excluded.omp_threads, started_at = excluded.started_at, "
      "ended_at = excluded.ended_at, wall_s = excluded.wall_s, cpu_s = excluded.cpu_s, "
      "solver_wall_s = excluded.solver_wall_s, solver_summary = excluded.solver_summary");
  prov.bind(1, job_id);
  bind_id_or_null(prov, 2, r.run_id);
  prov.bind(3, build_id(r)).bind(4, r.omp_threads).bind(5, r.started_at).bind(6, r.ended_at);
  prov.bind(7, r.wall_s).bind(8, r.cpu_s);
  if (r.solver_wall_s >= 0) {
    prov.bind(9, r.solver_wall_s);
  } else {
    prov.bind_null(9);
  }
  bind_text_or_null(prov, 10, r.solver_summary);
  prov.run();
  return true;
}

std::int64_t Store::build_id(const JobRecord& r) {
  const auto same = [&](const KnownBuild& b) {
    const bool same_engine =
        b.engine == r.engine || (b.engine && r.engine && *b.engine == *r.engine);
    return same_engine && b.model_version == r.model_version && b.host == r.host &&
           b.workers == r.workers;
  };
  for (const KnownBuild& b : known_builds_) {
    if (same(b)) return b.build_id;
  }
  const EngineFacts unknown;
  const EngineFacts& e = r.engine ? *r.engine : unknown;
  // Binds ?1..?14 in the column order of builds (and of its unique index).
  const auto bind_facts = [&](Statement& st) {
    st.bind(1, e.version).bind(2, r.model_version).bind(3, e.git_commit);
    if (e.git_dirty) {
      st.bind(4, *e.git_dirty);
    } else {
      st.bind_null(4);
    }
    st.bind(5, e.compiler).bind(6, e.cxx_flags).bind(7, e.build_type).bind(8, e.eigen_version);
    st.bind(9, e.sundials_version).bind(10, sqlite3_libversion());
    st.bind(11, e.nlohmann_json_version).bind(12, r.host).bind(13, r.workers);
    bind_text_or_null(st, 14, e.info_json);
  };
  constexpr const char* kFacts =
      "engine_version, model_version, git_commit, git_dirty, compiler, cxx_flags, build_type, "
      "eigen_version, sundials_version, sqlite_version, nlohmann_json_version, host, workers, "
      "engine_info";
  Statement find =
      db_->prepare(std::string("SELECT build_id FROM builds WHERE json_array(") + kFacts +
                   ") = json_array(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, "
                   "?10, ?11, ?12, ?13, ?14)");
  bind_facts(find);
  std::int64_t id = 0;
  if (find.step()) {
    id = find.column_int(0);
  } else {
    Statement insert = db_->prepare(std::string("INSERT INTO builds(") + kFacts +
                                    ") VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, "
                                    "?13, ?14)");
    bind_facts(insert);
    insert.run();
    id = sqlite3_last_insert_rowid(db_->handle());
  }
  known_builds_.push_back({r.engine, r.model_version, r.host, r.workers, id});
  return id;
}

std::optional<CachedJob> Store::find_job(const std::string& key) {
  if (!find_job_) {  // a read-only store may predate the lookup index (schema step 6)
    Statement has_index = db_->prepare(
        "SELECT 1 FROM sqlite_master WHERE type = 'index' AND name = 'jobs_cache_lookup'");
    find_job_ = std::make_unique<Statement>(
        db_->prepare(has_index.step() ? kFindJobSql : kFindJobSqlBeforeVersion6));
  }
  Statement& st = *find_job_;
  st.reset();
  st.bind(1, key);
  if (!st.step()) return std::nullopt;
  CachedJob out;
  out.status = st.column_text(0);
  out.error = st.column_text(1);
  out.model_version = st.column_text(2);
  out.attempts = static_cast<int>(st.column_int(3));
  st.reset();
  return out;
}

std::string Store::study_view(const std::string& name) {
  Statement st = db_->prepare("SELECT view_name FROM studies WHERE name = ?");
  st.bind(1, name);
  return st.step() ? st.column_text(0) : "";
}

}  // namespace rotorsweep::sched
