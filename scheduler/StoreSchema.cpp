/// \file StoreSchema.cpp
/// Migrations, oldest first. Never edit a released step: append a new one.

#include "scheduler/StoreSchema.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "scheduler/StoreError.hpp"
#include "scheduler/StoreLookupSchema.hpp"
#include "scheduler/StoreMergeSchema.hpp"
#include "scheduler/StoreRunLeaseSchema.hpp"

namespace rotorsweep::sched {
namespace {

struct Migration {
  int version;
  const char* description;
  const char* sql;
  void (*after)(Database&) = nullptr;  ///< what SQL text alone cannot do, after `sql`
};

// Version 1: the whole store. Column comments are visible in the sqlite3 client with
// `.schema`.
constexpr const char* kVersion1 = R"sql(
CREATE TABLE schema_migrations (
  version     INTEGER PRIMARY KEY,   -- PRAGMA user_version after this step
  description TEXT NOT NULL,
  applied_at  TEXT NOT NULL          -- ISO 8601 UTC
);

CREATE TABLE runs (                  -- one row per `rotorsweep run` invocation
  run_id        INTEGER PRIMARY KEY,
  command_line  TEXT NOT NULL,
  study         TEXT,                -- study name
  study_hash    TEXT,                -- SHA-256 of the resolved study definition
  started_at    TEXT NOT NULL,       -- ISO 8601 UTC
  ended_at      TEXT,                -- NULL while running (or if the process was killed)
  host          TEXT NOT NULL,
  user_tag      TEXT,                -- --tag
  workers       INTEGER NOT NULL,    -- -j
  omp_threads   INTEGER NOT NULL,    -- OpenMP threads per job
  rotorsweep_version TEXT NOT NULL,
  status        TEXT NOT NULL DEFAULT 'running'
                CHECK (status IN ('running', 'completed', 'interrupted', 'error')),
  exit_code     INTEGER,
  points        INTEGER,             -- points of the study (after excludes)
  cached        INTEGER,             -- jobs found ok in the store
  computed_ok   INTEGER,             -- jobs run in this invocation that ended ok
  computed_failed INTEGER            -- jobs run in this invocation that failed or timed out
);

CREATE TABLE studies (
  study_id        INTEGER PRIMARY KEY,
  name            TEXT NOT NULL UNIQUE,
  description     TEXT,
  definition      TEXT NOT NULL,     -- the study JSON with its base job resolved inline
  definition_hash TEXT NOT NULL,     -- SHA-256 of the canonical definition
  points_hash     TEXT NOT NULL,     -- SHA-256 over the point keys (changes with the model)
  axes            TEXT NOT NULL,     -- JSON [{label, path}] in column order
  outputs         TEXT NOT NULL,     -- JSON [{name, select}] in column order
  num_points      INTEGER NOT NULL,  -- after excludes
  view_name       TEXT NOT NULL,     -- SELECT * FROM <view_name>: axis values + outputs
  created_at      TEXT NOT NULL,
  updated_at      TEXT NOT NULL,
  last_run_id     INTEGER REFERENCES runs(run_id)
);

CREATE TABLE study_points (          -- the current expansion of each study
  study_id    INTEGER NOT NULL REFERENCES studies(study_id) ON DELETE CASCADE,
  point_index INTEGER NOT NULL,      -- index in the full product (excluded indices absent)
  axis_values TEXT NOT NULL,         -- JSON {label: value}
  job_key     TEXT NOT NULL,         -- jobs.job_key (the job may not have run yet)
  PRIMARY KEY (study_id, point_index)
) WITHOUT ROWID;
CREATE INDEX study_points_by_key ON study_points(job_key);

CREATE TABLE jobs (                  -- one row per distinct job, shared by all studies
  job_id        INTEGER PRIMARY KEY,
  job_key       TEXT NOT NULL UNIQUE, -- sha256(canonical spec + "\n" + model_version)
  kind          TEXT NOT NULL,       -- the spec's "schema", e.g. rotorsweep.job/1
  analysis      TEXT,                -- the spec's "analysis"
  model_version TEXT NOT NULL,
  spec          TEXT NOT NULL,       -- canonical JSON of the normalized spec
  spec_hash     TEXT NOT NULL,       -- sha256(spec): the same physics under any model version
  status        TEXT NOT NULL CHECK (status IN ('ok', 'failed', 'timeout')),
  error         TEXT,                -- message when failed or timed out
  attempts      INTEGER NOT NULL,    -- times run, all invocations together
  first_run_id  INTEGER REFERENCES runs(run_id),
  last_run_id   INTEGER REFERENCES runs(run_id),
  created_at    TEXT NOT NULL,
  updated_at    TEXT NOT NULL
);

CREATE TABLE results (               -- physics only: byte-identical for one spec on any -j
  job_id  INTEGER PRIMARY KEY REFERENCES jobs(job_id) ON DELETE CASCADE,
  job_key TEXT NOT NULL,             -- jobs.job_key (join on job_id: it is the indexed one)
  result  TEXT NOT NULL              -- result JSON without /summary/wall_s
);

CREATE TABLE provenance (            -- where the stored result came from
  job_id           INTEGER PRIMARY KEY REFERENCES jobs(job_id) ON DELETE CASCADE,
  job_key          TEXT NOT NULL,    -- jobs.job_key
  run_id           INTEGER REFERENCES runs(run_id),
  engine_version   TEXT,
  model_version    TEXT,
  git_commit       TEXT,
  git_dirty        INTEGER,          -- 1 if built from a modified tree
  compiler         TEXT,
  cxx_flags        TEXT,
  build_type       TEXT,
  eigen_version    TEXT,
  sundials_version TEXT,
  sqlite_version   TEXT,             -- sqlite3_libversion() of the writer
  nlohmann_json_version TEXT,
  host             TEXT,
  workers          INTEGER,
  omp_threads      INTEGER,          -- OpenMP threads the job was allowed
  started_at       TEXT,             -- ISO 8601 UTC
  ended_at         TEXT,
  wall_s           REAL,             -- wall-clock seconds of run(), scheduler-measured
  cpu_s            REAL,             -- CPU seconds of the worker thread (not OpenMP helpers)
  solver_wall_s    REAL,             -- /summary/wall_s as the job reported it
  solver_summary   TEXT,             -- JSON /summary of the result (with wall_s)
  engine_info      TEXT              -- JSON as given by the job kind
);

CREATE VIEW study_jobs AS            -- every point of every study with its job's state
SELECT s.name AS study, sp.point_index, sp.axis_values, sp.job_key,
       j.kind, j.analysis, COALESCE(j.status, 'pending') AS status, j.error, j.attempts,
       p.wall_s, p.cpu_s, p.run_id, p.ended_at
FROM study_points sp
JOIN studies s ON s.study_id = sp.study_id
LEFT JOIN jobs j ON j.job_key = sp.job_key
LEFT JOIN provenance p ON p.job_id = j.job_id;
)sql";

// Version 2: the build facts that every provenance row repeated move to `builds` (one row
// per distinct set), the per-job facts to `job_provenance`; `provenance` becomes a view with
// the version-1 columns, so queries written for version 1 keep working.
constexpr const char* kVersion2 = R"sql(
CREATE TABLE builds (                -- one row per distinct set of build, engine and host facts
  build_id         INTEGER PRIMARY KEY,
  engine_version   TEXT,
  model_version    TEXT,             -- the job kind's model version
  git_commit       TEXT,
  git_dirty        INTEGER,          -- 1 if built from a modified tree
  compiler         TEXT,
  cxx_flags        TEXT,
  build_type       TEXT,
  eigen_version    TEXT,
  sundials_version TEXT,
  sqlite_version   TEXT,             -- sqlite3_libversion() of the writer
  nlohmann_json_version TEXT,
  host             TEXT,
  workers          INTEGER,          -- -j of the run
  engine_info      TEXT              -- JSON as given by the job kind
);
CREATE UNIQUE INDEX builds_by_facts ON builds(  -- each set of facts once (NULLs equal)
  json_array(engine_version, model_version, git_commit, git_dirty, compiler, cxx_flags,
             build_type, eigen_version, sundials_version, sqlite_version,
             nlohmann_json_version, host, workers, engine_info));

CREATE TABLE job_provenance (        -- where the stored result came from: the per-job facts
  job_id         INTEGER PRIMARY KEY REFERENCES jobs(job_id) ON DELETE CASCADE,
  run_id         INTEGER REFERENCES runs(run_id),
  build_id       INTEGER NOT NULL REFERENCES builds(build_id),
  omp_threads    INTEGER,            -- OpenMP threads the job was allowed
  started_at     TEXT,               -- ISO 8601 UTC
  ended_at       TEXT,
  wall_s         REAL,               -- wall-clock seconds of run(), scheduler-measured
  cpu_s          REAL,               -- CPU seconds of the worker thread (not OpenMP helpers)
  solver_wall_s  REAL,               -- /summary/wall_s as the job reported it
  solver_summary TEXT                -- JSON /summary of the result (with wall_s)
);

INSERT INTO builds(engine_version, model_version, git_commit, git_dirty, compiler, cxx_flags,
                   build_type, eigen_version, sundials_version, sqlite_version,
                   nlohmann_json_version, host, workers, engine_info)
SELECT DISTINCT engine_version, model_version, git_commit, git_dirty, compiler, cxx_flags,
       build_type, eigen_version, sundials_version, sqlite_version, nlohmann_json_version,
       host, workers, engine_info
FROM provenance;

INSERT INTO job_provenance(job_id, run_id, build_id, omp_threads, started_at, ended_at, wall_s,
                           cpu_s, solver_wall_s, solver_summary)
SELECT p.job_id, p.run_id, b.build_id, p.omp_threads, p.started_at, p.ended_at, p.wall_s,
       p.cpu_s, p.solver_wall_s, p.solver_summary
FROM provenance p
JOIN builds b ON b.engine_version IS p.engine_version AND b.model_version IS p.model_version
  AND b.git_commit IS p.git_commit AND b.git_dirty IS p.git_dirty AND b.compiler IS p.compiler
  AND b.cxx_flags IS p.cxx_flags AND b.build_type IS p.build_type
  AND b.eigen_version IS p.eigen_version AND b.sundials_version IS p.sundials_version
  AND b.sqlite_version IS p.sqlite_version
  AND b.nlohmann_json_version IS p.nlohmann_json_version AND b.host IS p.host
  AND b.workers IS p.workers AND b.engine_info IS p.engine_info;

DROP VIEW study_jobs;
DROP TABLE provenance;

CREATE VIEW provenance AS            -- the version-1 provenance table: job facts + build facts
SELECT p.job_id, j.job_key, p.run_id, b.engine_version, b.model_version, b.git_commit,
       b.git_dirty, b.compiler, b.cxx_flags, b.build_type, b.eigen_version, b.sundials_version,
       b.sqlite_version, b.nlohmann_json_version, b.host, b.workers, p.omp_threads,
       p.started_at, p.ended_at, p.wall_s, p.cpu_s, p.solver_wall_s, p.solver_summary,
       b.engine_info
FROM job_provenance p                -- CROSS JOIN: p is the outer loop, so rows come in job_id
CROSS JOIN jobs j ON j.job_id = p.job_id  -- order, as from the version-1 table
CROSS JOIN builds b ON b.build_id = p.build_id;

CREATE VIEW study_jobs AS            -- every point of every study with its job's state
SELECT s.name AS study, sp.point_index, sp.axis_values, sp.job_key,
       j.kind, j.analysis, COALESCE(j.status, 'pending') AS status, j.error, j.attempts,
       p.wall_s, p.cpu_s, p.run_id, p.ended_at
FROM study_points sp
JOIN studies s ON s.study_id = sp.study_id
LEFT JOIN jobs j ON j.job_key = sp.job_key
LEFT JOIN job_provenance p ON p.job_id = j.job_id;
)sql";

