#!/usr/bin/env bash
# Slurm overhead (issue 13 goal: <= 30 s): a 4-shard array of a 1,000-point study of the
# trivial job kind (rotorsweep.testjob/1, sleep_ms 0), from `rotorsweep slurm --submit` to the
# merge job having left the queue, on the one-node cluster of scripts/local-slurm.sh. A
# whole-process timing, not a test: prints one line per repetition and the median.
#
# usage: slurm_overhead_bench.sh ROTORSWEEP SOURCE_DIR [REPEATS]   (as root)
set -euo pipefail
RS=${1:?usage: $0 ROTORSWEEP SOURCE_DIR [REPEATS]}
SRC=${2:?usage: $0 ROTORSWEEP SOURCE_DIR [REPEATS]}
REPEATS=${3:-3}

W=$(mktemp -d /tmp/rs-slurm-bench.XXXXXX)
trap 'bash "$SRC/scripts/local-slurm.sh" stop "$W/cluster" >/dev/null 2>&1; rm -rf "$W"' EXIT
bash "$SRC/scripts/local-slurm.sh" start "$W/cluster"
export SLURM_CONF="$W/cluster/slurm.conf"

values=$(seq -s, 0 999)
times=()
for r in $(seq "$REPEATS"); do
  d="$W/r$r"
  mkdir -p "$d"
  cat >"$d/ov.json" <<EOF
{"schema":"rotorsweep.study/1","name":"ov",
 "base":{"schema":"rotorsweep.testjob/1","sleep_ms":0},
 "axes":[{"path":"/x","values":[$values]}],
 "outputs":{"value":"/value"}}
EOF
  t0=$(date +%s.%N)
  sub=$("$RS" slurm "$d/ov.json" --shards 4 --dir "$d/slurm" --db "$d/main.sqlite" --submit)
  merge=$(sed -n 's/^submitted: .*merge job \([0-9]*\).*/\1/p' <<<"$sub")
  while [ -n "$(squeue -h -j "$merge" -o %i 2>/dev/null)" ]; do sleep 0.05; done
  t1=$(date +%s.%N)
  ok=$(sqlite3 "$d/main.sqlite" "SELECT count(*) FROM study_ov WHERE status = 'ok'")
  [ "$ok" = 1000 ] || { echo "repetition $r: $ok of 1000 ok" >&2; exit 1; }
  s=$(echo "$t1 - $t0" | bc)
  times+=("$s")
  echo "repetition $r: submit to merged $s s (1000 ok)"
done
printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print "median: " a[int((NR+1)/2)] " s"}'
