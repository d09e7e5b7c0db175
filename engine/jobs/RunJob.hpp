#pragma once
/// \file RunJob.hpp
/// A job is a pure function: JSON spec -> JSON result (rotorsweep.result/1).

#include <atomic>
#include <nlohmann/json.hpp>
#include <string>

namespace rotorsweep::jobs {

/// How a job may run. Never part of the physics: results do not depend on it.
struct RunOptions {
  int omp_threads = 1;  ///< OpenMP threads a job may use inside (monodromy columns)
  /// Wall-clock seconds the job may take (a budget the integrators and Newton loops check);
  /// 0 = unlimited. A job past it ends with "status": "failed", error "budget exceeded (wall
  /// time): ...".
  double max_wall_s = 0.0;
  /// Stop request from another thread (an interrupt), or null; ends the job like max_wall_s.
  const std::atomic<bool>* cancel = nullptr;
};

/// Checks a job spec against schemas/job.schema.json and the engine's semantic rules.
/// Throws rotorsweep::SpecError naming the JSON pointer of the first offending field.
void validate_job(const nlohmann::json& spec);

/// Runs one job. Throws SpecError for invalid input (exit code 2 territory). Physics failures
/// (no convergence, integrator failure) do not throw: they return a result with
/// "status": "failed" and "error". The result holds "summary" (with "wall_s", which is
/// provenance: callers that store physics fields move it out).
nlohmann::json run_job(const nlohmann::json& spec, const RunOptions& options = {});

/// The spec with every default filled in and numbers in canonical form: two specs that
/// describe the same physics normalize to the same JSON (the scheduler hashes this).
/// Throws SpecError like validate_job.
nlohmann::json normalize_job(const nlohmann::json& spec);

/// Build and library facts for provenance: version, model_version, git_commit, git_dirty,
/// compiler, cxx_flags, build_type, libraries {eigen, sundials, nlohmann_json}.
nlohmann::json engine_info();

/// Engine version, e.g. "0.1.0".
std::string engine_version();

/// Physics model version: part of every job key, bumped when any result may change.
std::string model_version();

}  // namespace rotorsweep::jobs
