#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render::shaders {
namespace {

// The sensor: exposure and gain on linear radiance, the tone curve, then read noise
// in 8-bit levels and rounding. The noise is a counter-based hash of (seed, pixel,
// channel), so it is the same for any rasterizer thread count or draw order.
// Irwin-Hall of four uniform bytes approximates a unit Gaussian closely enough.
constexpr const char* kSensorGlsl = R"(
uniform float u_exposure_gain;
uniform float u_inv_gamma;
uniform float u_noise_levels;  // gain * read noise sigma, in 8-bit levels
uniform uint u_seed_key;

uint Hash32(uint x) {
  x ^= x >> 16; x *= 0x7feb352du;
  x ^= x >> 15; x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

float UnitNoise(uint key) {
  uint h = Hash32(key);
  float sum = float(h & 255u) + float((h >> 8) & 255u) + float((h >> 16) & 255u) +
              float(h >> 24);
  return (sum - 510.0) * (1.0 / 147.8);
}

vec3 SensorEncode(vec3 radiance, uvec2 pixel) {
  vec3 linear = clamp(radiance * u_exposure_gain, 0.0, 1.0);
  vec3 level = pow(linear, vec3(u_inv_gamma)) * 255.0;
  if (u_noise_levels > 0.0) {
    uint key = Hash32(pixel.x ^ Hash32(pixel.y ^ u_seed_key)) * 3u;
    level += u_noise_levels * vec3(UnitNoise(key), UnitNoise(key + 1u), UnitNoise(key + 2u));
  }
  return clamp(floor(level + 0.5), 0.0, 255.0) * (1.0 / 255.0);
}
)";

}  // namespace

std::string GeometryVertex() {
  return R"(#version 330 core
layout(location = 0) in vec3 a_position_W;
layout(location = 1) in vec3 a_normal_W;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_instance_id;
uniform mat4 u_clip_from_world;
out vec3 v_normal_W;
out vec2 v_uv;
out float v_depth_m;
flat out uint v_instance_id;
void main() {
  gl_Position = u_clip_from_world * vec4(a_position_W, 1.0);
  v_normal_W = a_normal_W;
  v_uv = a_uv;
  v_depth_m = gl_Position.w;  // clip w is z_C: the projection's last row is (0, 0, 1, 0)
  v_instance_id = a_instance_id;
}
)";
}

std::string GeometryFragment() {
  return R"(#version 330 core
in vec3 v_normal_W;
in vec2 v_uv;
in float v_depth_m;
flat in uint v_instance_id;
layout(location = 0) out vec4 o_albedo;
layout(location = 1) out uint o_instance_id;
layout(location = 2) out float o_depth_m;
layout(location = 3) out vec4 o_normal_material;
uniform vec3 u_diffuse_rgb;
uniform bool u_textured;
uniform sampler2D u_texture;
uniform float u_material_code;  // material index / 65535, exact in a 16-bit channel
uniform float u_shininess_code;  // shininess / 255
void main() {
  vec3 albedo = u_diffuse_rgb;
  if (u_textured) albedo *= texture(u_texture, v_uv).rgb;
  // sqrt keeps 8-bit precision in the darks and is cheap to undo (x * x).
  o_albedo = vec4(sqrt(albedo), u_shininess_code);
  o_instance_id = v_instance_id;
  o_depth_m = v_depth_m;
  // Interpolated normals are no longer than 1, so they fit [0, 1] after the shift;
  // the lighting pass normalizes.
  o_normal_material = vec4(v_normal_W * 0.5 + 0.5, u_material_code);
}
)";
}

std::string ScreenVertex() {
  return R"(#version 330 core
void main() {
  // One triangle covering the screen.
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
  gl_Position = vec4(p, 0.0, 1.0);
}
)";
}

