# What ci/sweep_parallel and ci/sweep_slurm share (sourced; needs cli, source_dir, work
# and fail): the 4-run sweep of the fastest shipped scenario, cut to 2 attempts so each
# run takes seconds, the local sweep it is compared with, and collect checks.
scenario="$source_dir/scenarios/fast/office_points_fast.yaml"
sweep_args=("$scenario" --vary seed=5,6 --vary relocalization.offset_m=0.4,0.6
            --set relocalization.attempts=2)

# The folder of run $1 (0-based) in the order of jobs.txt.
run_folder() {
  local folders=(seed=5__relocalization.offset_m=0.4 seed=5__relocalization.offset_m=0.6
                 seed=6__relocalization.offset_m=0.4 seed=6__relocalization.offset_m=0.6)
  echo "${folders[$1]}"
}

local_sweep() {  # DIR
  local status=0
  "$cli" sweep "${sweep_args[@]}" --out "$1" -j 2 > "$work/local.log" 2>&1 || status=$?
  # The fast scenario holds its thresholds: anything but 0 is a failure.
  [ "$status" -eq 0 ] || fail "the local sweep exited $status: $(tail -n 30 "$work/local.log")"
  [ "$(wc -l < "$1/sweep.csv")" -eq 5 ] || fail "$1/sweep.csv: not a header and 4 rows"
}

expect_collect() {  # EXIT_CODE DIR FIRST_LINE: collect, its exit code and first report line
  local status=0
  "$cli" sweep --collect "$2" > "$work/collect.out" 2> "$work/collect.log" || status=$?
  [ "$status" -eq "$1" ] || fail "--collect $2 exited $status, not $1: $(cat "$work/collect.log")"
  grep -qF "vireloc sweep: $3" "$work/collect.log" ||
    fail "--collect $2 did not report '$3': $(cat "$work/collect.log")"
}

wait_for_log() {  # FILE: until the run has started mapping (up to 60 s)
  local i
  for i in $(seq 600); do
    [ -s "$1" ] && return 0
    sleep 0.1
  done
  fail "$1 stayed empty for 60 s"
}
