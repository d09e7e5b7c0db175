#pragma once
/// \file JobRecord.hpp
/// Everything the store writes when a job finishes: job state, result, provenance. Workers
/// serialize everything; the writer thread only binds the texts.

#include <cstdint>
#include <memory>
#include <string>

#include "scheduler/EngineFacts.hpp"

namespace rotorsweep::sched {

/// One finished job, as handed from a worker to the writer thread.
struct JobRecord {
  std::string key;            ///< job key
  std::string kind;           ///< job kind name (the spec's "schema")
  std::string analysis;       ///< the spec's "analysis" ("" if none)
  std::string model_version;  ///< the kind's model version
  std::string spec;           ///< canonical normalized spec
  std::string spec_hash;      ///< SHA-256 of spec ("" : computed by the store)
  std::string status;         ///< "ok", "failed" or "timeout"
  std::string error;          ///< message when not ok
  int attempts = 1;           ///< attempts made in this invocation
  std::string result;         ///< result JSON text, /summary/wall_s removed
  // Provenance.
  std::int64_t run_id = 0;
  std::shared_ptr<const EngineFacts> engine;  ///< the kind's facts (null: unknown): a builds row
  std::string host;
  int workers = 1;
  int omp_threads = 1;
  std::string started_at;  ///< ISO 8601 UTC
  std::string ended_at;
  double wall_s = 0.0;          ///< measured by the scheduler around run()
  double cpu_s = 0.0;           ///< worker thread CPU time around run()
  double solver_wall_s = -1.0;  ///< /summary/wall_s the job reported (< 0: none)
  std::string solver_summary;   ///< JSON text of the result's /summary (with wall_s), "" if none
};

}  // namespace rotorsweep::sched
