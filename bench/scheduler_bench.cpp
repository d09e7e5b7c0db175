/// \file scheduler_bench.cpp
/// Scheduler benchmarks: per-job overhead of scheduler + store on a trivial job kind, the
/// speed-up of two workers on CPU-bound jobs, and the end-to-end re-run of a 10,000-point
/// all-cached study (whole-process timing of the rotorsweep binary).
///
/// Targets: overhead <= 50 us per job; 2 workers >= 1.8x 1 worker; cached re-run <= 2 s
/// (test job kind) and <= 0.3 s (engine jobs, idle machine).

#include <benchmark/benchmark.h>
#include <stdlib.h>
#include <sys/times.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench/BenchUtil.hpp"
#include "scheduler/JobKindRegistry.hpp"
#include "scheduler/Sweep.hpp"

namespace {

using rotorsweep::sched::JobKind;
using rotorsweep::sched::JobKindRegistry;
using rotorsweep::sched::ProgressMode;
using rotorsweep::sched::Study;
using rotorsweep::sched::Sweep;
using rotorsweep::sched::SweepOptions;

using rotorsweep::bench::process_cpu_seconds;
using rotorsweep::bench::temp_dir;

/// "bench.trivial/1": returns a small result at once. "bench.burn/1": spins the CPU for
/// burn_ms milliseconds of thread CPU time.
JobKindRegistry bench_kinds() {
  JobKindRegistry kinds;
  JobKind trivial;
  trivial.name = "bench.trivial/1";
  trivial.model_version = "bench-1";
  trivial.validate = [](const nlohmann::json&) {};
  trivial.normalize = [](const nlohmann::json& spec) { return spec; };
  trivial.run = [](const nlohmann::json& spec, int) {
    return nlohmann::json{{"status", "ok"},
                          {"value", spec.value("x", 0.0) * 2},
                          {"summary", {{"termination", "ok"}, {"iterations", 1}, {"wall_s", 0.0}}}};
  };
  kinds.add(trivial);
  JobKind burn = trivial;
  burn.name = "bench.burn/1";
  burn.run = [](const nlohmann::json& spec, int) {
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(spec.value("burn_ms", 10));
    double acc = spec.value("x", 0.0);
    while (std::chrono::steady_clock::now() < until) {
      for (int i = 0; i < 2000; ++i) acc = std::sin(acc + 1e-3);
    }
    return nlohmann::json{{"status", "ok"}, {"value", acc}};
  };
  kinds.add(burn);
  return kinds;
}

Study make_study(const std::string& kind, int points, const std::string& extra_base = "") {
  const std::string text = R"({"schema":"rotorsweep.study/1","name":"bench","base":{"schema":")" +
                           kind + "\"" + extra_base +
                           R"(},"axes":[{"path":"/x","range":{"start":0,"stop":1,"num":)" +
                           std::to_string(points) + R"(}}],"outputs":{"value":"/value"}})";
  return Study::from_json(nlohmann::json::parse(text), "");
}

SweepOptions options(int workers) {
  SweepOptions o;
  o.workers = workers;
  o.cores = 2;
  o.progress = ProgressMode::none;
  return o;
}

