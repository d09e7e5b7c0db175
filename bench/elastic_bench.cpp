/// Elastic blade benchmarks (issue 10's goals that exist today): the beam finite-element
/// assembly and the rotating coupled modes of a 20-element blade (goal: modes in at most
/// 10 ms), and seed 000's target-frequency sizing. The modal right-hand side and the elastic
/// trim + Floquet goals wait for the modal equations.

#include <benchmark/benchmark.h>

#include "engine/structure/BeamModes.hpp"
#include "engine/structure/TargetFrequencies.hpp"

namespace {

using namespace rotorsweep::structure;

BeamParams seed002_blade(int elements) {
  BeamParams p;  // BeamSection's defaults are seed 002's Table 1
  p.elements = elements;
  return p;
}

/// Mass, Coriolis and stiffness matrices of the 15-dof elements (9 n + 6 dofs less the root's).
void BM_BeamAssembly(benchmark::State& state) {
  const BeamParams p = seed002_blade(int(state.range(0)));
  for (auto _ : state) {
    BeamFiniteElements fe(p);
    benchmark::DoNotOptimize(fe.stiffness().data());
  }
}
BENCHMARK(BM_BeamAssembly)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

/// Assembly and the lowest six coupled modes with shapes (dense generalized eigensolver).
void BM_BeamModes(benchmark::State& state) {
  const BeamParams p = seed002_blade(int(state.range(0)));
  for (auto _ : state) {
    BeamFiniteElements fe(p);
    auto modes = beam_modes(fe, 6);
    benchmark::DoNotOptimize(modes.data());
  }
}
BENCHMARK(BM_BeamModes)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

/// Seed 000's soft-in-plane blade from its target frequencies (five elements).
void BM_TargetFrequencies(benchmark::State& state) {
  for (auto _ : state) {
    BeamParams p = seed002_blade(5);
    meet_target_frequencies(p, {1.125, 0.732, 3.17});
    benchmark::DoNotOptimize(p.properties.sections.data());
  }
}
BENCHMARK(BM_TargetFrequencies)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
