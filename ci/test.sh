#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/bootstrap.sh
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
# Two ctest jobs: each test is single-threaded apart from llvmpipe and Embree.
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
