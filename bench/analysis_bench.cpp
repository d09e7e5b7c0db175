/// \file analysis_bench.cpp
/// Cost of the numerical kernels on a synthetic 6-state rigid blade (flap, lag, torsion with
/// periodic coefficients; tests/analysis/TestSystems.hpp): one period of CVODE, the monodromy
/// (6 variational columns, 1 and 2 threads), periodic shooting and Floquet. The rhs is cheap,
/// so these times are the numerical overhead a real rotor model adds its rhs cost to.

#include <benchmark/benchmark.h>

#include "engine/analysis/Floquet.hpp"
#include "engine/analysis/Monodromy.hpp"
#include "engine/analysis/PeriodicSolver.hpp"
#include "tests/analysis/ParametricTestSystems.hpp"
#include "tests/analysis/TestSystems.hpp"

namespace {

using rotorsweep::testing::kTwoPi;
using rotorsweep::testing::RigidBlade6;

Eigen::VectorXd orbit_start() {
  Eigen::VectorXd x0(6);
  x0 << 0.05, 0.01, -0.004, 0.001, 0.002, -0.003;
  return x0;
}

void BM_CvodeOnePeriod(benchmark::State& state) {
  RigidBlade6 sys(0.35);
  rotorsweep::CvodeIntegrator integ(sys);
  const Eigen::VectorXd x0 = orbit_start();
  Eigen::VectorXd x1(6);
  for (auto _ : state) {
    integ.integrate(0.0, x0, kTwoPi, x1);
    benchmark::DoNotOptimize(x1.data());
  }
  state.counters["rhs_per_call"] =
      static_cast<double>(integ.rhs_evaluations()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CvodeOnePeriod)->Unit(benchmark::kMicrosecond);

void BM_Monodromy(benchmark::State& state) {
  RigidBlade6 sys(0.35);
  const Eigen::VectorXd x0 = orbit_start();
  long rhs = 0;
  for (auto _ : state) {
    const auto m =
        rotorsweep::compute_monodromy(sys, x0, kTwoPi, {}, 1e-5, static_cast<int>(state.range(0)));
    rhs = m.summary.rhs_evaluations;
    benchmark::DoNotOptimize(m.matrix.data());
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_Monodromy)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PeriodicAndFloquet(benchmark::State& state) {
  RigidBlade6 sys(0.35);
  rotorsweep::testing::AsParametric ps(sys);
  rotorsweep::PeriodicSolverOptions opt;
  opt.method = rotorsweep::PeriodicMethod::kShooting;
  long rhs = 0;
  for (auto _ : state) {
    const auto sol =
        rotorsweep::solve_periodic_orbit(ps, Eigen::VectorXd::Zero(6), Eigen::VectorXd(0), opt);
    const auto r = rotorsweep::floquet(sys, sol.x0);
    rhs = sol.summary.rhs_evaluations + r.summary.rhs_evaluations;
    benchmark::DoNotOptimize(r.modes.data());
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_PeriodicAndFloquet)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
