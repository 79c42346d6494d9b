#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/bootstrap.sh
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
# Two ctest jobs: each test is single-threaded apart from llvmpipe and Embree.
log="$BUILD_DIR/Testing/ci-test.log"
mkdir -p "$(dirname "$log")"
status=0
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@" 2>&1 | tee "$log" || status=$?
# A skipped test (ci/sweep_slurm when Slurm cannot start here) is not a pass: say so
# last, where nobody misses it. Each says why in its output (ctest -R NAME -V).
skipped=$(sed -n 's/.*Test *#[0-9]*: \([^ ]*\) .*\*\*\*Skipped.*/\1/p' "$log")
if [ -n "$skipped" ]; then
  echo "ci/test.sh: SKIPPED, NOT PASSED: $(echo $skipped) (ctest -R NAME -V says why)" >&2
fi
exit "$status"
