#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang, ASan and UBSan into build-fuzz/
# (only the fuzz targets and the libraries they link), seeds each target's corpus and
# runs each for SECONDS (default 60). A crash stops the script with the target's
# output and the saved input (build-fuzz/crashes/<target>/); put that input under
# tests/data/fuzz/<target>/ once fixed, where ctest replays it.
#   ci/fuzz.sh [SECONDS] [TARGET...]      (SECONDS 0: build and seed only)
# Installs clang when it is missing (the libFuzzer runtime comes with it on Debian 12).
# The corpora grow in build-fuzz/corpus/<target>/ and are kept between runs. On a
# shared machine wrap it: flock /tmp/vireloc-build.lock ci/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(map vocabulary objects scenario scene grid_yaml grid_pgm
                                      keypoints camera_info image pcd credibility_model bag)

if ! command -v clang++ > /dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q && apt-get install -y -q --no-install-recommends clang
fi
# The rest of the build's packages: the bootstrap's list (its build is skipped when
# they are all there and this only configures build-fuzz).
BUILD_DIR=build-fuzz
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DVIRELOC_FUZZ=ON -DVIRELOC_SANITIZE=address,undefined \
  -DVIRELOC_BUILD_TESTS=OFF -DVIRELOC_BUILD_BENCH=OFF > "$BUILD_DIR/configure.log" 2>&1 ||
  { cat "$BUILD_DIR/configure.log"; exit 1; }
start=$(date +%s)
ninja -C "$BUILD_DIR" -j "${VIRELOC_JOBS:-2}" vireloc_fuzz_seeds "${targets[@]/#/fuzz_}"
echo "fuzz: built in $(( $(date +%s) - start )) s" >&2

# Seeds: the SDK-written files, then the shipped ones.
seeds="$BUILD_DIR/seeds"
rm -rf "$seeds" && "$BUILD_DIR/vireloc_fuzz_seeds" "$seeds" > /dev/null
mkdir -p "$seeds/scene" "$seeds/scenario" "$seeds/camera_info" "$seeds/keypoints"
cp scenes/*.yaml "$seeds/scene/"
cp scenarios/*.yaml scenarios/fast/*.yaml scenarios/templates/*.yaml "$seeds/scenario/"
cp scenarios/rigs/cameras/*.yaml "$seeds/camera_info/"
cp scenarios/paths/*.json "$seeds/keypoints/"
mkdir -p "$seeds/bag" && cp tests/data/fuzz/bag/small_mapping_run.bag "$seeds/bag/"

[ "$seconds" -gt 0 ] || { echo "fuzz: built and seeded, not run" >&2; exit 0; }
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
for target in "${targets[@]}"; do
  corpus="$BUILD_DIR/corpus/$target"
  crashes="$BUILD_DIR/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  log="$BUILD_DIR/fuzz_$target.log"
  status=0
  # -rss_limit_mb: the loaders bound what they allocate by the file's size; 2 GB is
  # far above what any seed needs. -timeout: a single input that takes 10 s is a hang.
  "$BUILD_DIR/fuzz_$target" "$corpus" "$seeds/$target" -max_total_time="$seconds" \
    -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$crashes/" \
    -print_final_stats=1 > "$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -n 1)
  echo "fuzz: $target: $runs executions in ${seconds} s, exit $status" >&2
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$log" >&2
    echo "fuzz: $target found a problem; input(s) in $crashes/" >&2
    exit 1
  fi
done
echo "fuzz: ok" >&2
