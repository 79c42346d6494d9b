#!/usr/bin/env bash
# ctest `ci/cli_bad_files`: inputs that once crashed or hung the CLI (issue 20) end with
# exit 2 and a message naming the file, within seconds: a PNG declaring 65535 x 65535
# pixels (OpenCV's pixel limit threw past main), a FIFO given as the grid image (the
# reader blocked forever).
#   tests/ci/cli_bad_files_test.sh VIRELOC_CLI SCRATCH_DIR
set -euo pipefail
cli="$1"
dir="$2"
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
expect_exit2() {  # what, then the command
  local what="$1"; shift
  local status=0 out
  out=$(timeout 20 "$@" 2>&1) || status=$?
  [ "$status" -eq 2 ] || fail "$what: exit $status, not 2: $out"
  echo "$out" | grep -q "$dir" || fail "$what: the message names no file: $out"
}
grid huge.png
expect_exit2 "a 65535 x 65535 PNG" "$cli" plan "$dir/grid.yaml" --mode coverage --out "$dir/path.json"
mkfifo "$dir/fifo.png"
grid fifo.png
expect_exit2 "a FIFO as the grid image" "$cli" plan "$dir/grid.yaml" --mode coverage --out "$dir/path.json"
echo "cli_bad_files: ok"
