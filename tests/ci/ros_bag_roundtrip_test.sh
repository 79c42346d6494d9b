#!/usr/bin/env bash
# ctest `ci/ros_bag_roundtrip` (issue 21, bags out and in): `vireloc run
# scenarios/default.yaml --record-bag` writes the run as a ROS 1 bag; `vireloc map --bag`
# builds a map from that bag alone; the map must match the one the run built directly
# (keyframes within 2 %) and relocalize the run's attempts, read from the bag, to the
# same top guesses (`relocalize --bag` against both maps). Damaged bags exit 2 with a
# message naming the topic or the failure. As a control, the comparison must reject a
# map with half the keyframes, so a comparison that accepts anything fails this test too.
#
#   tests/ci/ros_bag_roundtrip_test.sh VIRELOC_CLI SOURCE_DIR WORK_DIR
set -euo pipefail

[ "$#" -eq 3 ] || { echo "usage: $0 VIRELOC_CLI SOURCE_DIR WORK_DIR" >&2; exit 2; }
cli="$1"
source_dir="$2"
work="$3"
fail() { echo "ros_bag_roundtrip: FAIL: $*" >&2; exit 1; }
step() { echo "ros_bag_roundtrip: [${SECONDS} s] $*"; }
rm -rf "$work"
mkdir -p "$work"
trap 'rm -f "$work"/*.bag' EXIT  # a few hundred MB each

topics=(--camera-topic /forward/image_raw,/upward/image_raw
        --detections-topic /forward/detections,/upward/detections --upright-objects)

step "run with --record-bag"
status=0
"$cli" run "$source_dir/scenarios/default.yaml" --out "$work/run" --record-bag "$work/run.bag" \
  > "$work/run.log" 2>&1 || status=$?
[ "$status" -le 1 ] || { cat "$work/run.log" >&2; fail "run --record-bag exited $status"; }
[ -s "$work/run.bag" ] || fail "no bag written"
ls "$work" | grep -q '\.tmp\.' && fail "a temporary bag was left behind"

step "map --bag"
"$cli" map --bag "$work/run.bag" "${topics[@]}" --grid "$work/run/lidar_map.yaml" \
  --out "$work/bag.vmap" > "$work/map.json" || fail "map --bag exited $?"
"$cli" inspect "$work/bag.vmap" > "$work/bag_inspect.json"
"$cli" inspect "$work/run/visual_map.vmap" > "$work/run_inspect.json"

step "relocalize --bag against both maps"
for map in bag run/visual_map; do
  status=0
  "$cli" relocalize --bag "$work/run.bag" --map "$work/$map.vmap" "${topics[@]}" \
    > "$work/$(basename $map).jsonl" || status=$?
  [ "$status" -le 1 ] || fail "relocalize --bag --map $map.vmap exited $status"
done

compare() {  # BAG_INSPECT RUN_INSPECT BAG_GUESSES RUN_GUESSES
  python3 - "$@" <<'PY'
import json, math, sys
bag, run = (json.load(open(p))["keyframes"]["count"] for p in sys.argv[1:3])
if abs(bag - run) > 0.02 * run:
    sys.exit(f"keyframes: {bag} from the bag, {run} from the run (more than 2 % apart)")
lines = [[json.loads(l) for l in open(p)] for p in sys.argv[3:5]]
if len(lines[0]) != len(lines[1]) or not lines[0]:
    sys.exit(f"moments relocalized: {len(lines[0])} vs {len(lines[1])}")
def yaw(p):
    return math.atan2(2 * (p["qw"] * p["qz"] + p["qx"] * p["qy"]), 1 - 2 * (p["qy"] ** 2 + p["qz"] ** 2))
for a, b in zip(*lines):
    ga, gb = a["result"]["guesses"], b["result"]["guesses"]
    if not ga or not gb:
        if ga or gb:
            sys.exit(f"moment {a['index']}: a guess against one map only")
        continue
    pa, pb = ga[0]["pose"], gb[0]["pose"]
    d = math.hypot(pa["x"] - pb["x"], pa["y"] - pb["y"])
    dyaw = abs((yaw(pa) - yaw(pb) + math.pi) % (2 * math.pi) - math.pi)
    if ga[0]["source"] != gb[0]["source"] or d > 0.05 or math.degrees(dyaw) > 0.5:
        sys.exit(f"moment {a['index']}: top guesses differ ({ga[0]['source']} vs {gb[0]['source']}, "
                 f"{d:.3f} m, {math.degrees(dyaw):.2f} deg)")
print(f"keyframes {bag} vs {run}; {len(lines[0])} moments, same top guesses")
PY
}
compare "$work/bag_inspect.json" "$work/run_inspect.json" "$work/bag.jsonl" "$work/visual_map.jsonl" \
  || fail "the bag's map differs from the run's"

step "control: a map of the first half of the mapping must not pass"
python3 - "$work/run_inspect.json" "$work/half_inspect.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["keyframes"]["count"] //= 2
json.dump(d, open(sys.argv[2], "w"))
PY
compare "$work/half_inspect.json" "$work/run_inspect.json" "$work/bag.jsonl" "$work/visual_map.jsonl" \
  > /dev/null 2>&1 && fail "the comparison accepted half the keyframes"

step "damaged bags exit 2 and say what is wrong"
expect_bad() {  # PATTERN ARGS...
  local pattern="$1"; shift
  local status=0
  "$cli" "$@" > "$work/bad.out" 2> "$work/bad.err" || status=$?
  [ "$status" -eq 2 ] || fail "$* exited $status, not 2"
  grep -q -- "$pattern" "$work/bad.err" || { cat "$work/bad.err" >&2; fail "$*: no '$pattern' in the message"; }
}
head -c 3000000 "$work/run.bag" > "$work/truncated.bag"
expect_bad "truncated.bag: not a readable ROS bag" map --bag "$work/truncated.bag" "${topics[@]}" --out "$work/t.vmap"
[ -e "$work/t.vmap" ] && fail "a map was written from a truncated bag"
expect_bad "image topic /left/image_raw is not in the bag (topics: .*/forward/image_raw" \
  map --bag "$work/run.bag" --camera-topic /left/image_raw --out "$work/t.vmap"
expect_bad "no transform to base_footprint on /tf" \
  map --bag "$work/run.bag" "${topics[@]}" --pose-source 'tf:map>base_footprint' --out "$work/t.vmap"
expect_bad "/ground_truth/pose at .*: frame_id \"world\", expected the map frame" \
  map --bag "$work/run.bag" "${topics[@]}" --pose-topic /ground_truth/pose --out "$work/t.vmap"
expect_bad "trigger topic /lost is not in the bag" \
  relocalize --bag "$work/run.bag" --map "$work/bag.vmap" "${topics[@]}" --at-topic /lost
step "passed"
