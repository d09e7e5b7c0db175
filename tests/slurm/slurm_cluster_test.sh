#!/usr/bin/env bash
# The Slurm tests of issue 13 on a real one-node cluster (scripts/local-slurm.sh), as ctest
# `slurm_cluster` (label slurm):
#   1. a 4-task array of a real engine study plus its merge job, submitted by
#      `rotorsweep slurm --submit`, completes, and the main store equals a local run of the
#      study job by job (status and physics bytes; a consistency check between the local and
#      the sharded path, which run the same execute_job);
#   2. an array task killed with scancel while it runs: the merge job still runs (afterany),
#      the main store lacks that shard's jobs, a re-submission asks for that task alone, and
#      after it the store equals the local run.
# Where Slurm cannot start (not root, slurm-wlm or munge missing, a daemon that dies) the test
# FAILS with the reason; it never passes without having run. Exclude it with `ctest -LE slurm`.
#
# usage: slurm_cluster_test.sh ROTORSWEEP SOURCE_DIR
set -uo pipefail

RS=${1:?usage: $0 ROTORSWEEP SOURCE_DIR}
SRC=${2:?usage: $0 ROTORSWEEP SOURCE_DIR}
TIMEOUT=${RS_SLURM_TEST_TIMEOUT:-90}  # seconds for one submission to be merged

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

W=$(mktemp -d /tmp/rs-slurm-test.XXXXXX) || fail "no temporary directory"
cleanup() {
  bash "$SRC/scripts/local-slurm.sh" stop "$W/cluster" >/dev/null 2>&1
  rm -rf "$W"
}
trap cleanup EXIT

if ! start_out=$(bash "$SRC/scripts/local-slurm.sh" start "$W/cluster" 2>&1); then
  fail "the local Slurm cluster did not start, so the Slurm tests cannot run:
$start_out"
fi
echo "$start_out"
export SLURM_CONF="$W/cluster/slurm.conf"
command -v sqlite3 >/dev/null || fail "sqlite3 (the command) is missing: bash scripts/install-deps.sh"

# The physics of a store, job by job: key, status and result bytes, in key order.
physics() {
  sqlite3 "$1" "SELECT group_concat(job_key || ' ' || status || ' ' || result, char(10)) FROM
                (SELECT * FROM jobs JOIN results USING(job_key) ORDER BY job_key)"
}

