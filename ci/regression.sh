#!/usr/bin/env bash
# Runs the whole scenario regression suite (every scenarios/*.yaml; the fast subset
# in scenarios/fast/ runs in ci/test.sh instead) and prints one line per scenario:
# result (pass / expected failures / THRESHOLD FAILED / ERROR), wall time and the
# failing thresholds, then the suite's total wall time and the expected failures that
# now pass (their expected_failure marker should go). Outputs go to
# out/regression/<scenario>/ (report.html in each). A threshold may carry
# expected_failure: "why" in its scenario: it is reported, and does not fail the suite.
# Exit 0 when no threshold failed unexpectedly, 1 when one did, 2 on an error.
#   ci/regression.sh [SCENARIO.yaml ...]   (default: all of scenarios/*.yaml)
# VIRELOC_SKIP_BOOTSTRAP=1 uses the build as it is (tests of this script).
set -euo pipefail
cd "$(dirname "$0")/.."
[ "${VIRELOC_SKIP_BOOTSTRAP:-0}" = 1 ] || ci/bootstrap.sh >&2
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
OUT_ROOT="${VIRELOC_REGRESSION_OUT:-out/regression}"
mkdir -p "$OUT_ROOT"
if [ "$#" -gt 0 ]; then scenarios=("$@"); else scenarios=(scenarios/*.yaml); fi

worst=0
passing_now=()
suite_start=$(date +%s%N)
printf '%-28s %-18s %8s  %s\n' scenario result wall_s failed_thresholds
for scenario in "${scenarios[@]}"; do
  name=$(basename "$scenario" .yaml)
  out="$OUT_ROOT/$name"
  rm -rf "$out"  # never read a stale summary.json after a crash
  start=$(date +%s%N)
  set +e
  "$BUILD_DIR/vireloc" run "$scenario" --out "$out" > "$OUT_ROOT/$name.log" 2>&1
  code=$?
  set -e
  wall_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  failed=""
  expected=""
  now_passing=""
  if [ -f "$out/summary.json" ]; then
    # One line each: the unexpected failures, the expected ones, those expected that pass.
    readarray -t verdict < <(python3 -c 'import json,sys
s=json.load(open(sys.argv[1]))
t=s.get("thresholds", [])
line=lambda ts: "; ".join("%s %s %s (got %s)" % (x["metric"], x["comparator"], x["limit"], x["value"]) for x in ts)
print(line([x for x in t if not x["pass"] and "expected_failure" not in x]))
print(line([x for x in t if not x["pass"] and "expected_failure" in x]))
print(line([x for x in t if x["pass"] and "expected_failure" in x]))' "$out/summary.json")
    failed="${verdict[0]}"
    expected="${verdict[1]}"
    now_passing="${verdict[2]}"
  fi
  case $code in
    0) result=pass; [ -n "$expected" ] && { result="expected failures"; failed="expected: $expected"; } ;;
    1) result="THRESHOLD FAILED"; [ $worst -lt 1 ] && worst=1 ;;
    *) result=ERROR; worst=2 ;;
  esac
  [ "$result" = ERROR ] && failed="$(tail -n 1 "$OUT_ROOT/$name.log")"
  [ -n "$now_passing" ] && passing_now+=("$name: $now_passing")
  printf '%-28s %-18s %6d.%01d  %s\n' "$name" "$result" $((wall_ms / 1000)) $((wall_ms % 1000 / 100)) "$failed"
done
printf 'suite wall time: %d s on %s cores\n' $(( ($(date +%s%N) - suite_start) / 1000000000 )) "$(nproc)"
for item in "${passing_now[@]}"; do
  echo "expected failure now passes (remove its expected_failure): $item"
done
exit $worst
