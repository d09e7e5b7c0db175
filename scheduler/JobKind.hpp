#pragma once
/// \file JobKind.hpp
/// A kind of job the scheduler can run, registered by the application. The scheduler knows
/// nothing of physics: it validates, normalizes, hashes and runs specs through these functions.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "scheduler/JobRunContext.hpp"

namespace rotorsweep::sched {

/// One job kind, selected by the "schema" member of a job spec (e.g. "rotorsweep.job/1").
struct JobKind {
  /// The spec's "schema" value this kind handles, e.g. "rotorsweep.job/1".
  std::string name;
  /// Physics model version: part of every key of this kind (bump it and every key changes).
  std::string model_version;
  /// Throws (any std::exception; what() ideally "<json pointer>: <expected>") if the spec is
  /// invalid. Called for every point before anything is written to the store.
  std::function<void(const nlohmann::json&)> validate;
  /// The spec with defaults filled in: this is what is hashed and stored. May throw like
  /// validate. Must be deterministic.
  std::function<nlohmann::json(const nlohmann::json&)> normalize;
  /// Optional: makes a normalize() for one planning thread, which may keep caches of its own
  /// (the engine remembers the blade whose springs it sized last). Same results as
  /// normalize(); the planner makes one per worker and kind when set.
  std::function<std::function<nlohmann::json(nlohmann::json)>()> make_normalizer;
  /// True when normalize() performs every check of validate() (throwing like it): the
  /// scheduler then calls normalize() alone, so that each point is validated once.
  bool normalize_validates = false;
  /// Runs one normalized spec with `omp_threads` threads inside; returns the result JSON
  /// ("status": "ok" | "failed", "error", "summary" {..., "wall_s"}, physics blocks). Any
  /// exception means the job failed with the exception's message. Must be reentrant: several
  /// workers call it at once.
  std::function<nlohmann::json(const nlohmann::json& spec, int omp_threads)> run;
  /// Optional: run() with the job's time limit and the sweep's stop request
  /// (JobRunContext). When set the scheduler calls it instead of run(); a kind whose solvers
  /// honour them stops a runaway job within about a second of its limit or of Ctrl-C.
  std::function<nlohmann::json(const nlohmann::json& spec, const JobRunContext& context)>
      run_in_context;
  /// Build and library facts recorded in each result's provenance (version, model_version,
  /// git_commit, git_dirty, compiler, cxx_flags, build_type, libraries {...}). Missing
  /// members are filled from the scheduler's own build facts.
  nlohmann::json info = nlohmann::json::object();
  /// JSON Schema of the specs (null: unknown). Gives axis columns their descriptions.
  nlohmann::json spec_schema;
  /// JSON Schema of the results (null: unknown). Output selectors of a study are checked
  /// against it, and exports take each output's description and unit from it.
  nlohmann::json result_schema;
};

}  // namespace rotorsweep::sched
