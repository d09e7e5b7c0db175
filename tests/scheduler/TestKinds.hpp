#pragma once
/// \file TestKinds.hpp
/// Trivial job kinds and helpers for the scheduler tests (no physics involved).

#include <stdlib.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "scheduler/Database.hpp"
#include "scheduler/JobKindRegistry.hpp"
#include "scheduler/Study.hpp"
#include "scheduler/Sweep.hpp"

namespace rotorsweep::sched::testing {

/// Counts calls of run(), per kind instance.
struct Counters {
  std::atomic<int> runs{0};
};

/// "test.echo/1": value = x * scale. x < 0 -> status failed; "throw": true -> exception;
/// "sleep_ms" sleeps; "bad" present -> validate() throws "/bad: must not be present".
/// The summary carries a wall_s that differs on every call (it must not reach the physics).
inline JobKind echo_kind(std::shared_ptr<Counters> counters, std::string model_version = "m1") {
  JobKind k;
  k.name = "test.echo/1";
  k.model_version = std::move(model_version);
  k.validate = [](const nlohmann::json& spec) {
    if (spec.contains("bad")) throw std::runtime_error("/bad: must not be present");
    if (spec.contains("x") && !spec["x"].is_number()) throw std::runtime_error("/x: a number");
  };
  k.normalize = [](const nlohmann::json& spec) {
    nlohmann::json out = spec;
    if (!out.contains("scale")) out["scale"] = 1;
    return out;
  };
  k.run = [counters](const nlohmann::json& spec, int omp_threads) {
    ++counters->runs;
    if (spec.value("throw", false)) throw std::runtime_error("kaboom at x=" + spec["x"].dump());
    if (spec.contains("sleep_ms")) {
      std::this_thread::sleep_for(std::chrono::milliseconds(spec["sleep_ms"].get<int>()));
    }
    const double x = spec.value("x", 0.0);
    const double wall =
        static_cast<double>(std::chrono::steady_clock::now().time_since_epoch().count() % 1000003) *
        1e-9;
    nlohmann::json summary = {{"termination", "ok"}, {"iterations", 3}, {"wall_s", wall}};
    if (x < 0) {
      return nlohmann::json{{"schema", "rotorsweep.result/1"},
                            {"status", "failed"},
                            {"error", "trim did not converge at x=" + spec["x"].dump()},
                            {"summary", summary}};
    }
    return nlohmann::json{
        {"schema", "rotorsweep.result/1"},
        {"status", "ok"},
        {"value", x * spec["scale"].get<double>()},
        {"threads", omp_threads > 0},
        {"modes", {{{"label", "a"}, {"sigma", -x}}, {{"label", "b"}, {"sigma", 2 * x}}}},
        {"summary", summary}};
  };
  k.info = {{"version", "test"}, {"libraries", {{"eigen", "none"}}}};
  return k;
}

/// A registry holding echo_kind(counters).
inline JobKindRegistry echo_registry(std::shared_ptr<Counters> counters) {
  JobKindRegistry r;
  r.add(echo_kind(std::move(counters)));
  return r;
}

/// A study over test.echo/1 with axes given as JSON text.
inline Study echo_study(const std::string& name, const std::string& axes_and_more) {
  const nlohmann::json doc =
      nlohmann::json::parse(R"({"schema":"rotorsweep.study/1","name":")" + name +
                            R"(","base":{"schema":"test.echo/1","x":0},)" + axes_and_more + "}");
  return Study::from_json(doc, "");
}

/// A fresh temporary directory removed at destruction.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rs_sched_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Sweep options for tests: `workers` workers on 2 cores, no progress output.
inline SweepOptions quiet(int workers = 2) {
  SweepOptions o;
  o.workers = workers;
  o.cores = 2;
  o.progress = ProgressMode::none;
  return o;
}

/// First column of the first row of a read-only query, as an integer.
inline std::int64_t query_int(const std::string& db, const std::string& sql) {
  Database d(db, Database::Mode::read_only);
  Statement st = d.prepare(sql);
  st.step();
  return st.column_int(0);
}

/// First column of the first row of a read-only query as text, "<no row>" when empty.
inline std::string query_text(const std::string& db, const std::string& sql) {
  Database d(db, Database::Mode::read_only);
  Statement st = d.prepare(sql);
  return st.step() ? st.column_text(0) : "<no row>";
}

}  // namespace rotorsweep::sched::testing
