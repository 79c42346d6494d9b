#!/usr/bin/env bash
# ctest `ci/report_screenshot` (issue 5: the report opens in headless Chromium and shows
# the plots). Runs a fast scenario, screenshots its report.html with
# ci/screenshot_report.sh and checks the image with check_report_screenshot.py. As a
# control, the same report with its <svg> plots stripped must be rejected by the
# checker, so a checker that accepts anything fails this test too.
#
#   tests/ci/report_screenshot_test.sh VIRELOC_CLI SOURCE_DIR WORK_DIR
#
# Fails with a clear message when Chromium is missing (ci/bootstrap.sh installs it).
set -euo pipefail

[ "$#" -eq 3 ] || { echo "usage: $0 VIRELOC_CLI SOURCE_DIR WORK_DIR" >&2; exit 2; }
cli="$1"
source_dir="$2"
work="$3"
scenario="$source_dir/scenarios/fast/office_points_fast.yaml"
size="1400x2400"
screenshot="$source_dir/ci/screenshot_report.sh"
checker="$source_dir/tests/ci/check_report_screenshot.py"

fail() { echo "report_screenshot: FAIL: $*" >&2; exit 1; }
step() { echo "report_screenshot: [${SECONDS} s] $*"; }

[ -x "$cli" ] || fail "$cli: the vireloc CLI is not built"
rm -rf "$work"
mkdir -p "$work"

step "running $scenario"
status=0
"$cli" run "$scenario" --out "$work/run" > "$work/run.log" 2>&1 || status=$?
# A fast ctest scenario holds its thresholds: anything but 0 is a failure.
[ "$status" -eq 0 ] || { tail -n 20 "$work/run.log" >&2; fail "vireloc run exited with $status"; }
[ -s "$work/run/report.html" ] || fail "vireloc run wrote no $work/run/report.html"

step "screenshot of the report"
"$screenshot" "$work/run/report.html" "$work/report.png" "$size" ||
  fail "ci/screenshot_report.sh could not screenshot the report (exit $?; see above)"
step "checking the screenshot"
python3 "$checker" "$work/report.png" --size "$size" --report "$work/run/report.html" ||
  fail "the screenshot $work/report.png does not show the report's plots (see above)"

step "control: the same report without its <svg> plots must be rejected"
python3 - "$work/run/report.html" "$work/stripped.html" <<'EOF'
import re, sys
html = open(sys.argv[1], encoding="utf-8").read()
stripped, count = re.subn(r"<svg\b.*?</svg>", "", html, flags=re.S)
if count == 0:
    sys.exit(f"{sys.argv[1]}: no <svg> element to strip")
open(sys.argv[2], "w", encoding="utf-8").write(stripped)
EOF
"$screenshot" "$work/stripped.html" "$work/stripped.png" "$size" ||
  fail "ci/screenshot_report.sh could not screenshot the stripped report"
status=0
python3 "$checker" "$work/stripped.png" --size "$size" > "$work/stripped_check.log" 2>&1 || status=$?
[ "$status" -eq 1 ] ||
  fail "the checker returned $status on a report with its plots stripped (expected 1): $(cat "$work/stripped_check.log")"
echo "report_screenshot: the stripped report is rejected: $(head -n 1 "$work/stripped_check.log")"
step "passed"
