#!/usr/bin/env bash
# ctest `ci/embed_example` (the SDK is the product): installs the SDK into a staging
# prefix, builds examples/embed against it with nothing but find_package(vireloc), and
# runs it on rendered office images: a map from images along a line, then a query from
# a spot between them. Fails when the install misses a header, a library or the
# vocabulary, when the example needs anything outside the package, or when the top guess
# is more than 1 m from where the query image was taken.
#
#   tests/ci/embed_example_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail

[ "$#" -eq 3 ] || { echo "usage: $0 BUILD_DIR SOURCE_DIR WORK_DIR" >&2; exit 2; }
build="$(cd "$1" && pwd)"
source_dir="$(cd "$2" && pwd)"
mkdir -p "$3"
work="$(cd "$3" && pwd)"
cli="$build/vireloc"
fail() { echo "embed_example: FAIL: $*" >&2; exit 1; }
step() { echo "embed_example: [${SECONDS} s] $*"; }

rm -rf "${work:?}"/*
mkdir -p "$work/images"
stage="$work/stage"
step "installing the SDK into $stage"
cmake --install "$build" --prefix "$stage" > "$work/install.log" || fail "cmake --install (see $work/install.log)"
[ -f "$stage/lib/cmake/vireloc/virelocConfig.cmake" ] || fail "no virelocConfig.cmake installed"
[ -f "$stage/share/vireloc/orb_k10_l5.vvoc" ] || fail "the default vocabulary is not installed"
[ -f "$stage/lib/pkgconfig/vireloc.pc" ] || fail "no vireloc.pc installed"

step "configuring and building examples/embed against the staged package only"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$source_dir/examples/embed" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$stage" "${launcher[@]}" > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure"; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
example="$work/build/vireloc_embed_example"

# Robot poses X_WB along the office's central aisle, one image every 0.5 m.
step "rendering the mapping images"
poses="$work/poses.tum"
: > "$poses"
t=0
for x in $(seq -3 0.5 4); do
  "$cli" render "$source_dir/scenes/office.yaml" --pose "$x,0,0" --out "$work/render" > /dev/null 2>&1 || fail "render at x = $x"
  cp "$work/render/forward.png" "$work/images/$t.png"
  python3 - "$work/render/render.json" "$t" >> "$poses" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
w, x, y, z = r["X_WB"]["quaternion_wxyz"]
print(sys.argv[2], *r["X_WB"]["xyz"], x, y, z, w)
PY
  t=$((t + 1))
done
# The forward camera's mounting X_BC (at the origin X_WB is the identity, so X_BC = X_WC).
"$cli" render "$source_dir/scenes/office.yaml" --pose 0,0,0 --out "$work/origin" > /dev/null 2>&1 || fail "render at the origin"
X_BC=$(python3 -c 'import json,sys; c=[c for c in json.load(open(sys.argv[1]))["cameras"] if c["name"]=="forward"][0]["X_WC"]; w,x,y,z=c["quaternion_wxyz"]; print(",".join(str(v) for v in c["xyz"]+[x,y,z,w]))' "$work/origin/render.json")
# The query: between two mapping spots, a little to the side and turned 5 deg.
"$cli" render "$source_dir/scenes/office.yaml" --pose 1.2,0.3,5 --out "$work/query" > /dev/null 2>&1 || fail "render the query"

step "running the example"
( cd "$work" && "$example" --images "$work/images" --poses "$poses" --camera "$source_dir/scenarios/rigs/cameras/vga_525.yaml" \
  --X_BC "$X_BC" --query "$work/query/forward.png" --map "$work/embed.vmap" ) > "$work/out.json" || { cat "$work/out.json"; fail "the example failed"; }
cat "$work/out.json"
python3 - "$work/out.json" <<'PY' || fail "top guess too far from the query pose"
import json, math, sys
out = json.load(open(sys.argv[1]))
assert out["status"] == "found", out["reason"]
top = out["guesses"][0]["pose"]
error = math.hypot(top["x"] - 1.2, top["y"] - 0.3)
print(f"embed_example: top guess at ({top['x']:.2f}, {top['y']:.2f}), {error:.2f} m from the query")
assert error <= 1.0
PY
# The CLI is the same path: `vireloc map` and `vireloc relocalize` on the same inputs
# print the same guesses as the example.
step "the same through vireloc map and vireloc relocalize"
"$cli" map --poses "$poses" --out "$work/cli.vmap" --camera "$source_dir/scenarios/rigs/cameras/vga_525.yaml" \
  --images "$work/images" --X_BC "$X_BC" > "$work/map.json" || fail "vireloc map"
"$cli" relocalize --map "$work/cli.vmap" --camera "$source_dir/scenarios/rigs/cameras/vga_525.yaml" \
  --image "$work/query/forward.png" --X_BC "$X_BC" > "$work/cli.json" || fail "vireloc relocalize"
python3 - "$work/out.json" "$work/cli.json" <<'PY' || fail "vireloc relocalize and the example disagree"
import json, sys
example, cli = (json.load(open(f)) for f in sys.argv[1:3])
assert example["guesses"] == cli["guesses"], (example["guesses"], cli["guesses"])
print(f"embed_example: vireloc relocalize gives the same {len(cli['guesses'])} guesses")
PY
step "ok"
