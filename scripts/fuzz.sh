#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang in their own build folder and runs each on
# its committed seed corpus (fuzz/corpus/<target>) for a set time.
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS_PER_TARGET] [TARGET...]
# Defaults: build-fuzz, 600 s (FUZZ_SECONDS), every target, one after another (FUZZ_PARALLEL=1:
# all at once). New inputs the fuzzer finds go to
# BUILD_DIR/corpus/<target> (the committed corpus is only read); a finding stops its target
# with the crashing input in BUILD_DIR/findings/<target>/ and exit 1.
# FUZZ_BUILD_TYPE=smoke (the ctest fuzz_smoke) compiles at -O0 with line tables only: half
# the compile time of RelWithDebInfo (the default, for the long runs of make fuzz), the same
# sanitizers and coverage; fewer executions a second, which a run of seconds does not miss.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${1:-build-fuzz}"
SECONDS_EACH="${2:-${FUZZ_SECONDS:-600}}"
shift $(( $# > 2 ? 2 : $# )) || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(fuzz_job fuzz_study fuzz_selector fuzz_canonical_json fuzz_c81)
JOBS="${FUZZ_BUILD_JOBS:-2}"

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (scripts/install-deps.sh installs it)" >&2
  exit 2
fi
BUILD_TYPE=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
if [ "${FUZZ_BUILD_TYPE:-}" = smoke ]; then
  BUILD_TYPE=(-DCMAKE_BUILD_TYPE=FuzzSmoke "-DCMAKE_CXX_FLAGS_FUZZSMOKE=-O0 -gline-tables-only")
fi
cmake -S "$ROOT" -B "$BUILD" "${BUILD_TYPE[@]}" -DCMAKE_CXX_COMPILER=clang++ \
  -DROTORSWEEP_FUZZ=ON -DROTORSWEEP_TESTS=OFF -DROTORSWEEP_BENCH=OFF -DROTORSWEEP_MPI=OFF \
  > /dev/null
cmake --build "$BUILD" --target "${TARGETS[@]}" -j "$JOBS"

# One target on its corpus; 0 if it ran its time without a finding.
run_target() {
  local t="$1" name="${1#fuzz_}"
  local seeds="$ROOT/fuzz/corpus/$name" found="$BUILD/corpus/$name" findings="$BUILD/findings/$1"
  mkdir -p "$found" "$findings"
  echo "fuzz: $t for ${SECONDS_EACH} s on $seeds"
  # detect_leaks=0: the targets' static state (valijson schema caches) is not a finding.
  if ! ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$BUILD/fuzz/$t" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" "$found" "$seeds" \
      > "$BUILD/$t.log" 2>&1; then
    echo "fuzz: $t FOUND a failure: $(ls "$findings" | head -3) (log: $BUILD/$t.log)" >&2
    tail -40 "$BUILD/$t.log" >&2
    return 1
  fi
  echo "fuzz: $t: $(grep -E "^stat::number_of_executed_units|^stat::new_units_added|^stat::peak_rss_mb" \
    "$BUILD/$t.log" | tr '\n' ' ')$(grep -oE "cov: [0-9]+ ft: [0-9]+" "$BUILD/$t.log" | tail -1)"
}

# FUZZ_PARALLEL=1 runs the targets at the same time (one process each), else one after another.
status=0
if [ "${FUZZ_PARALLEL:-0}" = 1 ]; then
  pids=()
  for t in "${TARGETS[@]}"; do
    run_target "$t" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
else
  for t in "${TARGETS[@]}"; do run_target "$t" || status=1; done
fi
exit $status
