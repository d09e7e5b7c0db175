/// \file periodic_solver_bench.cpp
/// Cost of the harmonic balance (engine/analysis/PeriodicSolver.hpp) against the number of
/// states n, dense LU against Newton-Krylov: a chain of n / 2 coupled damped oscillators with
/// 1/rev and 2/rev parametric stiffness, a cubic spring and two parameters fixed by mean
/// constraints (tests/analysis/ParametricTestSystems.hpp, OscillatorChain), H = 16 harmonics
/// (P = 33), oversampling 3. Counters: unknowns P n + m, rhs evaluations, Newton iterations and
/// the peak resident memory of the run (VmHWM of /proc/self/status, reset through
/// /proc/self/clear_refs before each benchmark), MB. After the runs the fitted exponent b of
/// CPU time ~ n^b (least squares on log t vs log n) is printed per linear solver.

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "engine/analysis/PeriodicSolver.hpp"
#include "tests/analysis/ParametricTestSystems.hpp"

namespace {

using rotorsweep::BalanceLinearSolver;

/// Resets the peak resident set size of this process (Linux >= 4.0).
void reset_peak_memory() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
}

/// VmHWM of this process, MB (0 if unavailable).
double peak_memory_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

void run_balance(benchmark::State& state, BalanceLinearSolver ls) {
  const int n = static_cast<int>(state.range(0));
  rotorsweep::testing::OscillatorChain sys(n / 2);
  rotorsweep::PeriodicSolverOptions opt;
  opt.harmonics = 16;
  opt.linear_solver = ls;
  reset_peak_memory();
  long rhs = 0;
  int iterations = 0;
  bool converged = true;
  for (auto _ : state) {
    const auto orbit = rotorsweep::solve_periodic_orbit(sys, Eigen::VectorXd::Zero(n),
                                                        Eigen::VectorXd::Zero(2), opt);
    rhs = orbit.summary.rhs_evaluations;
    iterations = orbit.summary.iterations;
    converged = converged && orbit.converged;
    benchmark::DoNotOptimize(orbit.x0.data());
  }
  if (!converged) state.SkipWithError("the balance did not converge");
  state.counters["n"] = n;
  state.counters["unknowns"] = 33.0 * n + 2;
  state.counters["rhs"] = static_cast<double>(rhs);
  state.counters["newton"] = iterations;
  state.counters["peak_MB"] = peak_memory_mb();
}

void BM_BalanceDense(benchmark::State& state) { run_balance(state, BalanceLinearSolver::kDense); }
void BM_BalanceKrylov(benchmark::State& state) { run_balance(state, BalanceLinearSolver::kKrylov); }
BENCHMARK(BM_BalanceDense)->Arg(10)->Arg(20)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BalanceKrylov)->Arg(10)->Arg(20)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);

/// The console output, then per benchmark family the least-squares exponent of CPU time
/// against n.
class ExponentReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
      const auto it = r.counters.find("n");
      if (it == r.counters.end()) continue;
      const std::string name = r.benchmark_name();
      points_[name.substr(0, name.find('/'))].push_back(
          {std::log(it->second.value), std::log(r.GetAdjustedCPUTime())});
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [family, pts] : points_) {
      if (pts.size() < 2) continue;
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (const auto& [x, y] : pts) {
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
      }
      const double k = static_cast<double>(pts.size());
      const double b = (k * sxy - sx * sy) / (k * sxx - sx * sx);
      std::cout << family << ": CPU time ~ n^" << b << " (least squares over " << pts.size()
                << " sizes)\n";
    }
  }

 private:
  std::map<std::string, std::vector<std::pair<double, double>>> points_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  ExponentReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
