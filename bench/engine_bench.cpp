/// \file engine_bench.cpp
/// Issue-2 performance goals: a rigid flap-lag-torsion blade at mu = 0.3, wind-tunnel trim +
/// Floquet damping job, and a hover damping job, on one core (one OpenMP thread).

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/jobs/RunJob.hpp"

namespace {

nlohmann::json load(const std::string& name) {
  std::ifstream in(std::string(ROTORSWEEP_SOURCE_DIR) + "/studies/examples/" + name);
  return nlohmann::json::parse(in);
}

void run(benchmark::State& state, const nlohmann::json& spec) {
  rotorsweep::jobs::RunOptions opt;
  opt.omp_threads = 1;
  rotorsweep::jobs::validate_job(spec);  // parse the schema once, outside the timing
  long rhs = 0;
  for (auto _ : state) {
    const auto result = rotorsweep::jobs::run_job(spec, opt);
    if (result.at("status") != "ok") {
      state.SkipWithError(result.value("error", "job failed").c_str());
      break;
    }
    rhs = result.at("summary").at("rhs_evaluations").get<long>();
    benchmark::DoNotOptimize(result);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}

void BM_SoftInplaneTrimFloquet(benchmark::State& state) {
  run(state, load("soft_inplane_mu03.job.json"));
}
BENCHMARK(BM_SoftInplaneTrimFloquet)->Unit(benchmark::kMillisecond);

/// The same job by Newton shooting on CVODE integrations (numerics.periodic_method), the
/// reference method of the harmonic-balance tests.
void BM_SoftInplaneTrimFloquetShooting(benchmark::State& state) {
  auto spec = load("soft_inplane_mu03.job.json");
  spec["numerics"]["periodic_method"] = "shooting";
  run(state, spec);
}
BENCHMARK(BM_SoftInplaneTrimFloquetShooting)->Unit(benchmark::kMillisecond);

/// Harmonic balance with other oversampling factors (accuracy vs cost: balance_test.cpp).
void BM_SoftInplaneTrimFloquetOversampling(benchmark::State& state) {
  auto spec = load("soft_inplane_mu03.job.json");
  spec["numerics"]["balance_oversampling"] = state.range(0);
  run(state, spec);
}
BENCHMARK(BM_SoftInplaneTrimFloquetOversampling)
    ->Arg(1)
    ->Arg(3)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond);

/// Shooting at looser integration tolerances.
void BM_SoftInplaneTrimFloquetRtol(benchmark::State& state) {
  auto spec = load("soft_inplane_mu03.job.json");
  spec["numerics"]["periodic_method"] = "shooting";
  spec["numerics"]["rtol"] = std::pow(10.0, -static_cast<double>(state.range(0)));
  spec["numerics"]["atol"] = std::pow(10.0, -static_cast<double>(state.range(0)) - 2);
  spec["numerics"]["periodic_tolerance"] = std::pow(10.0, -static_cast<double>(state.range(0)) + 1);
  spec["trim"]["tolerance"] = std::pow(10.0, -static_cast<double>(state.range(0)) + 1);
  run(state, spec);
}
BENCHMARK(BM_SoftInplaneTrimFloquetRtol)->Arg(6)->Arg(7)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_SoftInplaneTrimOnly(benchmark::State& state) {
  auto spec = load("soft_inplane_mu03.job.json");
  spec["analysis"] = "trim";
  run(state, spec);
}
BENCHMARK(BM_SoftInplaneTrimOnly)->Unit(benchmark::kMillisecond);

void BM_HoverFlapLagTorsionDamping(benchmark::State& state) {
  auto spec = load("soft_inplane_mu03.job.json");
  spec["condition"]["advance_ratio"] = 0.0;
  run(state, spec);
}
BENCHMARK(BM_HoverFlapLagTorsionDamping)->Unit(benchmark::kMillisecond);

void BM_HoverFlapDamping(benchmark::State& state) {
  run(state, load("hover_flap_damping.job.json"));
}
BENCHMARK(BM_HoverFlapDamping)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
