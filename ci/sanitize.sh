#!/usr/bin/env bash
# Builds the SDK, the loaders of the harness (strict YAML, scenes; the PCD reader
# through its fuzz replay) and their tests with ASan + UBSan into build-sanitize/
# (RelWithDebInfo), then runs those tests and the fuzz replays. Any report fails the
# run: ASan aborts, UBSan halts on the first error. The renderers (OSMesa's llvmpipe,
# Embree) and the scenario runs on top of them are left out: they take most of the
# build and run time, and their reports would be in system libraries we do not build.
#   ci/sanitize.sh          (on a shared machine: flock /tmp/vireloc-build.lock ci/sanitize.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=build-sanitize
mkdir -p "$BUILD_DIR"
start=$(date +%s)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DVIRELOC_SANITIZE=address,undefined \
  -DVIRELOC_BUILD_BENCH=OFF > "$BUILD_DIR/configure.log" 2>&1 ||
  { cat "$BUILD_DIR/configure.log"; exit 1; }
# The default vocabulary is statistics of photographs, the same bytes for any build of
# the same recipe: take the normal build's when it has one (training it under ASan
# takes long and tests nothing the vocabulary tests do not).
vocabulary=vocabulary/orb_k10_l5.vvoc
if [ -f "build/$vocabulary" ] && cmp -s "build/vocabulary/orb_k10_l5.recipe" "$BUILD_DIR/vocabulary/orb_k10_l5.recipe"; then
  cp "build/$vocabulary" "$BUILD_DIR/$vocabulary"
fi
tests=(test_sdk_common test_sdk_points test_sdk_objects test_sdk_planning test_sdk_map
       test_sdk_relocalization test_sdk_mapping test_sim_common test_sim_world
       vireloc_default_vocabulary)
# The scenario replay links the scenario runner, and so the renderers: left out.
replays=(map vocabulary objects map_points grid_yaml grid_pgm keypoints camera_info image scene pcd
         credibility_model bag)
# Test folders without tests have no target: build those that exist.
known=$(ninja -C "$BUILD_DIR" -t targets all | sed -n 's/^\([^:]*\): .*/\1/p')
existing=()
for t in "${tests[@]}" $(printf 'vireloc_fuzz_replay_%s ' "${replays[@]}"); do
  grep -qx "$t" <<< "$known" && existing+=("$t")
done
ninja -C "$BUILD_DIR" -j "${VIRELOC_JOBS:-2}" "${existing[@]}"
build_s=$(( $(date +%s) - start ))

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Only what was built (the rest of the project's tests need the renderers).
test_start=$(date +%s)
# `scene generate` tests drive the vireloc CLI, which links the renderers: left out too.
ctest --test-dir "$BUILD_DIR" -j "${VIRELOC_JOBS:-2}" --output-on-failure \
  -R '^(sdk/|sim/common/|sim/world/|fuzz/)' -E '^(fuzz/replay_scenario|sim/world/scene generate:.*)$'
echo "sanitize: ok (build ${build_s} s, tests $(( $(date +%s) - test_start )) s)" >&2
