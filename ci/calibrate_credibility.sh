#!/usr/bin/env bash
# Fits the SDK's default credibility model (docs/scenarios.md "Credibility of the
# guesses") on
# scenes none of the shipped scenarios use: for each layout seed, `vireloc scene generate`
# writes an office, a lab and a warehouse, and the kidnap template
# scenarios/templates/generalization_kidnap.yaml runs on each, once with one view and,
# for the first seed, once with four views 90 deg apart (the view_agreement feature needs
# multi-view guesses). The guesses are ranked by the merge rule (credibility.order false)
# so the model does not learn from its own ordering. Then `vireloc credibility fit` over
# all guesses.csv writes OUT/credibility_model.json and prints its weights and its
# in-sample calibration; the numbers DefaultCredibilityModel() holds come from this file.
#
#   ci/calibrate_credibility.sh OUT
#
# VIRELOC_BUILD_DIR (default build) holds the vireloc binary; VIRELOC_CREDIBILITY_SEEDS
# (default "21 22") the layout seeds, kept apart from the generalization study's (1 2),
# which evaluates on generated scenes too. Run it under the build lock on a shared
# machine (flock /tmp/vireloc-build.lock bash ci/calibrate_credibility.sh OUT).
set -euo pipefail
[ "$#" -eq 1 ] || { echo "usage: ci/calibrate_credibility.sh OUT" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$1"
out="$(cd "$1" && pwd)"
cli="${VIRELOC_BUILD_DIR:-$root/build}/vireloc"
template="$root/scenarios/templates/generalization_kidnap.yaml"
read -r -a seeds <<< "${VIRELOC_CREDIBILITY_SEEDS:-21 22}"
[ -x "$cli" ] || { echo "calibrate_credibility: $cli is not built" >&2; exit 2; }
mkdir -p "$out/scenes" "$out/runs"
csvs=()
start=$(date +%s)
for kind in office lab warehouse; do
  for seed in "${seeds[@]}"; do
    scene="$out/scenes/${kind}_$seed.yaml"
    "$cli" scene generate --kind "$kind" --seed "$seed" --out "$scene" > "$out/scenes/${kind}_$seed.log" 2>&1
    views_list=(1)
    [ "$seed" = "${seeds[0]}" ] && views_list=(1 4)
    for views in "${views_list[@]}"; do
      run="$out/runs/${kind}_${seed}_views$views"
      echo "calibrate_credibility: $kind seed $seed, $views view(s)" >&2
      "$cli" run "$template" --out "$run" --set "scene=$scene" \
        --set "name=credibility_${kind}_${seed}_views$views" --set "credibility.order=false" \
        --set "relocalization.views.count=$views" --set "relocalization.views.turn_deg=90" \
        > "$run.log" 2>&1 || { echo "calibrate_credibility: run failed, see $run.log" >&2; exit 1; }
      csvs+=("$run/guesses.csv")
    done
  done
done
"$cli" credibility fit "${csvs[@]}" --out "$out/credibility_model.json" \
  --provenance "ci/calibrate_credibility.sh, seeds ${seeds[*]}, $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)" \
  | tee "$out/fit.json"
echo "calibrate_credibility: done in $(( $(date +%s) - start )) s: $out/credibility_model.json" >&2
