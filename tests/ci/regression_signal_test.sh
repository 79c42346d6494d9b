#!/usr/bin/env bash
# ctest `ci/regression_signal`: ci/regression.sh signals new failures and only those.
# On a fast scenario: a threshold broken on purpose fails the suite (exit 1); the same
# threshold declared expected_failure does not (exit 0); an expected failure that now
# passes is named so its marker can go.
#   tests/ci/regression_signal_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
[ "$#" -eq 3 ] || { echo "usage: $0 SOURCE_DIR BUILD_DIR WORK_DIR" >&2; exit 2; }
source_dir="$(cd "$1" && pwd)"
build="$(cd "$2" && pwd)"
mkdir -p "$3"
work="$(cd "$3" && pwd)"
fail() { echo "regression_signal: FAIL: $*" >&2; exit 1; }

# The fast point scenario with one threshold of our own, paths made absolute.
variant() {  # NAME THRESHOLD_LINE
  sed -e "s|scene: ../../scenes/|scene: $source_dir/scenes/|" -e "s|rig: ../rigs/|rig: $source_dir/scenarios/rigs/|" \
      -e '/^thresholds:/,$d' "$source_dir/scenarios/fast/office_points_fast.yaml" > "$work/$1.yaml"
  printf 'thresholds:\n  - %s\n' "$2" >> "$work/$1.yaml"
}
variant broken '{metric: success_rate, comparator: ">=", limit: 2.0}'
variant declared '{metric: success_rate, comparator: ">=", limit: 2.0, expected_failure: "impossible on purpose"}'
variant healed '{metric: success_rate, comparator: ">=", limit: 0.0, expected_failure: "healed since"}'

suite() {  # SCENARIO -> exit code, output in $work/suite.log
  set +e
  (cd "$source_dir" && VIRELOC_SKIP_BOOTSTRAP=1 VIRELOC_BUILD_DIR="$build" VIRELOC_REGRESSION_OUT="$work/out" \
    ci/regression.sh "$1") > "$work/suite.log" 2>&1
  local code=$?
  set -e
  cat "$work/suite.log"
  return $code
}
code=0; suite "$work/broken.yaml" || code=$?
[ "$code" -eq 1 ] || fail "a broken threshold: the suite exits $code, not 1"
code=0; suite "$work/declared.yaml" || code=$?
[ "$code" -eq 0 ] || fail "a declared expected failure: the suite exits $code, not 0"
grep -q "expected failures" "$work/suite.log" || fail "the expected failure is not reported"
code=0; suite "$work/healed.yaml" || code=$?
[ "$code" -eq 0 ] || fail "an expected failure that passes: the suite exits $code, not 0"
grep -q "expected failure now passes (remove its expected_failure): healed" "$work/suite.log" ||
  fail "an expected failure that passes is not named"
echo "regression_signal: ok"
