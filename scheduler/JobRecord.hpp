#pragma once
/// \file JobRecord.hpp
/// Everything the store writes when a job finishes: job state, result, provenance.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace rotorsweep::sched {

/// One finished job, as handed from a worker to the writer thread.
struct JobRecord {
  std::string key;            ///< job key
  std::string kind;           ///< job kind name (the spec's "schema")
  std::string analysis;       ///< the spec's "analysis" ("" if none)
  std::string model_version;  ///< the kind's model version
  std::string spec;           ///< canonical normalized spec
  std::string status;         ///< "ok", "failed" or "timeout"
  std::string error;          ///< message when not ok
  int attempts = 1;           ///< attempts made in this invocation
  std::string result;         ///< result JSON text, /summary/wall_s removed
  // Provenance.
  std::int64_t run_id = 0;
  nlohmann::json engine_info = nlohmann::json::object();  ///< the kind's info, completed
  std::string host;
  int workers = 1;
  int omp_threads = 1;
  std::string started_at;  ///< ISO 8601 UTC
  std::string ended_at;
  double wall_s = 0.0;            ///< measured by the scheduler around run()
  double cpu_s = 0.0;             ///< worker thread CPU time around run()
  double solver_wall_s = -1.0;    ///< /summary/wall_s the job reported (< 0: none)
  nlohmann::json solver_summary;  ///< the result's /summary (with wall_s), null if none
};

}  // namespace rotorsweep::sched
