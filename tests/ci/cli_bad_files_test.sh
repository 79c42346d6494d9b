#!/usr/bin/env bash
# ctest `ci/cli_bad_files`: inputs that once crashed or hung the CLI (issue 20) end with
# exit 2 and a message naming the file, within seconds: a PNG declaring 65535 x 65535
# pixels (OpenCV's pixel limit threw past main), a FIFO given as the grid image (the
# reader blocked forever); `plan --spacing` of 0, -1, nan or inf; a map whose object
# section is damaged behind valid checksums (inspect's error named no file); a
# truncated JPEG (it loaded with exit 0); a detection whose confidence is text (the
# JSON library's exception named no file).
#   tests/ci/cli_bad_files_test.sh VIRELOC_CLI SCRATCH_DIR BUILD_DIR SOURCE_DIR
set -euo pipefail
cli="$1"
dir="$2"
build="$3"
source="$4"
rm -rf "$dir" && mkdir -p "$dir"
fail() { echo "cli_bad_files: FAIL: $*" >&2; exit 1; }

# A 67-byte PNG: signature, an IHDR of 65535 x 65535 8-bit grey with a correct CRC, IEND.
python3 - "$dir/huge.png" <<'PY'
import struct, sys, zlib
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 65535, 65535, 8, 0, 0, 0, 0))
png += chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
grid() {  # grid YAML naming image $1
  printf 'image: %s\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' "$1" > "$dir/grid.yaml"
}
expect_exit2_naming() {  # what, the text the message must name, then the command
  local what="$1" named="$2"; shift 2
  local status=0 out
  out=$(timeout 20 "$@" 2>&1) || status=$?
  [ "$status" -eq 2 ] || fail "$what: exit $status, not 2: $out"
  echo "$out" | grep -qF -- "$named" || fail "$what: the message does not name $named: $out"
}
expect_exit2() { local what="$1"; shift; expect_exit2_naming "$what" "$dir" "$@"; }  # names a file
grid huge.png
expect_exit2 "a 65535 x 65535 PNG" "$cli" plan "$dir/grid.yaml" --mode coverage --out "$dir/path.json"
mkfifo "$dir/fifo.png"
grid fifo.png
expect_exit2 "a FIFO as the grid image" "$cli" plan "$dir/grid.yaml" --mode coverage --out "$dir/path.json"

"$build/vireloc_fuzz_seeds" "$dir/seeds" > /dev/null
good="$dir/seeds/files"
for spacing in 0 -1 nan inf; do
  expect_exit2_naming "--spacing $spacing" "--spacing" "$cli" plan "$good/grid.yaml" --mode coverage \
    --spacing "$spacing" --out "$dir/path.json"
done
# The known bad inputs of tests/data/fuzz, as the files their loaders read.
"$build/vireloc_fuzz_replay_map" --loader-file \
  "$source/tests/data/fuzz/map/object_negative_semi_axis.repaired" "$dir/bad_objects.vmap"
expect_exit2_naming "a damaged object section (inspect)" "$dir/bad_objects.vmap" \
  "$cli" inspect "$dir/bad_objects.vmap" \
  --vocab "$good/tiny.vvoc"
expect_exit2_naming "a damaged object section (relocalize)" "$dir/bad_objects.vmap" "$cli" relocalize \
  --map "$dir/bad_objects.vmap" --vocab "$good/tiny.vvoc" --image "$good/image.png"
cp "$source/tests/data/fuzz/image/truncated.jpg" "$dir/truncated.jpg"
expect_exit2_naming "a truncated JPEG" "$dir/truncated.jpg" "$cli" relocalize --map "$good/tiny.vmap" --vocab "$good/tiny.vvoc" \
  --image "$dir/truncated.jpg"
printf 'image_width: 64\nimage_height: 48\ncamera_matrix: {rows: 3, cols: 3, data: [50, 0, 32, 0, 50, 24, 0, 0, 1]}\ndistortion_model: plumb_bob\ndistortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n' \
  > "$dir/camera.yaml"
echo '[{"label": "chair", "box": [1, 1, 20, 20], "confidence": "high"}]' > "$dir/detections.json"
expect_exit2_naming "a detection's confidence as text" "$dir/detections.json" "$cli" relocalize --map "$good/tiny.vmap" \
  --vocab "$good/tiny.vvoc" --camera "$dir/camera.yaml" --image "$good/image.png" \
  --detections "$dir/detections.json"
echo "cli_bad_files: ok"