// Version 3: a study whose definition changes keeps the earlier ones. `studies` holds the
// current definition as before; each definition it replaces moves here with the JSON paths
// that changed. Existing stores have no history yet (their studies keep their current row).
constexpr const char* kVersion3 = R"sql(
CREATE TABLE study_history (         -- earlier definitions of a study, oldest first
  history_id      INTEGER PRIMARY KEY,
  study_id        INTEGER NOT NULL REFERENCES studies(study_id) ON DELETE CASCADE,
  name            TEXT NOT NULL,     -- studies.name
  description     TEXT,
  definition      TEXT NOT NULL,     -- the replaced study JSON, base resolved inline
  definition_hash TEXT NOT NULL,
  points_hash     TEXT NOT NULL,     -- its point keys when it was replaced
  num_points      INTEGER NOT NULL,
  defined_at      TEXT NOT NULL,     -- ISO 8601 UTC: when this definition was first stored
  replaced_at     TEXT NOT NULL,     -- when the next one replaced it
  last_run_id     INTEGER REFERENCES runs(run_id),  -- the last run under this definition
  replaced_by_run_id INTEGER REFERENCES runs(run_id),
  changes         TEXT NOT NULL      -- JSON [{path, old, new}]: this definition -> the next
);
CREATE INDEX study_history_by_study ON study_history(study_id, history_id);
)sql";

