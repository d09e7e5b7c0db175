/// \file StoreSchema.cpp
/// Migrations, oldest first. Never edit a released step: append a new one.

#include "scheduler/StoreSchema.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace rotorsweep::sched {
namespace {

struct Migration {
  int version;
  const char* description;
  const char* sql;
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

constexpr std::array<Migration, 1> kMigrations = {{
    {1, "initial store: runs, studies, study_points, jobs, results, provenance", kVersion1},
}};

int user_version(Database& db) {
  Statement st = db.prepare("PRAGMA user_version");
  st.step();
  return static_cast<int>(st.column_int(0));
}

}  // namespace

int latest_store_schema_version() { return kMigrations.back().version; }

void check_store_readable(Database& db) {
  const int v = user_version(db);
  if (v == 0) throw std::runtime_error("\"" + db.path() + "\" is not a rotorsweep store (empty)");
  if (v > latest_store_schema_version()) {
    throw std::runtime_error("\"" + db.path() + "\" has store schema version " + std::to_string(v) +
                             ", newer than this rotorsweep (" +
                             std::to_string(latest_store_schema_version()) + "): upgrade");
  }
}

void migrate_store(Database& db) {
  if (user_version(db) == latest_store_schema_version()) return;
  db.exec("BEGIN IMMEDIATE");
  try {
    const int current = user_version(db);  // re-read under the write lock
    if (current > latest_store_schema_version()) check_store_readable(db);
    for (const Migration& m : kMigrations) {
      if (m.version <= current) continue;
      db.exec(m.sql);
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
