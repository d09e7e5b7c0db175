/// \file JobExecution.cpp
#include "scheduler/JobExecution.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <new>

#include "scheduler/CanonicalJson.hpp"
#include "scheduler/Interrupt.hpp"
#include "scheduler/JobRunContext.hpp"
#include "scheduler/Sha256.hpp"
#include "scheduler/SystemFacts.hpp"

namespace rotorsweep::sched {
namespace {

/// What one call of the kind's run() gave.
struct Outcome {
  std::string status;
  std::string error;
  nlohmann::json result;
  bool threw = false;
};

/// The result stored for a run that gave none: a failed result of the kind's contract
/// (rotorsweep.result/1 requires "analysis" and "engine" besides status and error; issue 9
/// defect 11), whatever the run threw.
nlohmann::json failed_result(const JobKind& kind, const nlohmann::json& spec,
                             const std::string& error) {
  nlohmann::json out = {{"schema", "rotorsweep.result/1"}, {"status", "failed"}, {"error", error}};
  if (const auto a = spec.find("analysis"); a != spec.end() && a->is_string()) out["analysis"] = *a;
  const auto version = kind.info.find("version");
  out["engine"] = {
      {"version", version != kind.info.end() && version->is_string() ? version->get<std::string>()
                                                                     : std::string("unknown")},
      {"model_version", kind.model_version}};
  return out;
}

Outcome run_once(const JobKind& kind, const nlohmann::json& spec, const JobRunContext& context) {
  Outcome out;
  try {
    out.result = kind.run_in_context ? kind.run_in_context(spec, context)
                                     : kind.run(spec, context.omp_threads);
  } catch (const std::bad_alloc&) {
    out.threw = true;
    out.status = "failed";
    out.error = "out of memory: the job needed more memory than the process was given";
  } catch (const std::exception& e) {
    out.threw = true;
    out.status = "failed";
    out.error = e.what();
  } catch (...) {
    out.threw = true;
    out.status = "failed";
    out.error = "unknown exception";
  }
  if (out.threw) {
    out.result = failed_result(kind, spec, out.error);
    return out;
  }
  if (!out.result.is_object()) {
    out.status = "failed";
    out.error = "the job returned no JSON object";
    out.result = failed_result(kind, spec, out.error);
    return out;
  }
  const std::string status = out.result.value("status", std::string("ok"));
  if (status == "ok") {
    out.status = "ok";
  } else {
    out.status = "failed";
    const auto error = out.result.find("error");
    out.error = error != out.result.end() && error->is_string()
                    ? error->get<std::string>()
                    : "the job reported status \"" + status + "\"";
  }
  return out;
}

}  // namespace

JobRecord execute_job(const JobKind& kind, const nlohmann::json& spec, const std::string& key,
                      const ExecutionSettings& settings) {
  JobRecord record;
  record.key = key;
  record.run_id = settings.run_id;
  record.host = settings.host;
  record.workers = settings.workers;
  record.omp_threads = settings.omp_threads;
  record.kind = kind.name;
  record.model_version = kind.model_version;
  record.engine = settings.engine;
  const nlohmann::json normalized = kind.normalize(spec);
  record.spec = canonical_json(normalized);
  // One pass over the spec gives both hashes: sha256(spec) and sha256(spec "\n" model).
  Sha256 hasher;
  hasher.update(record.spec);
  Sha256 spec_only = hasher;
  record.spec_hash = Sha256::to_hex(spec_only.finish());
  hasher.update("\n");
  hasher.update(kind.model_version);
  const std::string key_now = Sha256::to_hex(hasher.finish());
  if (const auto a = normalized.find("analysis"); a != normalized.end() && a->is_string()) {
    record.analysis = a->get<std::string>();
  }
  const std::atomic<bool> never{false};
  JobRunContext context;
  context.omp_threads = settings.omp_threads;
  context.timeout_s = std::max(0.0, settings.timeout_s);
  context.stop = settings.stop != nullptr ? settings.stop : &never;
  Outcome outcome;
  for (int attempt = 0; attempt <= std::max(0, settings.retries); ++attempt) {
    record.attempts = attempt + 1;
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_seconds();
    record.started_at = now_iso8601_utc();
    outcome = run_once(kind, normalized, context);
    record.ended_at = now_iso8601_utc();
    record.cpu_s = thread_cpu_seconds() - cpu0;
    record.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!outcome.threw || interrupt_requested()) break;  // only exceptions are retried
  }
  if (key_now != key) {
    outcome.status = "failed";
    outcome.error = "normalize() is not deterministic: the key changed between plan and run";
  }
  if (settings.timeout_s > 0 && record.wall_s > settings.timeout_s) {
    // Ok but late, or stopped by its budget at the limit: both are timeouts.
    outcome.error = (outcome.status == "ok" ? "the job ran " : "stopped after ") +
                    std::to_string(record.wall_s) + " s, limit " +
                    std::to_string(settings.timeout_s) + " s";
    outcome.status = "timeout";
  }
  // Timing is provenance: keep it out of the physics JSON.
  if (auto summary = outcome.result.find("summary");
      summary != outcome.result.end() && summary->is_object()) {
    record.solver_summary = summary->dump();
    if (auto wall = summary->find("wall_s"); wall != summary->end()) {
      if (wall->is_number()) record.solver_wall_s = wall->get<double>();
      summary->erase(wall);
    }
  }
  // The job key travels with the result (the kind cannot know it: the scheduler makes it).
  outcome.result["spec_key"] = key;
  record.status = outcome.status;
  record.error = outcome.error;
  record.result = outcome.result.dump();
  return record;
}

}  // namespace rotorsweep::sched
