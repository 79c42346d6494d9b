#!/usr/bin/env bash
# ctest `ci/sweep_parallel` (issue 22): a 4-run sweep of a fast scenario emitted with
# `vireloc sweep --emit-jobs` into a folder whose path holds a space, run with GNU
# parallel, and collected with `vireloc sweep --collect`, gives the same sweep.csv and
# sweep.html (and per run the same summary.json and attempts.csv, timing aside) as the
# local `vireloc sweep -j 2` of the same combinations. Then a run killed mid-way (its
# `vireloc run` only, so its shell records 128 + 15) and a run killed with its shell
# (no exit_code at all, a half-written folder) both read as missing, not as results,
# and collecting again after rerunning them gives the full sweep.
#
#   tests/ci/sweep_parallel_test.sh VIRELOC_CLI SOURCE_DIR WORK_DIR
set -euo pipefail

[ "$#" -eq 3 ] || { echo "usage: $0 VIRELOC_CLI SOURCE_DIR WORK_DIR" >&2; exit 2; }
cli="$1"
source_dir="$2"
work="$3"
fail() { echo "sweep_parallel: FAIL: $*" >&2; exit 1; }
step() { echo "sweep_parallel: [${SECONDS} s] $*"; }
command -v parallel > /dev/null || fail "GNU parallel is not installed (ci/bootstrap.sh installs it)"
parallel --version 2>/dev/null | head -n 1 | grep -q "GNU parallel" || fail "parallel is not GNU parallel"
# shellcheck source=tests/ci/sweep_test_common.sh
source "$source_dir/tests/ci/sweep_test_common.sh"

rm -rf "$work"
mkdir -p "$work"
emitted="$work/emitted sweep"

step "bad input exits 2 naming what is wrong"
expect_bad() {  # WHAT_THE_MESSAGE_NAMES, then the sweep arguments
  local names="$1" status=0 out
  shift
  out=$("$cli" sweep "$@" 2>&1) || status=$?
  [ "$status" -eq 2 ] || fail "sweep $*: exit $status, not 2: $out"
  echo "$out" | grep -qF -- "$names" || fail "sweep $*: the message names no '$names': $out"
}
expect_bad "--time-limit 1h" "${sweep_args[@]}" --out "$work/bad" --emit-jobs --time-limit 1h
expect_bad "--mem-per-run 2GB" "${sweep_args[@]}" --out "$work/bad" --emit-jobs --mem-per-run 2GB
expect_bad "--cpus-per-run" "${sweep_args[@]}" --out "$work/bad" --cpus-per-run 2
expect_bad "$work/none/sweep.json" --collect "$work/none"
expect_bad "SCENARIO" --collect "$work/none" "$scenario"
[ ! -e "$work/bad" ] || fail "bad input wrote $work/bad"

step "local sweep: ${sweep_args[*]}"
local_sweep "$work/local"

step "--emit-jobs into '$emitted'"
"$cli" sweep "${sweep_args[@]}" --out "$emitted" --emit-jobs > "$work/emit.log" 2>&1 ||
  fail "--emit-jobs exited $?: $(cat "$work/emit.log")"
[ "$(wc -l < "$emitted/jobs.txt")" -eq 4 ] || fail "jobs.txt holds $(wc -l < "$emitted/jobs.txt") lines, not 4"

step "collect before anything ran: all 4 missing"
expect_collect 2 "$emitted" "0 of 4 runs collected, 0 failed, 4 missing"

step "parallel -j 2 < jobs.txt"
parallel -j 2 < "$emitted/jobs.txt" > "$work/parallel.log" 2>&1 || fail "parallel exited $?: $(tail -n 20 "$work/parallel.log")"
expect_collect 0 "$emitted" "4 of 4 runs collected, 0 failed, 0 missing"
python3 "$source_dir/tests/ci/compare_sweeps.py" "$work/local" "$emitted" || fail "the emitted sweep differs from the local one"

step "kill run 1's vireloc run mid-way, and run 2 with its shell"
first=$(sed -n 1p "$emitted/jobs.txt")
second=$(sed -n 2p "$emitted/jobs.txt")
folder1="$emitted/$(run_folder 0)"
folder2="$emitted/$(run_folder 1)"
setsid sh -c "$first" & shell1=$!
setsid sh -c "$second" & shell2=$!
wait_for_log "$folder1/run.log"
wait_for_log "$folder2/run.log"
run1=$(pgrep -P "$shell1") || fail "no vireloc run under the job's shell $shell1"
kill -TERM "$run1"
kill -KILL -- "-$shell2"  # the whole job, as a scheduler ends it
wait "$shell1" || true
wait "$shell2" || true
# What a run killed between its outputs could leave behind: a summary of no worth.
echo '{"attempts": 4, "success_rate": 1' > "$folder2/summary.json"
[ "$(cat "$folder1/exit_code")" = "143" ] || fail "run 1 recorded exit code '$(cat "$folder1/exit_code" 2>&1)', not 143"
[ ! -e "$folder2/exit_code" ] || fail "run 2, killed with its shell, has an exit_code"
expect_collect 2 "$emitted" "2 of 4 runs collected, 0 failed, 2 missing"
grep -q "missing $(run_folder 0) (jobs.txt line 1, exit code 143): killed by signal 15" "$work/collect.log" ||
  fail "run 1 is not listed as killed: $(cat "$work/collect.log")"
grep -q "missing $(run_folder 1) (jobs.txt line 2, exit code none)" "$work/collect.log" ||
  fail "run 2 is not listed as missing: $(cat "$work/collect.log")"
for folder in "$(run_folder 0)" "$(run_folder 1)"; do
  ! grep -q "^$folder," "$emitted/sweep.csv" || fail "$folder is in sweep.csv although it was killed"
done
python3 "$source_dir/tests/ci/compare_sweeps.py" "$work/local" "$emitted" "$(run_folder 2)" "$(run_folder 3)" ||
  fail "the runs that finished differ from the local sweep's"

step "rerun the missing lines as collect says, collect again"
sed -n '1p;2p' "$emitted/jobs.txt" | parallel -j 2 > "$work/parallel2.log" 2>&1 || fail "the rerun failed"
expect_collect 0 "$emitted" "4 of 4 runs collected, 0 failed, 0 missing"
python3 "$source_dir/tests/ci/compare_sweeps.py" "$work/local" "$emitted" || fail "the completed sweep differs from the local one"
step "passed"
