// GLSL 3.30 core sources of the camera's passes. Vertex attribute and fragment
// output locations are fixed here and relied on by gpu_scene.cpp and
// render_targets.cpp: attributes 0 position_W, 1 normal_W, 2 uv, 3 instance id;
// geometry outputs 0 surface (RGBA32UI), 1 instance id (R32UI), 2 depth_m (R32F).
// The surface packs what lighting reads into one texel, so it is one fetch there and
// one target write here: x depth_m's float bits (0 = nothing drawn), y sqrt(albedo)
// rgb and shininess / 255 as unorm8 (packUnorm4x8), z normal_W x, y and w's low 16
// bits normal_W z as unorm16 of n * 0.5 + 0.5, w's high 16 bits the material index.
// Ids and depth keep their own targets because they are read back.
//
// Why deferred: llvmpipe shades whole 4x4 blocks per triangle, so with ~150k small
// triangles a forward lighting shader costs several times the pixel count. The
// geometry pass only writes what lighting needs; lighting runs once per pixel.
#pragma once

#include <string>

namespace vireloc::render::shaders {

// Geometry pass: the surface (albedo = diffuse x texture, normal, material), ids and depth. The
// untextured variant leaves the texture lookup out: llvmpipe would sample it even
// under an `if` that is false.
std::string GeometryVertex();
std::string GeometryFragment(bool textured);
// What one lighting program is made for. Each is a compile-time constant in the
// shader, because llvmpipe runs both sides of every `if` (and every pass of a
// loop) whatever the pixels decide: only work the source leaves out is saved.
struct LightingVariant {
  int lamp_count = 0;    // lamps summed at every pixel: uniform slots 0..lamp_count-1
  bool spots = false;    // some of them are spots (else the cone factor is exactly 1)
  bool glossy = false;   // some pixel drawn may be glossy (else no highlight terms)
  bool sun = false;      // the sun lights the frame
  bool shadows = false;  // and casts shadows (a shadow map lookup per pixel)
  bool noise = false;    // read noise is on
  bool exact_powers = false;  // built-in pow instead of the fast one (accuracy tests)
};

// Screen pass: Phong, shadowed sun, lamps, emissive, sky, sensor model; drawn per
// group of screen tiles (lamp_tile_groups.hpp) with TileVertex.
std::string TileVertex();
std::string LightingFragment(const LightingVariant& variant);
// Ids and depth only.
std::string IdDepthVertex();
std::string IdDepthFragment();
// Depth-only sun shadow pass (no fragment shader).
std::string ShadowVertex();
// The bench baseline: transform only, constant colour.
std::string MinimalVertex();
std::string MinimalFragment();

}  // namespace vireloc::render::shaders
