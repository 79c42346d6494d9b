#!/usr/bin/env bash
# ctest `ci/sweep_slurm` (issue 22): a real single-node Slurm cluster (Debian's
# slurm-wlm and munge; ci/bootstrap.sh installs them) started by this test in a
# temporary folder: munged with a fresh key, slurmctld and slurmd on localhost with the
# node's CPUs and memory from `slurmd -C`. A 4-run sweep of a fast scenario emitted
# with `vireloc sweep --emit-jobs` is submitted with `sbatch --wait`, collected, and
# compared with the local `vireloc sweep` of the same combinations (sweep.csv and
# sweep.html byte for byte, each run's outputs timing aside). Then a second array of
# 2 runs has task 0 cancelled mid-run with scancel: --collect lists it as missing and
# merges only task 1. The daemons are stopped and the folder removed on every exit.
#
# Exit 77 (ctest: skipped, never passed) with the reason when Slurm cannot start here:
# a missing program, munged or a daemon that does not come up, the node not idle.
#
#   tests/ci/sweep_slurm_test.sh VIRELOC_CLI SOURCE_DIR WORK_DIR
set -euo pipefail

[ "$#" -eq 3 ] || { echo "usage: $0 VIRELOC_CLI SOURCE_DIR WORK_DIR" >&2; exit 2; }
cli="$1"
source_dir="$2"
work="$3"
fail() { echo "sweep_slurm: FAIL: $*" >&2; exit 1; }
skip() { echo "sweep_slurm: SKIPPED: Slurm cannot run here: $*" >&2; exit 77; }
step() { echo "sweep_slurm: [${SECONDS} s] $*"; }
# shellcheck source=tests/ci/sweep_test_common.sh
source "$source_dir/tests/ci/sweep_test_common.sh"

for program in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$program" > /dev/null ||
    PATH="$PATH:/usr/sbin:/sbin" command -v "$program" > /dev/null ||
    skip "$program is not installed (ci/bootstrap.sh installs slurm-wlm and munge)"
done
export PATH="$PATH:/usr/sbin:/sbin"
[ "$(id -u)" -eq 0 ] || skip "the throwaway cluster runs its daemons as root; this is uid $(id -u)"

