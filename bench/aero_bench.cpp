/// \file aero_bench.cpp
/// Issue-11 performance goals for the section models: at least 2 million section
/// right-hand-side evaluations per second per core (Leishman-Beddoes), and the cost of a
/// whole dynamic-stall section cycle (the section response of a deep-stall loop). One thread.

#include <benchmark/benchmark.h>

#include <numbers>

#include "engine/aero/LeishmanBeddoes.hpp"
#include "engine/aero/SectionResponse.hpp"
#include "engine/aero/Theodorsen.hpp"

namespace {

using namespace rotorsweep;
constexpr double kDeg = std::numbers::pi / 180.0;

/// One Leishman-Beddoes derivative and loads evaluation per iteration, along a deep-stall
/// pitch cycle (alpha = 10.3 + 8.1 sin, states near the loop's).
void BM_LeishmanBeddoesRhs(benchmark::State& state) {
  const aero::LeishmanBeddoes lb(aero::naca0012_leishman_beddoes(0.3));
  aero::SectionMotionSpec motion;
  motion.reduced_frequency = 0.075;
  motion.alpha0 = 10.3 * kDeg;
  motion.alpha1 = 8.1 * kDeg;
  double x[8], xd[8];
  lb.steady_state(12.0 * kDeg, x);
  double s = 0.0, sink = 0.0;
  for (auto _ : state) {
    const aero::SectionMotion m = motion.at(s);
    lb.derivative(m, x, 1, xd);
    sink += xd[4];
    s += 0.01;
    benchmark::DoNotOptimize(sink);
  }
  state.counters["rhs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LeishmanBeddoesRhs);

/// The deep-stall loop of REFERENCE section 5: 4 cycles, 360 samples of the last.
void BM_LeishmanBeddoesDeepStallLoop(benchmark::State& state) {
  const aero::LeishmanBeddoes lb(aero::naca0012_leishman_beddoes(0.3));
  aero::SectionMotionSpec motion;
  motion.reduced_frequency = 0.075;
  motion.alpha0 = 10.3 * kDeg;
  motion.alpha1 = 8.1 * kDeg;
  motion.cycles = 4;
  long rhs = 0;
  for (auto _ : state) {
    const aero::SectionResponse r = aero::section_response(lb, motion);
    rhs = r.rhs_evaluations;
    benchmark::DoNotOptimize(r.cn_max);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_LeishmanBeddoesDeepStallLoop)->Unit(benchmark::kMillisecond);

void BM_Theodorsen(benchmark::State& state) {
  double k = 0.01;
  for (auto _ : state) {
    benchmark::DoNotOptimize(aero::theodorsen(k));
    k = k < 2.0 ? k + 1e-3 : 0.01;
  }
}
BENCHMARK(BM_Theodorsen);

}  // namespace

BENCHMARK_MAIN();
