#!/usr/bin/env bash
# Screenshots a report (report.html of `vireloc run`) with headless Chromium, offline,
# so CI can check that it opens and shows its plots (tests/ci/check_report_screenshot.py).
#
#   ci/screenshot_report.sh REPORT.html OUT.png [WIDTHxHEIGHT]
#
# The window defaults to 1400x2400 px (VIRELOC_SCREENSHOT_SIZE), wide enough for the two
# CDF plots side by side and tall enough for the map below them. Chromium gets a
# throw-away profile and HOME (nothing is written to the real HOME) and is killed after
# VIRELOC_SCREENSHOT_TIMEOUT_S seconds (default 120), so the script cannot hang.
# CHROMIUM=/path/to/chromium picks the browser; else chromium, chromium-browser.
# Exit: 0 OUT.png written (its path is printed), 1 Chromium failed or timed out,
# 2 bad arguments, a missing report or no Chromium installed.
set -euo pipefail

die() { echo "screenshot_report: $2" >&2; exit "$1"; }

[ "$#" -ge 2 ] && [ "$#" -le 3 ] || die 2 "usage: ci/screenshot_report.sh REPORT.html OUT.png [WIDTHxHEIGHT]"
report="$1"
out="$2"
size="${3:-${VIRELOC_SCREENSHOT_SIZE:-1400x2400}}"
timeout_s="${VIRELOC_SCREENSHOT_TIMEOUT_S:-120}"

[ -f "$report" ] || die 2 "$report: report file not found"
[[ "$size" =~ ^([0-9]+)x([0-9]+)$ ]] || die 2 "window size = $size: must be WIDTHxHEIGHT, e.g. 1400x2400"
width="${BASH_REMATCH[1]}"
height="${BASH_REMATCH[2]}"
[[ "$timeout_s" =~ ^[0-9]+$ ]] && [ "$timeout_s" -gt 0 ] ||
  die 2 "VIRELOC_SCREENSHOT_TIMEOUT_S = $timeout_s: must be a positive whole number of seconds"
out_dir="$(dirname "$out")"
[ -d "$out_dir" ] || die 2 "$out: output folder $out_dir does not exist"

browser="${CHROMIUM:-}"
if [ -z "$browser" ]; then
  browser="$(command -v chromium || command -v chromium-browser || true)"
fi
[ -n "$browser" ] && [ -x "$(command -v "$browser" || true)" ] ||
  die 2 "Chromium not found${CHROMIUM:+ (CHROMIUM=$CHROMIUM)}: install the Debian package 'chromium' (ci/bootstrap.sh does)"

report_abs="$(realpath "$report")"
out_abs="$(realpath "$out_dir")/$(basename "$out")"
# file:// URL: escape the characters that would end or change the path.
url="${report_abs//%/%25}"
url="${url// /%20}"
url="${url//#/%23}"
url="file://${url//\?/%3F}"

profile="$(mktemp -d "${TMPDIR:-/tmp}/vireloc_chromium.XXXXXX")"
trap 'rm -rf "$profile"' EXIT
rm -f "$out_abs"  # a stale screenshot must not pass for a new one

# --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start.
# GNU timeout signals Chromium's whole process group (its renderer and GPU children too).
status=0
HOME="$profile" XDG_CONFIG_HOME="$profile/config" XDG_CACHE_HOME="$profile/cache" \
  timeout --kill-after=10 "$timeout_s" "$browser" --headless --no-sandbox --disable-gpu \
  --user-data-dir="$profile/user-data" --no-first-run --disable-extensions --disable-sync \
  --disable-background-networking --disable-component-update --hide-scrollbars \
  --force-device-scale-factor=1 --window-size="$width,$height" --screenshot="$out_abs" "$url" \
  > "$profile/chromium.log" 2>&1 || status=$?

if [ "$status" -eq 124 ] || [ "$status" -eq 137 ]; then
  die 1 "Chromium did not finish within ${timeout_s} s on $report (killed)"
fi
if [ "$status" -ne 0 ] || [ ! -s "$out_abs" ]; then
  echo "screenshot_report: Chromium exited with $status and wrote no screenshot of $report; its log:" >&2
  tail -n 20 "$profile/chromium.log" >&2
  exit 1
fi
echo "$out_abs"
