#!/usr/bin/env bash
# Runs every benchmark program of the build tree ($1, default build) on one core each.
# `scripts/bench.sh build cached [N]`: whole-process timing of the all-cached 10,000-point
# engine re-run (issue 8 target: 0.3 s on an idle machine), N times (default 10) after one
# untimed run that fills the store.
set -euo pipefail
build=${1:-build}
if [ "${2:-}" = cached ]; then
  exe="$build/app/rotorsweep"
  src=$(cd "$(dirname "$0")/.." && pwd)
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  cat > "$dir/study.json" <<JSON
{"schema":"rotorsweep.study/1","name":"cachedengine10k",
 "base":{"\$ref":"$src/studies/examples/hover_flap_damping.job.json"},
 "axes":[{"path":"/rotor/lock_number","range":{"start":1,"stop":12.88,"num":100}},
         {"path":"/rotor/blade/flap_frequency_per_rev","range":{"start":1,"stop":1.198,"num":100}}],
 "outputs":{"flap_sigma":"/damping/modes/label=flap1/sigma"}}
JSON
  "$exe" run "$dir/study.json" --db "$dir/s.sqlite" --progress none > /dev/null
  for _ in $(seq "${3:-10}"); do
    /usr/bin/time -f "%e s wall, %U s user, %S s system" \
      "$exe" run "$dir/study.json" --db "$dir/s.sqlite" --progress none > /dev/null
  done
  exit 0
fi
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  OMP_NUM_THREADS=1 "$b" --benchmark_min_time=0.2
done
