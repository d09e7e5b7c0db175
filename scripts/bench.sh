#!/usr/bin/env bash
# Runs every benchmark program of the build tree ($1, default build) on one core each.
set -euo pipefail
build=${1:-build}
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  OMP_NUM_THREADS=1 "$b" --benchmark_min_time=0.2
done
