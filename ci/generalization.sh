#!/usr/bin/env bash
# The generalization study (docs/scenarios.md "Generalization"): scenes nobody tuned the
# add-on for. Generates an office, a lab and a warehouse for each seed with
# `vireloc scene generate` (default density of posters: few, on plain walls), runs the
# kidnap template scenarios/templates/generalization_kidnap.yaml on each (--set scene=),
# and writes OUT/generalization.md: per scene its kind, seed, size, attempts, the
# add-on's success rate and wrong-accept rate with their 95 % Wilson intervals, the
# LiDAR-only global search's success rate, which pipeline's guesses landed within 5 m,
# and the run's wall time.
#
#   ci/generalization.sh OUT
#
# VIRELOC_BUILD_DIR (default build) holds the vireloc binary; VIRELOC_GENERALIZATION_SEEDS
# (default "1 2") the layout seeds. On a shared machine run it under the build lock
# (flock /tmp/vireloc-build.lock bash ci/generalization.sh OUT); it takes no lock itself,
# as a second flock on the same file from inside would wait for ever.
# Exit 0 when every run completed, 1 when a scene or a run failed (its row says so).
set -euo pipefail
[ "$#" -eq 1 ] || { echo "usage: ci/generalization.sh OUT" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$1"
out="$(cd "$1" && pwd)"
cli="${VIRELOC_BUILD_DIR:-$root/build}/vireloc"
template="$root/scenarios/templates/generalization_kidnap.yaml"
read -r -a seeds <<< "${VIRELOC_GENERALIZATION_SEEDS:-1 2}"
kinds=(office lab warehouse)
[ -x "$cli" ] || { echo "generalization: $cli is not built" >&2; exit 2; }

mkdir -p "$out/scenes" "$out/runs"
status=0
study_start=$(date +%s)
: > "$out/runs.tsv"
for kind in "${kinds[@]}"; do
  for seed in "${seeds[@]}"; do
    name="${kind}_${seed}"
    scene="$out/scenes/$name.yaml"
    run="$out/runs/$name"
    rm -rf "$run"
    start=$(date +%s)
    code=0
    if ! "$cli" scene generate --kind "$kind" --seed "$seed" --out "$scene" \
        > "$out/scenes/$name.log" 2>&1; then
      code=generate_failed
    else
      "$cli" run "$template" --out "$run" --set "scene=$scene" \
        --set "name=generalization_$name" > "$out/runs/$name.log" 2>&1 || code=$?
    fi
    wall_s=$(( $(date +%s) - start ))
    echo "generalization: $name: exit $code, ${wall_s} s" >&2
    printf '%s\t%s\t%s\t%s\t%s\n' "$kind" "$seed" "$code" "$wall_s" "$run" >> "$out/runs.tsv"
    [ "$code" = 0 ] || status=1
  done
done
total_s=$(( $(date +%s) - study_start ))

python3 - "$out" "$total_s" "${template#"$root"/}" "${seeds[*]}" <<'PY'
import json, os, sys

out, total_s, template, seeds = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]


def interval(summary, key):
    item = summary.get("intervals_95", {}).get(key)
    return f" [{item['low']:.2f}, {item['high']:.2f}]" if item else ""


def rate(summary, path):
    value = summary
    for part in path.split("."):
        value = value.get(part) if isinstance(value, dict) else None
    return value


def scene_facts(scene_file):
    """Size, objects and posters from the generated scene's description line."""
    try:
        with open(scene_file, encoding="utf-8") as f:
            for line in f:
                if line.startswith("description: "):
                    text = line[len("description: "):].strip().strip('"')
                    size = text.split(",")[1].strip()
                    objects = text.split(" objects,")[0].rsplit(" ", 1)[-1]
                    posters = text.split(" posters (")[0].rsplit(" ", 1)[-1]
                    return size, objects, posters
    except (OSError, IndexError):
        pass
    return "?", "?", "?"


rows = []
with open(os.path.join(out, "runs.tsv"), encoding="utf-8") as f:
    for line in f:
        kind, seed, code, wall_s, run = line.rstrip("\n").split("\t")
        size, objects, posters = scene_facts(os.path.join(out, "scenes", f"{kind}_{seed}.yaml"))
        summary_file = os.path.join(run, "summary.json")
        if code not in ("0", "1") or not os.path.exists(summary_file):
            rows.append(f"| {kind} | {seed} | {size} | {objects} | {posters} | run failed "
                        f"(exit {code}, see runs/{kind}_{seed}.log) | | | | | | | {wall_s} |")
            continue
        with open(summary_file, encoding="utf-8") as s:
            summary = json.load(s)
        mapping = summary.get("mapping", {})
        points = rate(summary, "points.shares.within_5m")
        objects_share = rate(summary, "objects.shares.within_5m")
        glob = summary.get("baseline_global", {})
        rows.append(
            f"| {kind} | {seed} | {size} | {objects} | {posters} | {summary['attempts']} | "
            f"{summary['success_rate']:.2f}{interval(summary, 'success_rate')} | "
            f"{summary['wrong_accept_rate']:.2f}{interval(summary, 'wrong_accept_rate')} | "
            f"{glob.get('success_rate', float('nan')):.2f}"
            f"{interval(summary, 'baseline_global.success_rate')} | "
            f"{glob.get('wrong_accept_rate', float('nan')):.2f} | "
            f"{points if points is None else f'{points:.2f}'} / "
            f"{objects_share if objects_share is None else f'{objects_share:.2f}'} | "
            f"{mapping.get('path_length_m', 0):.0f} m, {mapping.get('frames', '?')} frames | "
            f"{wall_s} |")

lines = [
    "# Generalization study",
    "",
    f"Scenes: `vireloc scene generate --kind KIND --seed SEED` for kinds office, lab, warehouse "
    f"and seeds {seeds} (default poster density). Scenario: `{template}` with "
    "`--set scene=...`. Success: the LiDAR localizer, started from the add-on's guesses, ends "
    "within 0.10 m and 2 deg; wrong accept: an accepted pose off by more than 0.5 m or 5 deg; "
    "global: the LiDAR-only search over the whole grid and every heading. Brackets: 95 % Wilson "
    "intervals. Points / objects: share of attempts whose top guess of that pipeline was within "
    "5 m.",
    "",
    "| kind | seed | size | objects | posters | attempts | success [95 %] | wrong accepts [95 %] "
    "| global LiDAR search [95 %] | its wrong accepts | points / objects within 5 m "
    "| mapping route | run s |",
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    *rows,
    "",
    f"Whole study: {total_s} s ({total_s / 60:.1f} min).",
    "",
]
with open(os.path.join(out, "generalization.md"), "w", encoding="utf-8") as f:
    f.write("\n".join(lines))
print(os.path.join(out, "generalization.md"))
PY
exit "$status"
