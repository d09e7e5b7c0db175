/// \file store_bench.cpp
/// Store benchmarks: sustained results per second through the writer thread (target >=
/// 20,000/s) with realistic result sizes, and key lookups.

#include <benchmark/benchmark.h>
#include <stdlib.h>
#include <time.h>

#include <filesystem>
#include <string>

#include "bench/BenchUtil.hpp"
#include "scheduler/JobKey.hpp"
#include "scheduler/Sha256.hpp"
#include "scheduler/Store.hpp"
#include "scheduler/StoreWriter.hpp"

namespace {

using rotorsweep::sched::JobRecord;
using rotorsweep::sched::Store;
using rotorsweep::sched::StoreWriter;

using rotorsweep::bench::process_cpu_seconds;
using rotorsweep::bench::temp_dir;

/// A record shaped like a damping result of the engine (about 1.5 kB of result JSON).
JobRecord make_record(std::int64_t i) {
  JobRecord r;
  nlohmann::json spec = {
      {"schema", "rotorsweep.job/1"},
      {"analysis", "damping"},
      {"condition", {{"advance_ratio", 0.001 * static_cast<double>(i)}, {"CT", 0.005}}},
      {"rotor", {{"blades", 4}, {"solidity", 0.07}, {"lock_number", 5.5}}}};
  r.spec = spec.dump();
  r.key = rotorsweep::sched::job_key(spec, "bench-1");
  r.kind = "rotorsweep.job/1";
  r.analysis = "damping";
  r.model_version = "bench-1";
  r.status = "ok";
  nlohmann::json modes = nlohmann::json::array();
  for (const char* label : {"lag1", "flap1", "torsion1"}) {
    modes.push_back({{"label", label},
                     {"sigma", -0.001 * static_cast<double>(i % 97)},
                     {"frequency_per_rev", 0.7326921335269806},
                     {"damping_ratio", 0.0030934371901627745},
                     {"participation", {{"flap", 0.0012}, {"lag", 0.998}, {"torsion", 0.0003}}}});
  }
  nlohmann::json result = {
      {"schema", "rotorsweep.result/1"},
      {"status", "ok"},
      {"damping", {{"method", "floquet"}, {"modes", modes}}},
      {"trim",
       {{"converged", true},
        {"controls_deg", {{"theta0", 6.78}, {"theta1c", 0.354}, {"theta1s", -1.317}}},
        {"CT", 0.00499986839628184},
        {"CP", 0.00021067754162329836}}},
      {"summary", {{"termination", "ok"}, {"iterations", 4}, {"rhs_evaluations", 26201}}}};
  r.result = result.dump();
  r.engine = rotorsweep::sched::EngineFacts::from_info(
      {{"version", "0.1.0"},
       {"git_commit", "0123456789ab"},
       {"git_dirty", false},
       {"compiler", "GNU 12.2.0"},
       {"libraries", {{"eigen", "3.4.0"}, {"sundials", "6.4.1"}}}});
  r.spec_hash = rotorsweep::sched::Sha256::hex(r.spec);
  r.host = "bench";
  r.started_at = r.ended_at = "2026-01-01T00:00:00.000Z";
  r.wall_s = 0.2;
  r.cpu_s = 0.2;
  r.solver_summary = result["summary"].dump();
  return r;
}

/// Submits N records from this thread and waits until all are committed (fresh database).
void BM_StoreThroughput(benchmark::State& state) {
  const auto n = state.range(0);
  std::vector<JobRecord> records;
  for (std::int64_t i = 0; i < n; ++i) records.push_back(make_record(i));
  const auto dir = temp_dir();
  int k = 0;
  double cpu = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::string db = (dir / ("db" + std::to_string(k++) + ".sqlite")).string();
    std::vector<JobRecord> copy = records;
    StoreWriter writer(db, false);
    state.ResumeTiming();
    const double cpu0 = process_cpu_seconds();
    for (auto& r : copy) writer.submit(std::move(r));
    writer.flush();
    cpu += process_cpu_seconds() - cpu0;
    state.PauseTiming();
    writer.stop();
    state.ResumeTiming();
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * n);
  // CPU seconds of the whole process (writer thread included): independent of other load.
  state.counters["results_per_cpu_s"] = static_cast<double>(state.iterations() * n) / cpu;
}
BENCHMARK(BM_StoreThroughput)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

/// find_job() of keys present in a 20,000-job store.
void BM_StoreLookup(benchmark::State& state) {
  const auto dir = temp_dir();
  const std::string db = (dir / "lookup.sqlite").string();
  std::vector<std::string> keys;
  {
    StoreWriter writer(db, false);
    for (std::int64_t i = 0; i < 20000; ++i) {
      JobRecord r = make_record(i);
      keys.push_back(r.key);
      writer.submit(std::move(r));
    }
  }
  Store store = Store::open_read_only(db);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(store.find_job(keys[i++ % keys.size()]));
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StoreLookup);

}  // namespace

BENCHMARK_MAIN();
