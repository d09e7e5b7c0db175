/// \file components_bench.cpp
/// Issue-7 performance goals: a periodic rotor system of about 100 states (four simulated
/// rigid flap-lag-torsion blades, each with the one-state verification section model at 19
/// stations: 4 (6 + 19) = 100 states) trims by harmonic balance in at most 0.5 s with at
/// most 100 MB, and its Floquet analysis takes at most 1 s. One thread. Peak resident memory
/// (VmHWM) is reported per benchmark: run one benchmark per process (--benchmark_filter) to
/// read it for that benchmark alone.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/analysis/Floquet.hpp"
#include "engine/analysis/PeriodicSolver.hpp"
#include "engine/analysis/SampledMonodromy.hpp"
#include "engine/core/Units.hpp"
#include "engine/jobs/JobSpec.hpp"
#include "engine/rotor/RotorTrim.hpp"
#include "engine/rotor/TrimSystem.hpp"

namespace {

using namespace rotorsweep;

/// Peak resident set size of this process, MB (Linux /proc).
double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0.0;
      in >> kb;
      return kb / 1024.0;
    }
  }
  return 0.0;
}

/// The seed-000 soft-in-plane rotor at mu = 0.3 with every blade simulated and the lagged
/// angle of attack (tau = 0.3 rad) at 19 stations; `inflow_state` adds the lagged momentum
/// inflow (one more state, shared by the blades).
std::shared_ptr<const rotor::RotorModel> hundred_state_model(bool inflow_state) {
  std::ifstream in(std::string(ROTORSWEEP_SOURCE_DIR) +
                   "/studies/examples/soft_inplane_mu03.job.json");
  nlohmann::json job = nlohmann::json::parse(in);
  job["aero"]["stations"] = 19;
  // Root cutout above mu: U_T > 0 over the lifting span. The quasi-steady angle of attack
  // jumps by pi where U_T changes sign (the loads do not: c_l vanishes at 90 deg), and a
  // state that lags a discontinuous target is not the smooth periodic system to time.
  job["rotor"]["root_cutout"] = 0.35;
  rotor::RotorConfig c = jobs::rotor_config(jobs::parse_job_spec(job));
  c.simulated_blades = c.blades;
  c.section_lag_tau = 0.3;
  if (inflow_state) c.inflow_lag_tau = 2.0;
  return std::make_shared<const rotor::RotorModel>(c);
}

rotor::TrimProblem wind_tunnel() {
  rotor::TrimProblem p;
  p.wind_tunnel = true;
  p.CT_target = 0.005;
  return p;
}

void BM_HundredStateTrim(benchmark::State& state) {
  const auto model = hundred_state_model(state.range(0) != 0);
  long rhs = 0;
  for (auto _ : state) {
    const auto t = rotor::trim_rotor(*model, wind_tunnel(), {}, rotor::TrimOptions{});
    if (!t.converged || t.method != "harmonic_balance") {
      state.SkipWithError(("trim failed: " + t.summary.message).c_str());
      break;
    }
    rhs = t.summary.rhs_evaluations;
    if (std::getenv("RS_BENCH_VERBOSE")) std::fprintf(stderr, "%s\n", t.summary.message.c_str());
    benchmark::DoNotOptimize(t);
  }
  state.counters["states"] = model->size();
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_HundredStateTrim)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_HundredStateFloquet(benchmark::State& state) {
  const auto model = hundred_state_model(state.range(0) != 0);
  const auto t = rotor::trim_rotor(*model, wind_tunnel(), {}, rotor::TrimOptions{});
  if (!t.converged) {
    state.SkipWithError("trim failed");
    return;
  }
  long rhs = 0;
  for (auto _ : state) {
    rotor::TrimSystem at_trim(model, wind_tunnel(), t.inputs);
    const Eigen::VectorXd p = rotor::pack_parameters(at_trim.unknowns(), t.inputs);
    const auto A = orbit_jacobians(at_trim, p, t.balance_states, 1e-5);
    const SampledMonodromy mono = sampled_monodromy_magnus_adaptive(A, 1e-10);
    const FloquetResult r =
        floquet_from_monodromy(mono.matrix, mono.mean, model->states(), units::kTwoPi);
    rhs = at_trim.rhs_count();
    benchmark::DoNotOptimize(r);
  }
  state.counters["states"] = model->size();
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_HundredStateFloquet)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
