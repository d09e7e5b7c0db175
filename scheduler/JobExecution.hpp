#pragma once
/// \file JobExecution.hpp
/// Running one planned job into the record the store writes: the kind's run() with retries,
/// the cooperative timeout, the timing kept out of the physics JSON, and the job key added to
/// the result. The same code runs a job in a local worker thread and on an MPI compute rank.

#include <atomic>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "scheduler/EngineFacts.hpp"
#include "scheduler/JobKind.hpp"
#include "scheduler/JobRecord.hpp"

namespace rotorsweep::sched {

/// Where and how a job runs (copied into its provenance).
struct ExecutionSettings {
  std::int64_t run_id = 0;  ///< runs.run_id of the invocation (0: not known here)
  std::string host;         ///< host that runs the job
  int workers = 1;          ///< worker threads of that process
  int omp_threads = 1;      ///< OpenMP threads the job may use
  int retries = 0;          ///< extra attempts after run() THREW
  double timeout_s = 0;     ///< limit in seconds (the job's solver budget); 0 = none
  /// Set by the caller when the run is interrupted; jobs of kinds that honour it stop at once
  /// (nullptr: never set).
  const std::atomic<bool>* stop = nullptr;
  std::shared_ptr<const EngineFacts> engine;  ///< the kind's build facts
};

/// Runs the job of `spec` (a point's spec as the study builds it) planned under `key`.
/// Never throws for a job that fails or throws (stored failed with its message); throws only
/// if `normalize` throws (a spec that planned fine cannot, unless normalize is not pure).
JobRecord execute_job(const JobKind& kind, const nlohmann::json& spec, const std::string& key,
                      const ExecutionSettings& settings);

}  // namespace rotorsweep::sched
