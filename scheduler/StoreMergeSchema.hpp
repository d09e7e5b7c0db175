#pragma once
/// \file StoreMergeSchema.hpp
/// Store schema step 4 (StoreSchema.cpp lists it): what `rotorsweep merge` records. Never
/// edit once released: append a new step.

namespace rotorsweep::sched {

/// Version 4: the merges of other stores into this one, and the determinism violations they
/// found (two ok results of one job key that differ), both results kept.
inline constexpr const char* kStoreSchemaVersion4 = R"sql(
CREATE TABLE merges (                -- one row per merge of another store that changed this one
  merge_id        INTEGER PRIMARY KEY,
  source          TEXT NOT NULL,     -- the merged store's path, as given
  merged_at       TEXT NOT NULL,     -- ISO 8601 UTC
  host            TEXT NOT NULL,     -- where the merge ran
  source_jobs     INTEGER NOT NULL,  -- jobs rows in the source
  runs_added      INTEGER NOT NULL,  -- runs new here (runs are matched by their facts)
  builds_added    INTEGER NOT NULL,
  studies_changed INTEGER NOT NULL,  -- studies added or replaced by a newer definition
  jobs_added      INTEGER NOT NULL,  -- keys new here
  jobs_replaced   INTEGER NOT NULL,  -- failed or timed out here, ok in the source
  jobs_kept       INTEGER NOT NULL,  -- already here (equal, or ok here and not in the source)
  conflicts       INTEGER NOT NULL   -- rows this merge added to merge_conflicts
);

CREATE TABLE merge_conflicts (       -- two ok results of one key that differ: nondeterminism
  conflict_id    INTEGER PRIMARY KEY,
  job_key        TEXT NOT NULL,      -- jobs.job_key
  merge_id       INTEGER REFERENCES merges(merge_id),  -- the merge that found it
  kept_result    TEXT NOT NULL,      -- the result this store had (still in results)
  kept_run_id    INTEGER REFERENCES runs(run_id),
  kept_build_id  INTEGER REFERENCES builds(build_id),
  other_result   TEXT NOT NULL,      -- the merged store's result for the same key
  other_run_id   INTEGER REFERENCES runs(run_id),     -- its run, as merged into this store
  other_build_id INTEGER REFERENCES builds(build_id),  -- its build, as merged into this store
  other_host     TEXT,               -- where it was computed
  detected_at    TEXT NOT NULL,      -- ISO 8601 UTC
  UNIQUE (job_key, other_result)
);
)sql";

}  // namespace rotorsweep::sched
