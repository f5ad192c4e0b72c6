#!/usr/bin/env bash
# The Slurm test (ctest label `slurm`): on a private single-node cluster brought up from Debian's
# packages by tools/slurm-cluster, experiments/quick.json as an 8-task array must give the
# dataset of a local run byte for byte; an array cancelled mid-way (scancel) and submitted again
# must lose nothing and compute only what was missing. The daemons it started are stopped by
# their pids whatever happens. If Slurm cannot be brought up the test fails and says why.
#
#   tests/slurm/slurm_test.sh SOURCE_DIR VAUP_BINARY
set -euo pipefail
src=$(cd "$1" && pwd)
vaup=$(realpath "$2")
config="$src/experiments/quick.json"
tasks=8
work=$(mktemp -d /tmp/vaup-slurm-test.XXXXXX)
chmod 755 "$work"  # munged's socket lives below it
cluster="$work/cluster"
started=0

log() { echo "slurm test: $*"; }
show_logs() {
  for f in "$cluster"/log/*.log "$work"/*/units/slurm/logs/*.out; do
    [ -f "$f" ] || continue
    echo "--- $f (last lines)"
    tail -n 15 "$f"
  done
}
fail() {
  echo "slurm test: FAILED: $*" >&2
  show_logs >&2
  exit 1
}
cleanup() {
  local rc=$?
  [ "$started" -eq 1 ] && "$src/tools/slurm-cluster" stop "$cluster" || true
  if [ "$rc" -eq 0 ]; then rm -rf "$work"; else echo "slurm test: files kept in $work" >&2; fi
}
trap cleanup EXIT
trap 'exit 143' TERM INT  # a timeout or Ctrl-C still stops the daemons (through cleanup)
trap 'fail "line $LINENO: \"$BASH_COMMAND\" failed"' ERR

[ "$(id -u)" -eq 0 ] || fail "must run as root: slurmd runs the jobs and is started by hand here"
if ! command -v sbatch >/dev/null || [ ! -x /usr/sbin/slurmctld ] || [ ! -x /usr/sbin/slurmd ] ||
  [ ! -x /usr/sbin/munged ]; then
  log "installing the Slurm packages (make slurm-deps)"
  make -s -C "$src" slurm-deps </dev/null || fail "could not install the Slurm packages"
fi
started=1
"$src/tools/slurm-cluster" start "$cluster" </dev/null ||
  fail "Slurm could not be started on this machine (see the message above); the test needs it"
eval "$("$src/tools/slurm-cluster" env "$cluster")"
cd "$work"

# The dataset files that must be identical; provenance.json also, but for the two fields that
# time the compute (they sum the units' wall times).
same_dataset() {  # DIR_A DIR_B
  local f
  for f in counts.json counts.csv performance.json performance.csv curves.csv ablation.json; do
    [ -s "$1/$f" ] || fail "$1/$f is missing"
    cmp "$1/$f" "$2/$f" || fail "$2/$f differs from the local run's $1/$f"
  done
  cmp <(grep -Ev '"(compute_seconds|last_finished)"' "$1/provenance.json") \
    <(grep -Ev '"(compute_seconds|last_finished)"' "$2/provenance.json") ||
    fail "$2/provenance.json differs from the local run's beyond its timings"
}
to_run() {  # STORE: how many items of the plan are not stored yet
  "$vaup" plan --config "$config" --results "$1" | tail -n 1 | sed -n 's/.* stored, \([0-9]*\) to run.*/\1/p'
}

ms() { echo $(($(date +%s%N) / 1000000)); }
t0=$(ms)
"$vaup" run --config "$config" --results local/units --data local/data --quiet
t1=$(ms)
log "local run: $((t1 - t0)) ms"

# 1. The whole suite as an 8-task array, then the dependent dataset job.
timeout 300 "$vaup" slurm submit --config "$config" --tasks "$tasks" --store array/units \
  --data array/data --wait </dev/null || fail "the array or its dataset job failed"
