#!/usr/bin/env bash
# Runs the whole scenario regression suite (every scenarios/*.yaml; the fast subset
# in scenarios/fast/ runs in ci/test.sh instead) and prints one line per scenario:
# result (pass / THRESHOLD FAILED / ERROR), wall time and the failing thresholds, then
# the suite's total wall time. Outputs go to out/regression/<scenario>/ (report.html
# in each). Exit 0 when every threshold passed, 1 when any failed, 2 on an error.
#   ci/regression.sh [SCENARIO.yaml ...]   (default: all of scenarios/*.yaml)
set -euo pipefail
cd "$(dirname "$0")/.."
ci/bootstrap.sh >&2
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
OUT_ROOT="${VIRELOC_REGRESSION_OUT:-out/regression}"
mkdir -p "$OUT_ROOT"
if [ "$#" -gt 0 ]; then scenarios=("$@"); else scenarios=(scenarios/*.yaml); fi

worst=0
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
  case $code in
    0) result=pass ;;
    1) result="THRESHOLD FAILED"; [ $worst -lt 1 ] && worst=1 ;;
    *) result=ERROR; worst=2 ;;
  esac
  failed=""
  if [ -f "$out/summary.json" ]; then
    failed=$(python3 -c 'import json,sys
s=json.load(open(sys.argv[1]))
print("; ".join("%s %s %s (got %s)" % (t["metric"], t["comparator"], t["limit"], t["value"])
                for t in s.get("thresholds", []) if not t["pass"]))' "$out/summary.json")
  fi
  [ "$result" = ERROR ] && failed="$(tail -n 1 "$OUT_ROOT/$name.log")"
  printf '%-28s %-18s %6d.%01d  %s\n' "$name" "$result" $((wall_ms / 1000)) $((wall_ms % 1000 / 100)) "$failed"
done
printf 'suite wall time: %d s on %s cores\n' $(( ($(date +%s%N) - suite_start) / 1000000000 )) "$(nproc)"
exit $worst