constexpr std::array<Migration, 6> kMigrations = {{
    {1, "initial store: runs, studies, study_points, jobs, results, provenance", kVersion1},
    {2, "build facts once per build: builds, job_provenance, provenance as a view", kVersion2},
    {3, "study history: earlier definitions of a study with the paths that changed", kVersion3},
    {4, "merges of other stores and the conflicting results they found", kStoreSchemaVersion4},
    {5, "the process and lease of each run, and the run status killed", kStoreSchemaVersion5,
     widen_run_status_check},
    {6, "a covering index for the cache lookup of every planned job", kStoreSchemaVersion6},
}};

int user_version(Database& db) {
  Statement st = db.prepare("PRAGMA user_version");
  st.step();
  return static_cast<int>(st.column_int(0));
}

}  // namespace

void widen_run_status_check(Database& db) {
  Statement cookie = db.prepare("PRAGMA schema_version");
  cookie.step();
  const std::int64_t version = cookie.column_int(0);
  cookie.reset();
  db.exec("PRAGMA writable_schema = ON");
  Statement st = db.prepare(
      "UPDATE sqlite_schema SET sql = replace(sql, '''interrupted'', ''error'')', "
      "'''interrupted'', ''error'', ''killed'')') WHERE type = 'table' AND name = 'runs'");
  st.run();
  const int changed = db.changes();
  db.exec("PRAGMA writable_schema = OFF");
  if (changed != 1) throw StoreError("store schema step 5: no runs table to widen");
  db.exec("PRAGMA schema_version = " + std::to_string(version + 1));
}

int latest_store_schema_version() { return kMigrations.back().version; }

void check_store_readable(Database& db) {
  const int v = user_version(db);
  if (v == 0) throw StoreError("\"" + db.path() + "\" is not a rotorsweep store (empty)");
  if (v > latest_store_schema_version()) {
    throw StoreError("\"" + db.path() + "\" has store schema version " + std::to_string(v) +
                     ", newer than this rotorsweep (" +
                     std::to_string(latest_store_schema_version()) + "): upgrade");
  }
}

void migrate_store(Database& db, int target) {
  if (user_version(db) == target) return;
  db.exec("BEGIN IMMEDIATE");
  try {
    const int current = user_version(db);  // re-read under the write lock
    if (current > latest_store_schema_version()) check_store_readable(db);
    for (const Migration& m : kMigrations) {
      if (m.version <= current || m.version > target) continue;
      db.exec(m.sql);
      if (m.after) m.after(db);
      Statement st = db.prepare(
          "INSERT INTO schema_migrations(version, description, applied_at) "
          "VALUES(?, ?, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))");
      st.bind(1, m.version).bind(2, m.description).run();
      db.exec("PRAGMA user_version = " + std::to_string(m.version));
    }
    db.exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace rotorsweep::sched
