#!/usr/bin/env bash
# ctest `ci/cli_fuzz_inputs`: every CLI command over every input under tests/data/fuzz/
# (issue 20's acceptance): no command may end by a signal or hang, whatever the file;
# the exit code is 0, 1, 2 or 3. Each input becomes the file its loader reads (the fuzz
# target's replay program applies the mode byte and checksum repair), and is handed to
# every command in every role a file has there: map, vocabulary, image, camera,
# detections, grid YAML, grid image, key points, poses, scene, scenario, ROS bag.
#   tests/ci/cli_fuzz_inputs_test.sh VIRELOC_CLI BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
cli="$1"
build="$2"
inputs="$3/tests/data/fuzz"
dir="$4"
rm -rf "$dir" && mkdir -p "$dir/work"
fail() { echo "cli_fuzz_inputs: FAIL: $*" >&2; exit 1; }

# Valid companions: a tiny vocabulary, a map built with it, an image, a grid.
"$build/vireloc_fuzz_seeds" "$dir/seeds" > /dev/null
good="$dir/seeds/files"
runs=0
run() {  # the input's name, then the command; exit 0..3 within 60 s
  local name="$1"; shift
  local status=0
  timeout 60 "$@" > "$dir/out.txt" 2>&1 < /dev/null || status=$?
  runs=$((runs + 1))
  if [ "$status" -gt 3 ]; then
    tail -n 20 "$dir/out.txt" >&2
    fail "$name: exit $status (a signal, a hang or an unknown code): $*"
  fi
}

count=0
for input in "$inputs"/*/*; do
  [ -f "$input" ] || continue
  target=$(basename "$(dirname "$input")")
  name="$target/$(basename "$input")"
  replay="$build/vireloc_fuzz_replay_$target"
  # ROS bags only where the ROS adapter is built.
  [ "$target" = bag ] && [ ! -x "$replay" ] && continue
  [ -x "$replay" ] || fail "$name: no replay program $replay"
  f="$dir/work/file"
  "$replay" --loader-file "$input" "$f"
  count=$((count + 1))
  out="$dir/work/out"
  rm -rf "$out" && mkdir -p "$out/images"
  cp "$f" "$out/images/1.000000.png"
  printf 'image: file\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
    > "$dir/work/grid_image.yaml"
  run "$name" "$cli" inspect "$f" --vocab "$good/tiny.vvoc"
  run "$name" "$cli" inspect "$good/tiny.vmap" --vocab "$f"
  run "$name" "$cli" relocalize --map "$f" --vocab "$good/tiny.vvoc" --image "$good/image.png"
  run "$name" "$cli" relocalize --map "$good/tiny.vmap" --vocab "$f" --image "$good/image.png"
  run "$name" "$cli" relocalize --map "$good/tiny.vmap" --vocab "$good/tiny.vvoc" --image "$f"
  run "$name" "$cli" relocalize --map "$good/tiny.vmap" --vocab "$good/tiny.vvoc" --camera "$f" \
    --image "$good/image.png" --detections "$f"
  run "$name" "$cli" plan "$f" --mode coverage --out "$out/path.json"
  run "$name" "$cli" plan "$dir/work/grid_image.yaml" --mode coverage --out "$out/path.json"
  run "$name" "$cli" plan "$good/grid.yaml" --mode keypoints --keypoints "$f" --out "$out/path.json"
  run "$name" "$cli" map --poses "$f" --out "$out/map.vmap" --vocab "$good/tiny.vvoc" \
    --images "$out/images"
  run "$name" "$cli" map --poses "$f" --out "$out/map.vmap" --vocab "$good/tiny.vvoc" \
    --camera "$f" --images "$out/images"
  run "$name" "$cli" vocab train "$out/images" --out "$out/vocab.vvoc" --k 2 --levels 1
  run "$name" "$cli" render "$f" --pose 0,0,0 --out "$out/render"
  run "$name" "$cli" run "$f" --out "$out/run"
  if [ "$target" = bag ]; then
    run "$name" "$cli" map --bag "$f" --camera-topic /cam/image_raw --detections-topic /cam/detections \
      --vocab "$good/tiny.vvoc" --out "$out/bag.vmap"
    run "$name" "$cli" relocalize --bag "$f" --map "$good/tiny.vmap" --vocab "$good/tiny.vvoc" \
      --camera-topic /cam/image_raw
  fi
done
[ "$count" -gt 0 ] || fail "no inputs under $inputs"
echo "cli_fuzz_inputs: ok ($count inputs, $runs commands)"
