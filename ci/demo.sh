#!/usr/bin/env bash
# Installs what is needed, builds, and runs the default scenario (office, points +
# objects): maps the scene, kidnaps the robot, relocalizes, and prints where the
# report is. A scenario threshold that fails is reported but does not fail the demo.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/bootstrap.sh
BUILD_DIR="${VIRELOC_BUILD_DIR:-build}"
OUT="${1:-$BUILD_DIR/demo}"
mkdir -p "$OUT"
"$BUILD_DIR/vireloc" render scenes/office.yaml --pose 0,0,0 --out "$OUT/render" > /dev/null
status=0
"$BUILD_DIR/vireloc" run scenarios/default.yaml --out "$OUT/default" || status=$?
if [ "$status" -eq 2 ]; then
  echo "demo: the default scenario was rejected as bad input" >&2
  exit 2
fi
[ "$status" -eq 1 ] && echo "demo: a threshold of the default scenario failed (see the report)" >&2
echo "camera images: $(cd "$OUT/render" && pwd)"
echo "report: $(cd "$OUT/default" && pwd)/report.html"
# The report as headless Chromium shows it, checked to really show its plots.
ci/screenshot_report.sh "$OUT/default/report.html" "$OUT/default/report.png" > /dev/null
python3 tests/ci/check_report_screenshot.py "$OUT/default/report.png" --report "$OUT/default/report.html" > /dev/null
echo "report screenshot: $(cd "$OUT/default" && pwd)/report.png"