rm -rf "$work"
mkdir -p "$work"
# The cluster's files in a short path of its own: munge's socket path has a length limit.
cluster=$(mktemp -d /tmp/vireloc-slurm.XXXXXX)
chmod 700 "$cluster"
mkdir -p "$cluster"/{munge,state,spool,log}
stop_cluster() {
  local pidfile
  for pidfile in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$cluster/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2> /dev/null || true
  done
  sleep 1
  for pidfile in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$cluster/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill -KILL "$(cat "$pidfile")" 2> /dev/null || true
  done
  rm -rf "$cluster"
}
trap stop_cluster EXIT
log_tails() { tail -n 15 "$cluster"/log/*.log "$cluster"/munge/*.log 2> /dev/null || true; }

step "munged with a fresh key"
mungekey --create --keyfile="$cluster/munge/munge.key" 2> "$cluster/munge/mungekey.log" ||
  skip "mungekey could not create a key: $(cat "$cluster/munge/mungekey.log")"
chmod 600 "$cluster/munge/munge.key"
socket="$cluster/munge/munge.socket"
munged --force --socket="$socket" --key-file="$cluster/munge/munge.key" \
  --pid-file="$cluster/munge/munged.pid" --log-file="$cluster/munge/munged.log" \
  --seed-file="$cluster/munge/munged.seed" > "$cluster/munge/start.log" 2>&1 ||
  skip "munged did not start: $(cat "$cluster/munge/start.log") $(log_tails)"
printf 'ok' | munge --socket="$socket" | unmunge --socket="$socket" > /dev/null 2>&1 ||
  skip "munge cannot encode and decode a credential: $(log_tails)"

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
node=$(slurmd -C | head -n 1)  # "NodeName=vm CPUs=2 ... RealMemory=24105"
node_name=$(echo "$node" | sed -n 's/^NodeName=\([^ ]*\).*/\1/p')
real_memory=$(echo "$node" | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
[ -n "$node_name" ] && [ -n "$real_memory" ] || skip "slurmd -C printed no node line: $node"
cpus=$(echo "$node" | sed -n 's/.* CPUs=\([0-9]*\).*/\1/p')
# A little below what slurmd measures, or the node drains as "Low RealMemory".
node_line=$(echo "$node" | sed "s/RealMemory=[0-9]*/RealMemory=$((real_memory * 9 / 10))/")
export SLURM_CONF="$cluster/slurm.conf"
cat > "$SLURM_CONF" <<CONF
# A throwaway single-node cluster for ctest ci/sweep_slurm; root runs both daemons.
ClusterName=vireloc-test
SlurmctldHost=$node_name(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/log/slurmctld.log
SlurmdLogFile=$cluster/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=5
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node_name Default=YES MaxTime=INFINITE State=UP
CONF

step "slurmctld and slurmd ($node_line)"
slurmctld -f "$SLURM_CONF" > "$cluster/log/slurmctld.start" 2>&1 ||
  skip "slurmctld did not start: $(cat "$cluster/log/slurmctld.start") $(log_tails)"
slurmd -f "$SLURM_CONF" > "$cluster/log/slurmd.start" 2>&1 ||
  skip "slurmd did not start: $(cat "$cluster/log/slurmd.start") $(log_tails)"
state=""
for i in $(seq 60); do
  state=$(sinfo -h -n "$node_name" -o %t 2> /dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 1
done
[ "$state" = "idle" ] || skip "the node did not become idle within 60 s (state '$state'): $(log_tails)"

step "local sweep: ${sweep_args[*]}"
local_sweep "$work/local"

# One CPU per run, so the node's two run side by side.
emit() {  # DIR [sweep args]
  local dir="$1"; shift
  "$cli" sweep "$@" --out "$dir" --emit-jobs --cpus-per-run 1 --mem-per-run 1G --time-limit 10:00 \
    > "$work/emit.log" 2>&1 || fail "--emit-jobs exited $?: $(cat "$work/emit.log")"
  grep -q "^#SBATCH --array=0-$(($(wc -l < "$dir/jobs.txt") - 1))%16$" "$dir/sweep.sbatch" ||
    fail "$dir/sweep.sbatch: no array of one task per line of jobs.txt"
}

step "sbatch --wait of the emitted 4-run sweep"
emit "$work/slurm" "${sweep_args[@]}"
started=$SECONDS
sbatch --wait "$work/slurm/sweep.sbatch" > "$work/sbatch.log" 2>&1 ||
  fail "sbatch --wait exited $?: $(cat "$work/sbatch.log") $(tail -n 5 "$work"/slurm/slurm/*.log) $(log_tails)"
step "the array took $((SECONDS - started)) s: $(cat "$work/sbatch.log")"
ls "$work/slurm/slurm/"*_3.log > /dev/null 2>&1 || fail "no per-task Slurm log of task 3 in $work/slurm/slurm"
expect_collect 0 "$work/slurm" "4 of 4 runs collected, 0 failed, 0 missing"
python3 "$source_dir/tests/ci/compare_sweeps.py" "$work/local" "$work/slurm" || fail "the Slurm sweep differs from the local one"

step "a 2-run array with task 0 cancelled mid-run"
emit "$work/cancelled" "$scenario" --vary seed=5 --vary relocalization.offset_m=0.4,0.6 --set relocalization.attempts=2
job=$(sbatch --parsable "$work/cancelled/sweep.sbatch") || fail "sbatch: $job"
wait_for_log "$work/cancelled/$(run_folder 0)/run.log"
scancel "${job}_0" || fail "scancel ${job}_0 exited $?"
for i in $(seq 120); do
  [ -z "$(squeue -h -j "$job" 2> /dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h -j "$job")" ] || fail "job $job still queued or running after 120 s: $(squeue -j "$job")"
[ ! -e "$work/cancelled/$(run_folder 0)/exit_code" ] ||
  fail "the cancelled task recorded exit code $(cat "$work/cancelled/$(run_folder 0)/exit_code")"
expect_collect 2 "$work/cancelled" "1 of 2 runs collected, 0 failed, 1 missing"
grep -q "missing $(run_folder 0) (jobs.txt line 1, exit code none)" "$work/collect.log" ||
  fail "the cancelled run is not listed as missing: $(cat "$work/collect.log")"
! grep -q "^$(run_folder 0)," "$work/cancelled/sweep.csv" || fail "the cancelled run is in sweep.csv"
python3 "$source_dir/tests/ci/compare_sweeps.py" "$work/local" "$work/cancelled" "$(run_folder 1)" ||
  fail "the task that finished differs from the local sweep's run"
step "passed"