t2=$(ms)
log "8-task array + dataset job: $((t2 - t1)) ms"
n=$({ grep -l "^shard [0-9]*/$tasks: " array/units/slurm/logs/*.out || true; } | wc -l)
[ "$n" -eq "$tasks" ] || fail "$n of $tasks array tasks reported their shard"
same_dataset local/data array/data
log "the array's dataset equals the local run's byte for byte"

# 2. An array cancelled mid-way, one task at a time: whatever finished stays, and a resubmission
# computes only what is missing.
out=$("$vaup" slurm submit --config "$config" --tasks "$tasks" --max-running 1 --store kill/units \
  --data kill/data </dev/null) || fail "submitting the array to cancel failed: $out"
echo "$out"
job=$(echo "$out" | sed -n 's/^submitted array job \([0-9]*\) .*/\1/p')
[ -n "$job" ] || fail "no array job id in the submit output"
total=$(to_run kill/units)
deadline=$((SECONDS + 60))
while :; do  # until the first task has stored units (at most 60 s)
  left=$(to_run kill/units)
  [ "$left" -lt "$total" ] && break
  [ "$SECONDS" -lt "$deadline" ] || fail "no unit stored within 60 s of submitting"
  sleep 0.1
done
sleep 0.3  # a task is running: it is killed while it runs, the ones after it never start
scancel "$job"
deadline=$((SECONDS + 30))
while [ -n "$(squeue -h -o %i 2>/dev/null)" ]; do  # the array and its dependent job gone
  [ "$SECONDS" -lt "$deadline" ] || fail "jobs still queued 30 s after scancel: $(squeue -h)"
  sleep 0.1
done
left=$(to_run kill/units)
killed=$({ grep -l "CANCELLED\|interrupted" kill/units/slurm/logs/*-"${job}"_*.out 2>/dev/null || true; } | wc -l)
log "cancelled array job $job: $((total - left)) of $total items stored, $left missing;" \
  "$killed task(s) stopped while running"
[ "$left" -gt 0 ] || fail "the array finished before it was cancelled: nothing to resubmit"
[ ! -e kill/data/counts.json ] || fail "a cancelled array must not write the dataset"
# With items missing, status exits 1 (0 only when nothing is left to run).
status_rc=0
"$vaup" status --config "$config" --results kill/units >"$work/status.txt" || status_rc=$?
[ "$status_rc" -eq 1 ] || fail "vaup status exited $status_rc with $left items missing, not 1"
tail -n 4 "$work/status.txt"
(cd kill/units && find . -name '*.json' ! -path './slurm/*' -print0 | xargs -0 md5sum) >"$work/before.md5"
timeout 300 "$vaup" slurm submit --config "$config" --tasks "$tasks" --store kill/units \
  --data kill/data --wait </dev/null | tee "$work/resubmit.txt" ||
  fail "the resubmitted array or its dataset job failed"
(cd kill/units && md5sum --quiet -c "$work/before.md5") ||
  fail "files stored before the cancel were changed by the resubmission"
job2=$(sed -n 's/^submitted array job \([0-9]*\) .*/\1/p' "$work/resubmit.txt")
[ -n "$job2" ] || fail "no array job id in the resubmission's output"
# Each task's last line: "shard K/N: U units (C cached, X computed, T trials), S ablation seeds
# (Y computed) in ... s".
computed=$(cat kill/units/slurm/logs/*-"${job2}"_*.out |
  sed -n 's/^shard [0-9]*\/[0-9]*: [0-9]* units ([0-9]* cached, \([0-9]*\) computed, [0-9]* trials), [0-9]* ablation seeds (\([0-9]*\) computed).*/\1 \2/p' |
  awk '{ s += $1 + $2 } END { print s + 0 }')
log "the resubmission computed $computed items; $left were missing after the cancel"
[ "$computed" -eq "$left" ] || fail "the resubmission computed $computed items, not the $left missing"
same_dataset local/data kill/data
log "after cancel and resubmit the dataset equals the local run's byte for byte"
log "passed"