std::string LightingFragment(int max_lamps, int lamp_tile_px) {
  // findLSB (GL 4.0, ARB_gpu_shader5, which llvmpipe has) walks the lamp mask.
  return std::string("#version 330 core\n#extension GL_ARB_gpu_shader5 : require\n"
                     "#define MAX_LAMPS ") + std::to_string(max_lamps) +
         "\n#define LAMP_TILE_PX " + std::to_string(lamp_tile_px) + "\n" + kSensorGlsl + R"(
layout(location = 0) out vec4 o_rgb;

uniform sampler2D u_albedo;           // rgb sqrt(albedo), a shininess / 255
uniform sampler2D u_normal_material;  // xyz normal * 0.5 + 0.5, w material code
uniform sampler2D u_depth_m;             // 0 where nothing was drawn
uniform sampler2D u_materials;        // per material: emissive rgb, specular

uniform vec4 u_intrinsics;  // fx, fy, cx, cy in pixels
uniform mat3 u_R_WC;
uniform vec3 u_camera_W;
uniform vec3 u_sky_rgb;

uniform vec3 u_ambient_rgb;
uniform vec3 u_sun_rgb;   // colour * intensity; zero when the sun is off
uniform vec3 u_to_sun_W;  // unit vector towards the sun
uniform bool u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_shadow_from_world;  // world -> shadow texture coordinates
uniform float u_shadow_offset_m;   // normal offset against shadow acne

// Per LAMP_TILE_PX tile (texel = tile): r has bit k set if lamp slot k can reach the
// tile, g is 1 if the tile may hold a glossy pixel.
uniform usampler2D u_lamp_tiles;
uniform vec4 u_lamp_position_inv_range2[MAX_LAMPS];  // xyz position_W, w 1 / range_m^2
uniform vec4 u_lamp_axis_spot_start[MAX_LAMPS];  // xyz spot axis, w cos(outer angle); -3 = point
uniform vec4 u_lamp_rgb_spot_scale[MAX_LAMPS];   // rgb colour * intensity, w 1 / ramp width

// Adds lamp slot i's light at p_W. with_highlight is a constant at every call, so
// the matte variant carries no pow at all.
void AddLamp(int i, vec3 p_W, vec3 n, vec3 to_eye, float shininess, bool glossy,
             bool with_highlight, inout vec3 irradiance, inout vec3 highlight) {
  vec3 to_lamp = u_lamp_position_inv_range2[i].xyz - p_W;
  float d2 = dot(to_lamp, to_lamp);
  float r2 = d2 * u_lamp_position_inv_range2[i].w;
  if (r2 >= 1.0) return;  // exactly no light beyond the range
  float inv_d = inversesqrt(d2);
  vec3 l = to_lamp * inv_d;
  float lamp_cos = dot(n, l);
  if (lamp_cos <= 0.0) return;
  float window = 1.0 - r2 * r2;
  float falloff = window * window * min(inv_d * inv_d, 100.0);  // 1 / max(d2, 0.01)
  // smoothstep from the outer to the inner cone; 1 for point lamps.
  float t = clamp((dot(-l, u_lamp_axis_spot_start[i].xyz) - u_lamp_axis_spot_start[i].w) *
                  u_lamp_rgb_spot_scale[i].w, 0.0, 1.0);
  falloff *= t * t * (3.0 - 2.0 * t);
  vec3 e = u_lamp_rgb_spot_scale[i].rgb * falloff;
  irradiance += e * lamp_cos;
  if (with_highlight && glossy) {
    highlight += e * pow(max(dot(n, normalize(l + to_eye)), 0.0), shininess);
  }
}

vec3 Shade(ivec2 pixel, float depth_m) {
  // Window row j is image row v = j (the projection flips y), so the pixel is (u, v).
  vec3 p_C = depth_m * vec3((float(pixel.x) - u_intrinsics.z) / u_intrinsics.x,
                            (float(pixel.y) - u_intrinsics.w) / u_intrinsics.y, 1.0);
  vec3 p_W = u_R_WC * p_C + u_camera_W;
  vec4 normal_material = texelFetch(u_normal_material, pixel, 0);
  vec3 to_eye = normalize(u_camera_W - p_W);
  // Degenerate (zero) normals from assets face the viewer instead of becoming NaN.
  vec3 n = normal_material.xyz * 2.0 - 1.0;
  n = dot(n, n) > 1e-6 ? normalize(n) : to_eye;
  // Assets are not consistently wound or closed: light the side we look at.
  if (dot(n, to_eye) < 0.0) n = -n;
  int material = int(normal_material.w * 65535.0 + 0.5);
  vec4 emissive_specular = texelFetch(u_materials, ivec2(material, 0), 0);
  vec4 albedo_shininess = texelFetch(u_albedo, pixel, 0);
  float shininess = albedo_shininess.a * 255.0;

  // Most surfaces are matte: skipping their highlights saves a pow per light.
  bool glossy = emissive_specular.w > 0.0;
  vec3 irradiance = u_ambient_rgb;
  vec3 highlight = vec3(0.0);
  float sun_cos = dot(n, u_to_sun_W);
  if (sun_cos > 0.0 && u_sun_rgb != vec3(0.0)) {
    float lit = 1.0;
    if (u_shadows) {
      vec4 s = u_shadow_from_world * vec4(p_W + n * u_shadow_offset_m, 1.0);
      lit = texture(u_shadow_map, s.xyz);
    }
    irradiance += u_sun_rgb * (sun_cos * lit);
    if (glossy) {
      highlight += u_sun_rgb * (lit * pow(max(dot(n, normalize(u_to_sun_W + to_eye)), 0.0),
                                          shininess));
    }
  }
  // The loops run only over the tile's lamps: llvmpipe shades 4 x 4 blocks in lock
  // step, and runs both sides of every `if` and one pass of every loop whatever the
  // pixels decide, so only a loop's trip count saves work. The tile's mask is one
  // fetch; its set bits are visited lowest first, the slot order. do-while runs
  // exactly one pass per lamp (a while loop runs one more, to find it is done).
  // Tiles without glossy pixels take the loop without highlights.
  uvec2 tile = texelFetch(u_lamp_tiles, pixel / LAMP_TILE_PX, 0).rg;
  uint lamp_mask = tile.r;
  if (tile.g != 0u) {
    if (lamp_mask != 0u) {
      do {
        int i = max(findLSB(lamp_mask), 0);
        lamp_mask &= lamp_mask - 1u;
        AddLamp(i, p_W, n, to_eye, shininess, glossy, true, irradiance, highlight);
      } while (lamp_mask != 0u);
    }
  } else if (lamp_mask != 0u) {
    do {
      int i = max(findLSB(lamp_mask), 0);
      lamp_mask &= lamp_mask - 1u;
      AddLamp(i, p_W, n, to_eye, shininess, glossy, false, irradiance, highlight);
    } while (lamp_mask != 0u);
  }
  vec3 albedo = albedo_shininess.rgb * albedo_shininess.rgb;
  return albedo * irradiance + emissive_specular.w * highlight + emissive_specular.rgb;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  // Drawn pixels have depth >= near_m > 0 and the target is cleared to 0, so depth
  // alone tells the sky apart (one fetch fewer than reading the id too).
  float depth_m = texelFetch(u_depth_m, pixel, 0).r;
  vec3 radiance = depth_m > 0.0 ? Shade(pixel, depth_m) : u_sky_rgb;
  o_rgb = vec4(SensorEncode(radiance, uvec2(pixel)), 1.0);
}
)";
}

