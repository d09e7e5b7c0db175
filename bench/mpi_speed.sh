#!/usr/bin/env bash
# MPI throughput (issue 13 goal: 1 writer + 2 compute ranks >= 1.7x a `-j 1` run on this
# 2-core machine): one CPU-bound engine study (a grid of soft-inplane Floquet jobs, about
# 11 ms of CPU each) run REPEATS times each way, interleaved in one session: `run -j 1` into a fresh
# store, then `mpirun -n 3 run --mpi -j 1` (rank 0 plans and writes, ranks 1-2 compute, one
# slot each) into a fresh store. Whole-process wall times; prints each pair, the ratio and
# the load. usage: bench/mpi_speed.sh ROTORSWEEP [POINTS_PER_AXIS] [REPEATS]
set -euo pipefail
RS=${1:?usage: $0 ROTORSWEEP [POINTS_PER_AXIS] [REPEATS]}
N=${2:-12}
REPEATS=${3:-3}
SRC=$(cd "$(dirname "$0")/.." && pwd)
W=$(mktemp -d /tmp/rs-mpi-bench.XXXXXX)
trap 'rm -rf "$W"' EXIT
cp "$SRC/studies/examples/soft_inplane_mu03.job.json" "$W/soft.job.json"
cat >"$W/study.json" <<JSON
{"schema":"rotorsweep.study/1","name":"mpibench",
 "base":{"\$ref":"soft.job.json"},
 "axes":[{"path":"/condition/advance_ratio","range":{"start":0.05,"stop":0.4,"num":$N}},
         {"path":"/aero/apparent_mass","values":[false,true]},
         {"path":"/rotor/lock_number","range":{"start":4,"stop":8,"num":$N}}],
 "outputs":{"lag1_sigma":"/damping/modes/label=lag1/sigma"}}
JSON
cd "$W"
MPIRUN=(mpirun --oversubscribe -n 3)
[ "$(id -u)" -ne 0 ] || MPIRUN+=(--allow-run-as-root)
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
echo "load before: $(uptime)"
for r in $(seq "$REPEATS"); do
  rm -f local.sqlite* mpi.sqlite*
  a=$(wall "$RS" run study.json --db local.sqlite -j 1 --progress none)
  b=$(wall "${MPIRUN[@]}" "$RS" run study.json --mpi -j 1 --db mpi.sqlite --progress none)
  jobs=$(sqlite3 mpi.sqlite "SELECT count(*) FROM jobs WHERE status = 'ok'")
  echo "repetition $r: $jobs jobs: -j 1 $a s, mpirun -n 3 $b s, ratio $(echo "scale=3; $a / $b" | bc)"
done
echo "load after: $(uptime)"
