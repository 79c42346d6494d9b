#!/usr/bin/env bash
# Builds and runs every benchmark; prints one JSON object per line on stdout.
# Each benchmark measures its baseline in the same run and reports medians.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/bootstrap.sh >&2
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
for bench in "$BUILD_DIR"/bench/*_bench; do
  echo "bench: running $(basename "$bench")" >&2
  "$bench"
done