std::string IdDepthVertex() {
  return R"(#version 330 core
layout(location = 0) in vec3 a_position_W;
layout(location = 3) in uint a_instance_id;
uniform mat4 u_clip_from_world;
out float v_depth_m;
flat out uint v_instance_id;
void main() {
  gl_Position = u_clip_from_world * vec4(a_position_W, 1.0);
  v_depth_m = gl_Position.w;
  v_instance_id = a_instance_id;
}
)";
}

std::string IdDepthFragment() {
  return R"(#version 330 core
in float v_depth_m;
flat in uint v_instance_id;
layout(location = 1) out uint o_instance_id;
layout(location = 2) out float o_depth_m;
void main() {
  o_instance_id = v_instance_id;
  o_depth_m = v_depth_m;
}
)";
}

std::string ShadowVertex() {
  return R"(#version 330 core
layout(location = 0) in vec3 a_position_W;
uniform mat4 u_clip_from_world;
void main() { gl_Position = u_clip_from_world * vec4(a_position_W, 1.0); }
)";
}

std::string MinimalVertex() { return ShadowVertex(); }

std::string MinimalFragment() {
  return R"(#version 330 core
out vec4 o_rgb;
void main() { o_rgb = vec4(0.5, 0.5, 0.5, 1.0); }
)";
}

}  // namespace vireloc::render::shaders
