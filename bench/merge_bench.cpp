/// \file merge_bench.cpp
/// `rotorsweep merge` cost: results per second merged into a fresh main store (target >=
/// 50,000/s), for shards of the trivial test job kind (about 300 bytes of result) as the
/// number and size of shards grow, and for engine-sized results (about 1.5 kB). Each shard
/// holds one key range of a study, one run and one build, as `run --shard K/N` leaves it (or,
/// for comparison, keys spread over the whole key space). Counters:
/// results_per_s (wall), results_per_cpu_s, first_shard_ms and last_shard_ms (the merge of
/// the first and of the last shard: how the cost moves as the main store grows).

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bench/BenchUtil.hpp"
#include "scheduler/JobKey.hpp"
#include "scheduler/Sha256.hpp"
#include "scheduler/Shard.hpp"
#include "scheduler/Store.hpp"
#include "scheduler/StoreMerge.hpp"
#include "scheduler/StoreWriter.hpp"

namespace {

using rotorsweep::bench::process_cpu_seconds;
using rotorsweep::bench::temp_dir;
using rotorsweep::sched::JobRecord;
using rotorsweep::sched::shard_of;
using rotorsweep::sched::Store;
using rotorsweep::sched::StoreWriter;

/// A finished job of shard `shard`, number `i`: the trivial kind's result, or an
/// engine-sized one (three damping modes and a trim, about 1.5 kB).
JobRecord make_record(int shard, std::int64_t i, bool engine_sized, std::int64_t run_id) {
  JobRecord r;
  const nlohmann::json spec = {{"schema", "rotorsweep.testjob/1"},
                               {"x", static_cast<double>(i)},
                               {"shard", shard},
                               {"burn_ms", 0},
                               {"sleep_ms", 0}};
  r.spec = spec.dump();
  r.key = rotorsweep::sched::job_key(spec, "bench-1");
  r.kind = "rotorsweep.testjob/1";
  r.model_version = "bench-1";
  r.status = "ok";
  const double x = static_cast<double>(i);
  nlohmann::json result = {{"schema", "rotorsweep.result/1"},
                           {"status", "ok"},
                           {"spec", spec},
                           {"value", x * x},
                           {"modes", {{{"label", "m1"}, {"sigma", -x}}}}};
  if (engine_sized) {
    nlohmann::json modes = nlohmann::json::array();
    for (const char* label : {"lag1", "flap1", "torsion1"}) {
      modes.push_back({{"label", label},
                       {"sigma", -0.001 * static_cast<double>(i % 97)},
                       {"frequency_per_rev", 0.7326921335269806},
                       {"damping_ratio", 0.0030934371901627745},
                       {"participation", {{"flap", 0.0012}, {"lag", 0.998}, {"torsion", 0.0003}}}});
    }
    result["damping"] = {{"method", "floquet"}, {"modes", modes}};
    result["trim"] = {{"converged", true},
                      {"controls_deg", {{"theta0", 6.78}, {"theta1c", 0.354}, {"theta1s", -1.3}}},
                      {"CT", 0.00499986839628184},
                      {"CP", 0.00021067754162329836}};
    result["summary"] = {{"termination", "ok"}, {"iterations", 4}, {"rhs_evaluations", 26201}};
  }
  result["spec_key"] = r.key;
  r.result = result.dump();
  r.spec_hash = rotorsweep::sched::Sha256::hex(r.spec);
  r.engine = rotorsweep::sched::EngineFacts::from_info(
      {{"version", "0.1.0"}, {"git_commit", "0123456789ab"}, {"compiler", "GNU 12.2.0"}});
  r.run_id = run_id;
  r.host = "node" + std::to_string(shard);
  r.started_at = r.ended_at = "2026-01-01T00:00:00.000Z";
  r.wall_s = r.cpu_s = 0.001;
  return r;
}

/// Writes `shards` stores of about `per_shard` results each under `dir`; returns their paths.
/// As `run --shard K/N` leaves them (`as_shards`): the shards * per_shard jobs of one study
/// split by shard_of (contiguous key ranges, sizes binomial around per_shard); otherwise
/// stores of unrelated keys (each its own jobs, as stores computed apart and merged later).
std::vector<std::string> make_shards(const std::filesystem::path& dir, int shards,
                                     std::int64_t per_shard, bool engine_sized, bool as_shards) {
  std::vector<std::vector<JobRecord>> parts(static_cast<std::size_t>(shards));
  for (int s = 0; s < shards; ++s) {
    for (std::int64_t i = 0; i < per_shard; ++i) {
      JobRecord r = as_shards ? make_record(0, s * per_shard + i, engine_sized, 0)
                              : make_record(s, i, engine_sized, 0);
      const std::uint32_t part = as_shards ? shard_of(r.key, static_cast<std::uint32_t>(shards))
                                           : static_cast<std::uint32_t>(s);
      r.host = "node" + std::to_string(part);
      parts[part].push_back(std::move(r));
    }
  }
  std::vector<std::string> paths;
  for (int s = 0; s < shards; ++s) {
    const std::string path = (dir / ("shard" + std::to_string(s) + ".sqlite")).string();
    StoreWriter writer(path, false);
    std::int64_t run_id = 0;
    writer.run_sync([&](Store& store) {
      rotorsweep::sched::RunRecord run;
      run.command_line =
          "rotorsweep run bench.json --shard " + std::to_string(s) + "/" + std::to_string(shards);
      run.study = "bench";
      run.host = "node" + std::to_string(s);
      run_id = store.insert_run(run);
    });
    for (JobRecord& r : parts[static_cast<std::size_t>(s)]) {
      r.run_id = run_id;
      writer.submit(std::move(r));
    }
    writer.stop();
    paths.push_back(path);
  }
  return paths;
}

/// Merges `shards` shards of `per_shard` results into a fresh main store per iteration.
void merge_benchmark(benchmark::State& state, bool engine_sized) {
  const int shards = static_cast<int>(state.range(0));
  const std::int64_t per_shard = state.range(1);
  const auto dir = temp_dir();
  const bool as_shards = state.range(2) != 0;
  const std::vector<std::string> paths =
      make_shards(dir, shards, per_shard, engine_sized, as_shards);
  int k = 0;
  double cpu = 0;
  double wall = 0;
  double first_ms = 0;
  double last_ms = 0;
  for (auto _ : state) {
    const std::string main_db = (dir / ("main" + std::to_string(k++) + ".sqlite")).string();
    const double cpu0 = process_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    {
      Store main = Store::open_for_writing(main_db);
      for (std::size_t s = 0; s < paths.size(); ++s) {
        const rotorsweep::sched::MergeReport r = rotorsweep::sched::merge_store(main, paths[s]);
        if (s == 0) first_ms += 1e3 * r.wall_s;
        if (s + 1 == paths.size()) last_ms += 1e3 * r.wall_s;
      }
    }  // closing checkpoints the WAL into the file: part of the cost
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += process_cpu_seconds() - cpu0;
    std::filesystem::remove(main_db);
  }
  std::filesystem::remove_all(dir);
  const double total = static_cast<double>(state.iterations() * shards * per_shard);  // exact
  state.SetItemsProcessed(static_cast<std::int64_t>(total));
  state.counters["results_per_s"] = total / wall;
  state.counters["results_per_cpu_s"] = total / cpu;
  state.counters["first_shard_ms"] = first_ms / static_cast<double>(state.iterations());
  state.counters["last_shard_ms"] = last_ms / static_cast<double>(state.iterations());
}

void BM_MergeTrivial(benchmark::State& state) { merge_benchmark(state, false); }
void BM_MergeEngineSized(benchmark::State& state) { merge_benchmark(state, true); }

// Third argument: 1 = shards of one study as `run --shard K/N` makes them (key ranges), 0 =
// stores of unrelated keys (every store's keys spread over the whole index). 64 shards as
// their size grows, a growing number of shards of one size, and 64 x 4000 both ways.
BENCHMARK(BM_MergeTrivial)
    ->Args({64, 250, 1})
    ->Args({64, 1000, 1})
    ->Args({64, 4000, 1})
    ->Args({64, 4000, 0})
    ->Args({4, 4000, 1})
    ->Args({16, 4000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_MergeEngineSized)
    ->Args({8, 8000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
