#pragma once
/// \file StoreLookupSchema.hpp
/// Store schema step 6 (StoreSchema.cpp lists it): the covering index of the cache lookup.
/// Never edit once released: append a step.

namespace rotorsweep::sched {

/// Version 6. `Store::find_job` asks, for every point of a plan, for the status, error, model
/// version and attempts of one job key. Through the UNIQUE index of `job_key` that is an index
/// search and then a search of the `jobs` table, whose rows carry the whole canonical spec
/// (about 1.5 kB): a re-run of a cached study reads most of the table's pages for four small
/// columns. This index holds those columns itself (error is NULL for ok jobs), so the lookup
/// reads the index alone; `find_job` names it with INDEXED BY, because the planner, without
/// statistics, prefers the UNIQUE index for an equality.
inline constexpr const char* kStoreSchemaVersion6 = R"sql(
CREATE INDEX jobs_cache_lookup ON jobs(job_key, status, model_version, attempts, error);
)sql";

/// The statement of `Store::find_job`, here beside the index it must use (a test asks SQLite's
/// plan for it).
inline constexpr const char* kFindJobSql =
    "SELECT status, error, model_version, attempts FROM jobs INDEXED BY jobs_cache_lookup "
    "WHERE job_key = ?";

/// `find_job` on a store of an older schema opened read-only (a plan reads the store before
/// the writer migrates it): the same columns through the UNIQUE index of job_key.
inline constexpr const char* kFindJobSqlBeforeVersion6 =
    "SELECT status, error, model_version, attempts FROM jobs WHERE job_key = ?";

}  // namespace rotorsweep::sched
