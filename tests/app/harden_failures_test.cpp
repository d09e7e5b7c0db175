/// \file harden_failures_test.cpp
/// Failed jobs keep the result contract (issue 9 defect 11: "a failed result with a null where
/// a number belongs") and an exhausted memory is labelled as such (defect 10). Every stored
/// result of each failure kind is checked against schemas/result.schema.json, the contract of
/// /work/shared/design/ARCHITECTURE.md (not a physics value: a contract check).

#include <gtest/gtest.h>

#include <fstream>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/core/SpecError.hpp"
#include "engine/jobs/RunJob.hpp"
#include "engine/jobs/SchemaValidator.hpp"
#include "scheduler/Database.hpp"
#include "scheduler/JobExecution.hpp"
#include "scheduler/JobKey.hpp"
#include "scheduler/JobKind.hpp"
#include "scheduler/Statement.hpp"
#include "study_subprocess.hpp"

namespace rotorsweep::study_test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

nlohmann::json example(const std::string& name) {
  std::ifstream in(std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/examples/" + name);
  return nlohmann::json::parse(in);
}

std::string study(const std::string& name, const nlohmann::json& base, const nlohmann::json& mu) {
  return nlohmann::json{{"schema", "rotorsweep.study/1"},
                        {"name", name},
                        {"base", base},
                        {"axes", {{{"path", "/condition/advance_ratio"}, {"values", mu}}}}}
      .dump();
}

/// Every stored result with its job's status, as {status, result JSON}.
std::vector<std::pair<std::string, nlohmann::json>> stored_results(const std::string& db) {
  sched::Database d(db, sched::Database::Mode::read_only);
  sched::Statement st =
      d.prepare("SELECT j.status, r.result FROM jobs j JOIN results r USING (job_id) ORDER BY 1");
  std::vector<std::pair<std::string, nlohmann::json>> out;
  while (st.step()) out.emplace_back(st.column_text(0), nlohmann::json::parse(st.column_text(1)));
  return out;
}

/// "" if `result` is valid against schemas/result.schema.json, else the violation.
std::string schema_violation(const nlohmann::json& result) {
  try {
    jobs::validate_against_schema(result, jobs::SchemaKind::kResult);
    return "";
  } catch (const SpecError& e) {
    return e.what();
  }
}

// Defect 11, the engine's own failures through the binary: a trim that does not converge
// (solver failure: one Newton iteration allowed) and a runaway trim stopped by --timeout (its
// solver budget). Each stored result, failed or timeout, is valid against the result schema:
// no null where the schema wants a number, "error" present, the engine named.
TEST(HardenFailures, StoredResultsOfSolverFailuresAndTimeoutsAreValidAgainstTheResultSchema) {
  Workdir w;
  const std::string db = w.path("f.sqlite");
  nlohmann::json capped = example("soft_inplane_mu03.job.json");
  capped["numerics"]["max_iterations"] = 1;
  capped["numerics"]["periodic_tolerance"] = 1e-14;
  capped["trim"]["max_iterations"] = 1;
  auto r = w.run({"run", w.write("c.json", study("capped", capped, {0.1, 0.3})), "--db", db,
                  "--progress", "none"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  nlohmann::json runaway = example("soft_inplane_mu03.job.json");
  runaway["trim"] = {{"type", "fixed_controls"}, {"controls_deg", {{"theta0", -40}}}};
  r = w.run({"run", w.write("r.json", study("runaway", runaway, {0.5})), "--db", db, "--timeout",
             "0.5", "-j", "1", "--progress", "none"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  const auto results = stored_results(db);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].first, "failed");
  EXPECT_EQ(results[1].first, "failed");
  EXPECT_EQ(results[2].first, "timeout");
  for (const auto& [status, result] : results) {
    EXPECT_EQ(schema_violation(result), "") << status << ": " << result.dump();
    EXPECT_EQ(result.value("status", ""), "failed") << result.dump();
  }
}

/// The engine's job kind as the command line registers it (app/StudyJobKinds.cpp), with a run
/// that throws `thrown` instead of computing: a failure outside run_job's own handling (an
/// exception in the loads, a spec the engine refuses only when it runs, memory exhausted).
sched::JobKind throwing_engine_kind(std::function<void()> thrown) {
  sched::JobKind k;
  k.name = "rotorsweep.job/1";
  k.model_version = jobs::model_version();
  k.validate = [](const nlohmann::json& spec) { jobs::validate_job(spec); };
  k.normalize = [](const nlohmann::json& spec) { return jobs::normalize_job(spec); };
  k.run = [thrown](const nlohmann::json&, int) -> nlohmann::json {
    thrown();
    return {};
  };
  k.info = jobs::engine_info();
  return k;
}

sched::JobRecord run_throwing(std::function<void()> thrown) {
  const sched::JobKind kind = throwing_engine_kind(std::move(thrown));
  const nlohmann::json spec = example("hover_flap_damping.job.json");
  const std::string key = sched::job_key(kind.normalize(spec), kind.model_version);
  return sched::execute_job(kind, spec, key, {});
}

// Defect 11, failures the scheduler catches: the result it stores for a run that threw lacked
// the schema's required "analysis" and "engine". It is now a valid failed result of its kind.
TEST(HardenFailures, AResultStoredForARunThatThrewIsValidAgainstTheResultSchema) {
  const std::vector<std::pair<std::string, std::function<void()>>> cases = {
      {"runtime_error", [] { throw std::runtime_error("hub loads: a non-finite blade load"); }},
      {"SpecError", [] { throw SpecError("/rotor/blade", "springs cannot be sized"); }},
      {"bad_alloc", [] { throw std::bad_alloc(); }},
  };
  for (const auto& [name, thrown] : cases) {
    const sched::JobRecord record = run_throwing(thrown);
    EXPECT_EQ(record.status, "failed") << name;
    const nlohmann::json result = nlohmann::json::parse(record.result);
    EXPECT_EQ(schema_violation(result), "") << name << ": " << result.dump();
    EXPECT_EQ(result.value("analysis", ""), "damping") << name;
    EXPECT_EQ(result["engine"].value("model_version", ""), jobs::model_version()) << name;
    EXPECT_EQ(result.value("error", ""), record.error) << name;
  }
}

// Defect 10: a job that exhausts memory was stored with the library's bare "std::bad_alloc".
TEST(HardenFailures, AJobThatRanOutOfMemoryIsStoredWithAnOutOfMemoryError) {
  const sched::JobRecord record = run_throwing([] { throw std::bad_alloc(); });
  EXPECT_TRUE(contains(record.error, "out of memory")) << record.error;
}

/// Runs `rotorsweep args...` in `w` with its address space limited to `kib` KiB (ulimit -v).
Workdir::Result run_limited(Workdir& w, long kib, const std::string& args) {
  Child child(
      {"/bin/sh", "-c",
       "ulimit -v " + std::to_string(kib) + " && exec " + std::string(ROTORSWEEP_EXE) + " " + args},
      w.path("lim.out"), w.path("lim.err"), w.path(""));
  const int code = child.wait();
  return {code, child.out(), child.err()};
}

// Defect 10: the out-of-memory label through the binary. A 12 MB job file of 6 million
// numbers needs about 100 MB parsed (16 bytes a value and the array's growth); under a 160 MB
// address-space limit its parse fails with bad_alloc, which the command reports as
// "out of memory" (exit 2), not as invalid input or raw library text. The same limit with a
// small invalid file gives the usual message: the limit alone does not fail the command.
TEST(HardenFailures, AnInputThatExhaustsMemoryIsReportedAsOutOfMemory) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of shadow memory at start: under a `ulimit -v` of a
  // few hundred MB the sanitized binary cannot start at all (it dies with SIGSEGV, 139).
  GTEST_SKIP() << "a virtual-memory limit cannot apply to an AddressSanitizer build";
#endif
  Workdir w;
  {
    std::ofstream big(w.path("big.json"));
    big << "[0";
    for (int i = 1; i < 6'000'000; ++i) big << ",0";
    big << "]";
  }
  w.write("small.json", "[0, 0]");
  const auto small = run_limited(w, 160'000, "validate small.json");
  EXPECT_EQ(small.code, 2) << small.err;
  EXPECT_TRUE(contains(small.err, "invalid input: /: expected an object")) << small.err;
  const auto big = run_limited(w, 160'000, "validate big.json");
  EXPECT_EQ(big.code, 2) << big.err;
  EXPECT_TRUE(contains(big.err, "rotorsweep: out of memory: ")) << big.err;
  EXPECT_FALSE(contains(big.err, "std::bad_alloc")) << big.err;
}

}  // namespace
}  // namespace rotorsweep::study_test