# Job id N of "submitted: array job N, merge job M" (field 1: array, 2: merge).
submitted_id() { sed -n 's/^submitted: array job \([0-9]*\), merge job \([0-9]*\).*/\'"$1"'/p' <<<"$2"; }

# Waits until job $1 (and its array tasks) leaves the queue; fails after TIMEOUT seconds.
wait_gone() {
  local t0=$SECONDS
  while [ -n "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]; do
    [ $((SECONDS - t0)) -lt "$TIMEOUT" ] ||
      fail "job $1 still queued after $TIMEOUT s:
$(squeue -a 2>&1)
$(tail -n 20 "$W/cluster/log/slurmctld.log")"
    sleep 0.2
  done
}

# The final state of job $1 ("COMPLETED 0:0"), from the controller (no accounting here).
job_state() {
  scontrol show job "$1" 2>/dev/null |
    sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p; s/.*[^a-zA-Z]ExitCode=\([0-9:]*\).*/\1/p' | head -n 2 |
    paste -sd ' '
}

# --- 1. a 4-task array of an engine study and its merge job equal the local run -------------
mkdir -p "$W/eng" && cd "$W/eng" || fail "cd"
cp "$SRC/studies/examples/soft_inplane_mu03.job.json" soft.job.json || fail "no example job"
cat >eng.json <<'EOF'
{"schema":"rotorsweep.study/1","name":"eng",
 "base":{"$ref":"soft.job.json"},
 "axes":[{"path":"/condition/advance_ratio","values":[0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4]},
         {"path":"/aero/apparent_mass","values":[false,true]}],
 "outputs":{"lag1_sigma":"/damping/modes/label=lag1/sigma"}}
EOF
"$RS" run eng.json --db local.sqlite -j 1 --progress none >local.out 2>&1 ||
  fail "local run failed: $(cat local.out)"
sub=$("$RS" slurm eng.json --shards 4 --dir "$W/eng/d" --db "$W/eng/main.sqlite" --submit 2>&1) ||
  fail "rotorsweep slurm --submit failed: $sub"
echo "$sub"
grep -q "in 4 of 4 shards" <<<"$sub" || fail "the engine study should fill 4 of 4 shards: $sub"
array=$(submitted_id 1 "$sub")
merge=$(submitted_id 2 "$sub")
[ -n "$array" ] && [ -n "$merge" ] || fail "no job ids in: $sub"
wait_gone "$array"
wait_gone "$merge"
for k in 0 1 2 3; do
  state=$(job_state "${array}_$k")
  [ "$state" = "COMPLETED 0:0" ] || fail "array task $k: '$state'
$(cat "$W/eng/d/logs/shard-$k.out" 2>&1)"
done
state=$(job_state "$merge")
[ "$state" = "COMPLETED 0:0" ] || fail "merge job: '$state'
$(cat "$W/eng/d/logs/merge.out" 2>&1)"
grep -q "merged stores (4)" "$W/eng/d/logs/merge.out" ||
  fail "the merge job did not merge 4 shards: $(cat "$W/eng/d/logs/merge.out")"
local_physics=$(physics local.sqlite)
grep -q '"damping"' <<<"$local_physics" || fail "the local run stored no engine results"
[ "$(physics main.sqlite)" = "$local_physics" ] ||
  fail "the merged store differs from the local run job by job:
$(diff <(physics local.sqlite) <(physics main.sqlite) | head -n 20)"
[ "$(sqlite3 main.sqlite "SELECT count(*) FROM study_eng WHERE status = 'ok'")" = 16 ] ||
  fail "the study view of the merged store lacks ok points"
echo "ok 1: 4-task engine array + merge job on Slurm equal the local run (16 jobs)"

# --- 2. a task killed with scancel is re-run alone on re-submission ---------------------------
mkdir -p "$W/kill" && cd "$W/kill" || fail "cd"
values=$(seq -s, 0 31)
cat >kill.json <<EOF
{"schema":"rotorsweep.study/1","name":"kill",
 "base":{"schema":"rotorsweep.testjob/1","sleep_ms":500},
 "axes":[{"path":"/x","values":[$values]}],
 "outputs":{"value":"/value"}}
EOF
"$RS" run kill.json --db local.sqlite -j 2 --progress none >local.out 2>&1 ||
  fail "local run failed: $(cat local.out)"
slurm=("$RS" slurm kill.json --shards 4 --dir "$W/kill/d" --db "$W/kill/main.sqlite")
sub=$("${slurm[@]}" --submit 2>&1) || fail "rotorsweep slurm --submit failed: $sub"
echo "$sub"
grep -q "in 4 of 4 shards" <<<"$sub" || fail "the sleep study should fill 4 of 4 shards: $sub"
array=$(submitted_id 1 "$sub")
merge=$(submitted_id 2 "$sub")
# Task 2 takes about 2.5 s (5 jobs of 500 ms at -j 1); cancel it while it runs.
t0=$SECONDS
until [ "$(squeue -h -j "${array}_2" -o %T 2>/dev/null)" = RUNNING ]; do
  [ $((SECONDS - t0)) -lt "$TIMEOUT" ] ||
    fail "array task 2 was never seen running (state '$(job_state "${array}_2")')"
  sleep 0.05
done
sleep 0.6  # let it commit a few jobs: the re-run must keep them
scancel "${array}_2" || fail "scancel ${array}_2 failed"
wait_gone "$array"
wait_gone "$merge"
state=$(job_state "${array}_2")
[[ "$state" == CANCELLED* ]] || fail "task 2 should be cancelled, is '$state'"
state=$(job_state "$merge")
[ "$state" = "COMPLETED 0:0" ] || fail "merge job after the cancel: '$state'
$(cat "$W/kill/d/logs/merge.out" 2>&1)"
ok=$(sqlite3 main.sqlite "SELECT count(*) FROM study_kill WHERE status = 'ok'")
[ "$ok" -lt 32 ] || fail "the cancelled task seems to have completed (32 ok after the merge)"
again=$("${slurm[@]}" 2>&1) || fail "re-planning failed: $again"
grep -q "in 1 of 4 shards" <<<"$again" || fail "re-submission should ask for one shard: $again"
grep -q "^#SBATCH --array=2$" "$W/kill/d/kill.array.sbatch" ||
  fail "re-submission should run task 2 alone: $(grep array= "$W/kill/d/kill.array.sbatch")"
sub=$("${slurm[@]}" --submit 2>&1) || fail "re-submission failed: $sub"
echo "$sub"
array=$(submitted_id 1 "$sub")
merge=$(submitted_id 2 "$sub")
wait_gone "$array"
wait_gone "$merge"
[ "$(job_state "${array}_2")" = "COMPLETED 0:0" ] ||
  fail "re-run task 2: '$(job_state "${array}_2")' $(cat "$W/kill/d/logs/shard-2.out")"
tasks=$(scontrol show job "$array" 2>/dev/null | grep -c '^JobId=')
[ "$tasks" = 1 ] || fail "the re-submitted array should have one task, has $tasks"
cached=$(sed -n 's/.*: \([0-9]*\) cached ok.*/\1/p' "$W/kill/d/logs/shard-2.out")
echo "re-run task 2 found $cached of its jobs committed before scancel"
[ "$(job_state "$merge")" = "COMPLETED 0:0" ] || fail "second merge: $(cat "$W/kill/d/logs/merge.out")"
[ "$(physics main.sqlite)" = "$(physics local.sqlite)" ] ||
  fail "after the re-submission the store differs from the local run:
$(diff <(physics local.sqlite) <(physics main.sqlite) | head -n 20)"
echo "ok 2: task 2 cancelled while running, re-submitted alone, store equals the local run"
"${slurm[@]}" | grep -q "nothing to run" || fail "a third planning should find nothing to run"
echo "PASS"