/// Whole sweep (plan, store setup, run, commit) of N trivial jobs into a fresh database,
/// reported per job.
void BM_SweepOverheadPerTrivialJob(benchmark::State& state) {
  const JobKindRegistry kinds = bench_kinds();
  const int n = static_cast<int>(state.range(0));
  const Study study = make_study("bench.trivial/1", n);
  const auto dir = temp_dir();
  int i = 0;
  double seconds = 0;
  double cpu = 0;
  for (auto _ : state) {
    const std::string db = (dir / ("db" + std::to_string(i++) + ".sqlite")).string();
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = process_cpu_seconds();
    const auto report = Sweep(kinds, options(static_cast<int>(state.range(1)))).run(study, db);
    cpu += process_cpu_seconds() - cpu0;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (report.computed_ok != static_cast<std::uint64_t>(n)) state.SkipWithError("jobs missing");
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["us_per_job"] = 1e6 * seconds / static_cast<double>(state.iterations() * n);
  // CPU microseconds of all threads per job: what the overhead costs regardless of other load.
  state.counters["cpu_us_per_job"] = 1e6 * cpu / static_cast<double>(state.iterations() * n);
}
BENCHMARK(BM_SweepOverheadPerTrivialJob)
    ->ArgNames({"jobs", "workers"})
    ->Args({500, 1})
    ->Args({5000, 1})
    ->Args({500, 2})
    ->Args({5000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// 24 CPU-bound jobs of 25 ms with 1 and with 2 workers.
void BM_CpuBoundJobs(benchmark::State& state) {
  const JobKindRegistry kinds = bench_kinds();
  const Study study = make_study("bench.burn/1", 24, R"(,"burn_ms":25)");
  const auto dir = temp_dir();
  int i = 0;
  for (auto _ : state) {
    const std::string db = (dir / ("db" + std::to_string(i++) + ".sqlite")).string();
    Sweep(kinds, options(static_cast<int>(state.range(0)))).run(study, db);
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * 24);
}
BENCHMARK(BM_CpuBoundJobs)
    ->ArgName("workers")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

/// Both worker counts in one measurement: reports speedup = t(1 worker) / t(2 workers).
void BM_TwoWorkerSpeedup(benchmark::State& state) {
  const JobKindRegistry kinds = bench_kinds();
  const Study study = make_study("bench.burn/1", 24, R"(,"burn_ms":25)");
  const auto dir = temp_dir();
  double t1 = 0;
  double t2 = 0;
  int i = 0;
  for (auto _ : state) {
    for (int workers : {1, 2}) {
      const std::string db = (dir / ("db" + std::to_string(i++) + ".sqlite")).string();
      const auto t0 = std::chrono::steady_clock::now();
      Sweep(kinds, options(workers)).run(study, db);
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      (workers == 1 ? t1 : t2) += dt;
    }
  }
  std::filesystem::remove_all(dir);
  state.counters["speedup"] = t1 / t2;
}
BENCHMARK(BM_TwoWorkerSpeedup)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// `rotorsweep run` of a 10,000-point study whose points are all cached: the whole process,
/// from exec to exit (study load, expansion, validation, keys, lookups, run bookkeeping).
void BM_CachedRerun10kWholeProcess(benchmark::State& state) {
  const auto dir = temp_dir();
  const std::string study = (dir / "cached.json").string();
  std::ofstream(study) << R"({"schema":"rotorsweep.study/1","name":"cached10k",
    "base":{"schema":"rotorsweep.testjob/1"},
    "axes":[{"path":"/x","range":{"start":0,"stop":99,"num":100}},
            {"path":"/sleep_ms","values":[0]},
            {"path":"/label","range":{"start":0,"stop":99,"num":100}}],
    "outputs":{"value":"/value"}})";
  const std::string db = (dir / "cached.sqlite").string();
  const std::string command = "cd " + dir.string() + " && " + std::string(ROTORSWEEP_EXE) +
                              " run " + study + " --db " + db + " --progress none > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) state.SkipWithError("first run failed");
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) state.SkipWithError("cached re-run failed");
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_CachedRerun10kWholeProcess)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

/// The same for ENGINE jobs (rotorsweep.job/1, hover flap damping: cheap to compute once):
/// every point is expanded, validated as a job (schema, semantics, spring sizing), normalized,
/// keyed and looked up. Target: <= 0.3 s on an idle machine. The first run (10,000 engine
/// jobs, about 10 s on two idle cores) is not timed. Counters: CPU seconds of the child
/// processes per re-run (user + system), which a loaded machine changes much less than the
/// wall time.
void BM_CachedEngineRerun10kWholeProcess(benchmark::State& state) {
  const auto dir = temp_dir();
  // A base "$ref" stays inside the working directory: the example is copied beside the study
  // and the binary runs there.
  const std::string base = "hover_flap_damping.job.json";
  std::filesystem::copy_file(std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/examples/" + base,
                             dir / base, std::filesystem::copy_options::overwrite_existing);
  const std::string study = (dir / "cached_engine.json").string();
  std::ofstream(study) << R"({"schema":"rotorsweep.study/1","name":"cachedengine10k",
    "base":{"$ref":")" << base
                       << R"("},
    "axes":[{"path":"/rotor/lock_number","range":{"start":1,"stop":12.88,"num":100}},
            {"path":"/rotor/blade/flap_frequency_per_rev","range":{"start":1,"stop":1.198,"num":100}}],
    "outputs":{"flap_sigma":"/damping/modes/label=flap1/sigma"}})";
  const std::string db = (dir / "cached_engine.sqlite").string();
  const std::string command = "cd " + dir.string() + " && " + std::string(ROTORSWEEP_EXE) +
                              " run " + study + " --db " + db + " --progress none > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) state.SkipWithError("first run failed");
  double cpu = 0;
  for (auto _ : state) {
    struct tms t0 {};
    struct tms t1 {};
    ::times(&t0);
    if (std::system(command.c_str()) != 0) state.SkipWithError("cached re-run failed");
    ::times(&t1);
    cpu += static_cast<double>((t1.tms_cutime + t1.tms_cstime) - (t0.tms_cutime + t0.tms_cstime)) /
           static_cast<double>(::sysconf(_SC_CLK_TCK));
  }
  std::filesystem::remove_all(dir);
  state.counters["child_cpu_s"] = cpu / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_CachedEngineRerun10kWholeProcess)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
