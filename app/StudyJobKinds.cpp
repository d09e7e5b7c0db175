/// \file StudyJobKinds.cpp
#include "app/StudyJobKinds.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>
#include <utility>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/JobNormalizer.hpp"
#include "engine/jobs/RunJob.hpp"
#include "engine/jobs/SchemaValidator.hpp"

namespace rotorsweep::app {
namespace {

void check_count(const nlohmann::json& spec, const char* name) {
  const auto it = spec.find(name);
  if (it == spec.end()) return;
  if (!it->is_number_integer() || it->get<long long>() < 0 || it->get<long long>() > 600000) {
    throw SpecError(std::string("/") + name, "an integer from 0 to 600000 (milliseconds)");
  }
}

void check_bool(const nlohmann::json& spec, const char* name) {
  const auto it = spec.find(name);
  if (it != spec.end() && !it->is_boolean()) throw SpecError(std::string("/") + name, "a boolean");
}

/// The test kind's run: sleeps and burns as asked; stops like an engine job whose budget is
/// spent (failed, "budget exceeded ...") once the context's time limit or stop request is hit.
nlohmann::json run_test_job(const nlohmann::json& spec, const sched::JobRunContext& context) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto spent = [&] {
    if (context.stop && context.stop->load()) return "stop request";
    if (context.timeout_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
            context.timeout_s)
      return "wall time";
    return "";
  };
  const double x = spec.at("x").get<double>();
  if (spec.at("throw").get<bool>())
    throw std::runtime_error("testjob: asked to throw at x=" + spec["x"].dump());
  const auto sleep_end = t0 + std::chrono::milliseconds(spec.at("sleep_ms").get<int>());
  std::string why;
  while (std::chrono::steady_clock::now() < sleep_end && (why = spent()).empty()) {
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
        std::chrono::milliseconds(5), sleep_end - std::chrono::steady_clock::now()));
  }
  // CPU-bound work: a deterministic recurrence until burn_ms of wall time have passed.
  double acc = 0;
  const auto burn = std::chrono::milliseconds(spec.at("burn_ms").get<int>());
  while (why.empty() && std::chrono::steady_clock::now() - t0 < burn && (why = spent()).empty()) {
    for (int i = 0; i < 10000; ++i) acc = std::sin(acc + 1e-3 * i);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json summary = {{"termination", "ok"},  {"message", ""},
                            {"iterations", 1},      {"rhs_evaluations", 0},
                            {"residual_norm", 0.0}, {"wall_s", wall + 0.0 * acc}};
  if (!why.empty()) {
    summary["termination"] = "budget";
    return nlohmann::json{{"schema", "rotorsweep.result/1"},
                          {"status", "failed"},
                          {"error", "budget exceeded (" + why + ")"},
                          {"analysis", spec["analysis"]},
                          {"summary", summary}};
  }
  if (spec.at("fail").get<bool>()) {
    summary["termination"] = "max_iterations";
    return nlohmann::json{{"schema", "rotorsweep.result/1"},
                          {"status", "failed"},
                          {"error", "testjob: asked to fail at x=" + spec["x"].dump()},
                          {"analysis", spec["analysis"]},
                          {"summary", summary}};
  }
  return nlohmann::json{{"schema", "rotorsweep.result/1"},
                        {"status", "ok"},
                        {"analysis", spec["analysis"]},
                        {"echo", spec},
                        {"value", x * x},
                        {"modes", {{{"label", "m1"}, {"sigma", -x}}}},
                        {"summary", summary}};
}

/// The normalized spec without the members that are not physics.
nlohmann::json without_non_physics(nlohmann::json out) {
  for (const char* pointer : kNotPhysics) {
    const nlohmann::json::json_pointer p(pointer);
    if (out.contains(p)) out[p.parent_pointer()].erase(p.back());
  }
  return out;
}

}  // namespace

nlohmann::json normalized_engine_job(const nlohmann::json& spec) {
  // validates: schema, semantics, springs
  return without_non_physics(jobs::normalize_job(spec));
}

sched::JobKind engine_job_kind() {
  sched::JobKind k;
  k.name = "rotorsweep.job/1";
  k.model_version = jobs::model_version();
  k.validate = [](const nlohmann::json& spec) { jobs::validate_job(spec); };
  k.normalize = [](const nlohmann::json& spec) { return normalized_engine_job(spec); };
  k.make_normalizer = [] {
    auto normalizer = std::make_shared<jobs::JobNormalizer>();
    return [normalizer](nlohmann::json spec) {
      return without_non_physics(normalizer->normalize(std::move(spec)));
    };
  };
  k.normalize_validates = true;  // normalize_job calls validate_job: once per point
  k.spec_schema = nlohmann::json::parse(jobs::schema_text(jobs::SchemaKind::kJob));
  k.result_schema = nlohmann::json::parse(jobs::schema_text(jobs::SchemaKind::kResult));
  k.run = [](const nlohmann::json& spec, int omp_threads) {
    jobs::RunOptions options;
    options.omp_threads = omp_threads;
    return jobs::run_job(spec, options);
  };
  k.run_in_context = [](const nlohmann::json& spec, const sched::JobRunContext& context) {
    jobs::RunOptions options;
    options.omp_threads = context.omp_threads;
    options.max_wall_s = context.timeout_s;
    options.cancel = context.stop;
    return jobs::run_job(spec, options);
  };
  k.info = jobs::engine_info();
  return k;
}

sched::JobKind test_job_kind() {
  sched::JobKind k;
  k.name = "rotorsweep.testjob/1";
  k.model_version = "testjob-1";
  k.validate = [](const nlohmann::json& spec) {
    if (!spec.is_object()) throw SpecError("", "a JSON object");
    check_count(spec, "sleep_ms");
    check_count(spec, "burn_ms");
    check_bool(spec, "fail");
    check_bool(spec, "throw");
    if (spec.contains("x") && !spec["x"].is_number()) throw SpecError("/x", "a number");
  };
  k.normalize = [](const nlohmann::json& spec) {
    nlohmann::json out = spec;
    for (const char* name : {"sleep_ms", "burn_ms"}) {
      if (!out.contains(name)) out[name] = 0;
    }
    for (const char* name : {"fail", "throw"}) {
      if (!out.contains(name)) out[name] = false;
    }
    if (!out.contains("x")) out["x"] = 0;
    if (!out.contains("analysis")) out["analysis"] = "echo";
    return out;
  };
  k.run = [](const nlohmann::json& spec, int) { return run_test_job(spec, {}); };
  k.run_in_context = run_test_job;
  k.info = {{"version", "testjob"}, {"model_version", "testjob-1"}};
  return k;
}

sched::JobKindRegistry study_job_kinds() {
  sched::JobKindRegistry kinds;
  kinds.add(engine_job_kind());
  kinds.add(test_job_kind());
  return kinds;
}

}  // namespace rotorsweep::app
