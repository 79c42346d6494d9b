#!/usr/bin/env bash
# The camera ablation (issue 18; docs/scenarios.md "Camera ablation"): what the upward
# camera adds. Runs each indoor scenario below twice on the same seeds, once with the
# forward + upward rig it ships with (scenarios/rigs/forward_upward.yaml) and once with
# the same forward camera alone (scenarios/rigs/forward_only.yaml), everything else
# equal, and writes OUT/camera_ablation.md: per scenario and rig the pooled success and
# wrong-accept rates with their 95 % Wilson intervals, the share of top guesses within
# 5 m, the top guess's median error, and the wall time.
#
#   ci/camera_ablation.sh OUT
#
# VIRELOC_BUILD_DIR (default build) holds the vireloc binary; VIRELOC_ABLATION_SEEDS
# (default "1,2,3") the seeds. On a shared machine run it under the build lock
# (flock /tmp/vireloc-build.lock bash ci/camera_ablation.sh OUT); it takes no lock itself.
# Exit 0 when every run completed (thresholds are not the point here), 1 otherwise.
set -euo pipefail
[ "$#" -eq 1 ] || { echo "usage: ci/camera_ablation.sh OUT" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$1"
out="$(cd "$1" && pwd)"
cli="${VIRELOC_BUILD_DIR:-$root/build}/vireloc"
seeds="${VIRELOC_ABLATION_SEEDS:-1,2,3}"
[ -x "$cli" ] || { echo "camera_ablation: $cli is not built" >&2; exit 2; }
# Kidnaps at any heading, a repetitive corridor, sharp turns through the hall, the office
# beside its mapping path.
scenarios=(office_kidnap corridor_points hall_keypoints office_points)
rigs=(forward_upward forward_only)

mkdir -p "$out/runs"
status=0
study_start=$(date +%s)
: > "$out/runs.tsv"
for scenario in "${scenarios[@]}"; do
  for rig in "${rigs[@]}"; do
    run="$out/runs/${scenario}__${rig}"
    rm -rf "$run"
    start=$(date +%s)
    code=0
    "$cli" run "$root/scenarios/$scenario.yaml" --seeds "$seeds" --out "$run" \
      --set "rig=$root/scenarios/rigs/$rig.yaml" > "$run.log" 2>&1 || code=$?
    wall_s=$(( $(date +%s) - start ))
    echo "camera_ablation: $scenario with $rig: exit $code, ${wall_s} s" >&2
    printf '%s\t%s\t%s\t%s\t%s\n' "$scenario" "$rig" "$code" "$wall_s" "$run" >> "$out/runs.tsv"
    # Exit 1 is a failed threshold: the run completed, and its numbers are the result.
    [ "$code" = 0 ] || [ "$code" = 1 ] || status=1
  done
done
total_s=$(( $(date +%s) - study_start ))

python3 - "$out" "$total_s" "$seeds" <<'PY'
import json, os, sys

out, total_s, seeds = sys.argv[1], int(sys.argv[2]), sys.argv[3]


def interval(summary, key):
    item = summary.get("intervals_95", {}).get(key)
    if not item:
        return ""
    return f" ({item['successes']}/{item['trials']}) [{item['low']:.2f}, {item['high']:.2f}]"


def number(value, digits=2):
    return "" if value is None else f"{value:.{digits}f}"


rows = []
with open(os.path.join(out, "runs.tsv"), encoding="utf-8") as f:
    for line in f:
        scenario, rig, code, wall_s, run = line.rstrip("\n").split("\t")
        summary_file = os.path.join(run, "summary.json")
        if code not in ("0", "1") or not os.path.exists(summary_file):
            rows.append(f"| {scenario} | {rig} | run failed (exit {code}, see "
                        f"runs/{scenario}__{rig}.log) | | | | {wall_s} |")
            continue
        with open(summary_file, encoding="utf-8") as s:
            summary = json.load(s)
        shares = summary.get("shares", {})
        guess = summary.get("guess_error_m", {})
        rows.append(
            f"| {scenario} | {rig} | {summary['success_rate']:.2f}"
            f"{interval(summary, 'success_rate')} | {summary['wrong_accept_rate']:.2f}"
            f"{interval(summary, 'wrong_accept_rate')} | {number(shares.get('within_5m'))} | "
            f"{number(guess.get('p50'))} | {wall_s} |")

lines = [
    "# Camera ablation",
    "",
    f"Each scenario on seeds {seeds} (attempts pooled), once with its forward + upward rig "
    "(`scenarios/rigs/forward_upward.yaml`) and once with the same forward camera alone "
    "(`scenarios/rigs/forward_only.yaml`). Success: the LiDAR localizer, started from the "
    "add-on's guesses, ends within 0.10 m and 2 deg; wrong accept: an accepted pose off by more "
    "than 0.5 m or 5 deg. Brackets: 95 % Wilson intervals. Within 5 m: share of attempts whose "
    "top merged guess lay within 5 m; guess p50: its median error (m).",
    "",
    "| scenario | rig | success (n) [95 %] | wrong accepts (n) [95 %] | top guess within 5 m "
    "| top guess p50 m | run s |",
    "|---|---|---|---|---|---|---|",
    *rows,
    "",
    f"Whole study: {total_s} s ({total_s / 60:.1f} min).",
    "",
]
with open(os.path.join(out, "camera_ablation.md"), "w", encoding="utf-8") as f:
    f.write("\n".join(lines))
print(os.path.join(out, "camera_ablation.md"))
PY
exit "$status"
