// GLSL 3.30 core sources of the camera's passes. Vertex attribute and fragment
// output locations are fixed here and relied on by gpu_scene.cpp and
// render_targets.cpp: attributes 0 position_W, 1 normal_W, 2 uv, 3 instance id;
// geometry outputs 0 albedo, 1 instance id (R32UI), 2 depth_m (R32F),
// 3 normal + material code (RGBA16).
//
// Why deferred: llvmpipe shades whole 4x4 blocks per triangle, so with ~150k small
// triangles a forward lighting shader costs several times the pixel count. The
// geometry pass only writes what lighting needs; lighting runs once per pixel.
#pragma once

#include <string>

namespace vireloc::render::shaders {

// Geometry pass: albedo (diffuse x texture), ids, depth, normal and material.
std::string GeometryVertex();
std::string GeometryFragment();
// Screen pass: Phong, shadowed sun, lamps (from per-tile lists, see lamp_tiles.hpp),
// emissive, sky, sensor model.
std::string ScreenVertex();
std::string LightingFragment(int max_lamps, int lamp_tile_px);
// Ids and depth only.
std::string IdDepthVertex();
std::string IdDepthFragment();
// Depth-only sun shadow pass (no fragment shader).
std::string ShadowVertex();
// The bench baseline: transform only, constant colour.
std::string MinimalVertex();
std::string MinimalFragment();

}  // namespace vireloc::render::shaders
