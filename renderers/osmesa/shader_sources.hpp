// GLSL 3.30 core sources of the camera's passes. Vertex attribute locations and
// fragment output locations are fixed here and relied on by gpu_scene.cpp and
// render_targets.cpp: attributes 0 position_W, 1 normal_W, 2 uv, 3 instance id;
// outputs 0 RGB, 1 instance id (R32UI), 2 depth_m (R32F).
#pragma once

#include <string>

namespace vireloc::render::shaders {

// Lit geometry pass: Phong, shadowed sun, lamps, emissive, sensor model.
std::string LitVertex();
std::string LitFragment(int max_lamps);
// Full-screen sky triangle drawn after the geometry at the far plane.
std::string SkyVertex();
std::string SkyFragment();
// Ids and depth only.
std::string IdDepthVertex();
std::string IdDepthFragment();
// Depth-only sun shadow pass (no fragment shader).
std::string ShadowVertex();
// The bench baseline: transform only, constant colour.
std::string MinimalVertex();
std::string MinimalFragment();

}  // namespace vireloc::render::shaders
