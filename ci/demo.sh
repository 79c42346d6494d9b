#!/usr/bin/env bash
# Installs what is needed, builds, and runs the default job; prints where its output is.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/bootstrap.sh
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
OUT="${1:-$BUILD_DIR/demo}"
"$BUILD_DIR/vireloc" render scenes/office.yaml --pose 0,0,0 --out "$OUT/render"
echo "demo output: $(cd "$OUT" && pwd)/render"
