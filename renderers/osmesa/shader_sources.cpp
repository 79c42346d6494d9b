#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render::shaders {
namespace {

// Powers of x in [0, 1] for the highlights and the tone curve. llvmpipe's pow is
// exp2(y * log2(x)) too, but its log2 divides and selects its way through every
// edge case (x < 0, 0, inf, NaN); here x is clamped into the normal floats, so
// log2 is the exponent bits plus a degree-6 polynomial in the mantissa (error
// 2.5e-6) and exp2 a degree-5 polynomial (relative error 1.1e-7) shifted by the
// integer part: x^s is within 3.4e-4 relative for s <= 255, far below one grey
// level (tests/sim/rig/office_render_accuracy_test.cpp checks the office render).
// EXACT_POWERS uses the built-in pow instead, for that test.
constexpr const char* kPowerGlsl = R"(
float Log2Approx(float x) {
  uint bits = floatBitsToUint(x);
  float exponent = float(int(bits >> 23) - 127);
  float m = uintBitsToFloat((bits & 0x007fffffu) | 0x3f800000u) - 1.0;  // [0, 1)
  float q = -0.025792345;
  q = q * m + 0.121472948;
  q = q * m - 0.277341646;
  q = q * m + 0.457158121;
  q = q * m - 0.71803359;
  q = q * m + 1.44253478;
  return exponent + m * q;
}

float Exp2Approx(float y) {
  y = max(y, -126.0);  // keeps the result a normal float
  float whole = floor(y);
  float f = y - whole;
  float p = 0.00189510729;
  p = p * f + 0.00894621467;
  p = p * f + 0.0558632827;
  p = p * f + 0.24014077;
  p = p * f + 0.69315462;
  p = p * f + 0.999999896;
  return intBitsToFloat(floatBitsToInt(p) + (int(whole) << 23));
}

// x^s for x in [0, 1] (a little above 1 from rounding is fine) and s >= 0; finite
// for every such input, also 0^0 (= 1).
float PowerOfUnit(float x, float s) {
#if EXACT_POWERS
  return pow(max(x, 1e-30), s);
#else
  return Exp2Approx(s * Log2Approx(max(x, 1e-30)));
#endif
}

vec3 PowerOfUnit(vec3 x, float s) {
  return vec3(PowerOfUnit(x.r, s), PowerOfUnit(x.g, s), PowerOfUnit(x.b, s));
}
)";

// The sensor (scene_geometry.hpp, Lighting): radiance x exposure fills the well in
// electrons, shot noise (sigma = sqrt(electrons), Gaussian at these counts) and read
// noise are added there, the gain scales signal and noise to the linear output,
// then the tone curve and rounding to 8 bits. The noise is a counter-based hash of
// (seed, pixel, channel), so it is the same for any rasterizer thread count or draw
// order. Irwin-Hall of four uniform bytes approximates a unit Gaussian closely enough.
constexpr const char* kSensorGlsl = R"(
uniform float u_exposure;
uniform float u_full_well_electrons;
uniform float u_gain_per_electron;  // gain / full well: electrons to linear output
uniform float u_read_noise_variance;  // read noise variance, electrons^2
uniform float u_inv_gamma;
uniform uint u_seed_key;

uint Hash32(uint x) {
  x ^= x >> 16; x *= 0x7feb352du;
  x ^= x >> 15; x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

float UnitNoise(uint key) {
  uint h = Hash32(key);
  // The four bytes summed as integers, two at a time in 16-bit halves (at most 510
  // each), then one signed conversion: the same exact sum as four unsigned
  // conversions and float adds, for fewer instructions in llvmpipe.
  uint pair_sums = (h & 0x00ff00ffu) + ((h >> 8) & 0x00ff00ffu);
  float sum = float(int((pair_sums & 0xffffu) + (pair_sums >> 16)));
  return (sum - 510.0) * (1.0 / 147.8);
}

vec3 SensorEncode(vec3 radiance, uvec2 pixel) {
  // Light beyond twice the well only saturates it harder; the cap keeps sqrt sane.
  vec3 electrons = clamp(radiance * u_exposure, 0.0, 2.0) * u_full_well_electrons;
#if NOISE
  uint key = Hash32(pixel.x ^ Hash32(pixel.y ^ u_seed_key)) * 3u;
  vec3 sigma_electrons = sqrt(electrons + u_read_noise_variance);
  electrons += sigma_electrons * vec3(UnitNoise(key), UnitNoise(key + 1u), UnitNoise(key + 2u));
#endif
  electrons = clamp(electrons, 0.0, u_full_well_electrons);  // the well clips after the noise
  vec3 linear = clamp(electrons * u_gain_per_electron, 0.0, 1.0);
  vec3 level = PowerOfUnit(linear, u_inv_gamma) * 255.0;
  return clamp(floor(level + 0.5), 0.0, 255.0) * (1.0 / 255.0);
}
)";

std::string Define(const char* name, int value) {
  return std::string("#define ") + name + " " + std::to_string(value) + "\n";
}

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

std::string GeometryFragment(bool textured) {
  // GLSL 4.00 for packUnorm*: they round exactly as GL stores a unorm target
  // channel, so the packed values equal what RGBA8 / RGBA16 targets held before.
  return std::string("#version 400 core\n") + Define("TEXTURED", textured) + R"(
in vec3 v_normal_W;
in vec2 v_uv;
in float v_depth_m;
flat in uint v_instance_id;
layout(location = 0) out uvec4 o_surface;
layout(location = 1) out uint o_instance_id;
layout(location = 2) out float o_depth_m;
uniform vec3 u_diffuse_rgb;
uniform sampler2D u_texture;
uniform uint u_material_index;
uniform float u_shininess_code;  // shininess / 255
void main() {
  vec3 albedo = u_diffuse_rgb;
#if TEXTURED
  albedo *= texture(u_texture, v_uv).rgb;
#endif
  // Interpolated normals are no longer than 1, so they fit [0, 1] after the shift;
  // the lighting pass normalizes.
  vec3 normal_code = v_normal_W * 0.5 + 0.5;
  // sqrt keeps 8-bit precision in the darks and is cheap to undo (x * x).
  o_surface = uvec4(floatBitsToUint(v_depth_m), packUnorm4x8(vec4(sqrt(albedo), u_shininess_code)),
                    packUnorm2x16(normal_code.xy),
                    (packUnorm2x16(vec2(normal_code.z, 0.0)) & 0xffffu) | (u_material_index << 16));
  o_instance_id = v_instance_id;
  o_depth_m = v_depth_m;
}
)";
}

std::string TileVertex() {
  return R"(#version 330 core
layout(location = 0) in vec2 a_window_px;  // a tile's centre (points) or corner (triangles)
uniform vec2 u_ndc_per_px;                 // 2 / viewport size
void main() { gl_Position = vec4(a_window_px * u_ndc_per_px - 1.0, 0.0, 1.0); }
)";
}

std::string LightingFragment(const LightingVariant& variant) {
  return std::string("#version 400 core\n") + Define("LAMP_COUNT", variant.lamp_count) +
         Define("SPOTS", variant.spots) + Define("GLOSSY", variant.glossy) +
         Define("SUN", variant.sun) + Define("SHADOWS", variant.shadows) +
         Define("NOISE", variant.noise) + Define("EXACT_POWERS", variant.exact_powers) +
         kPowerGlsl + kSensorGlsl + R"(
layout(location = 0) out vec4 o_rgb;

uniform usampler2D u_surface;  // the geometry pass's packed surface (shader_sources.hpp)
uniform sampler2D u_materials;  // per material: emissive rgb, specular

uniform vec4 u_intrinsics;  // fx, fy, cx, cy in pixels
uniform mat3 u_R_WC;
uniform vec3 u_camera_W;
uniform vec3 u_sky_rgb;

uniform vec3 u_ambient_rgb;
uniform vec3 u_sun_rgb;   // colour * intensity
uniform vec3 u_to_sun_W;  // unit vector towards the sun
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_shadow_from_world;  // world -> shadow texture coordinates
uniform float u_shadow_offset_m;   // normal offset against shadow acne

#if LAMP_COUNT > 0
uniform vec4 u_lamp_position_inv_range2[LAMP_COUNT];  // xyz position_W, w 1 / range_m^2
uniform vec4 u_lamp_axis_spot_start[LAMP_COUNT];  // xyz spot axis, w cos(outer angle); -3 = point
uniform vec4 u_lamp_rgb_spot_scale[LAMP_COUNT];   // rgb colour * intensity, w 1 / ramp width
#endif

// Adds lamp slot i's light at p_W; i is a constant after unrolling, so the lamp's
// uniforms are plain loads. Why no early returns: llvmpipe runs the whole body for
// every pixel block anyway and masks each write, so the clamps below (exactly 0
// beyond the range and from behind, adding exactly nothing) are cheaper.
void AddLamp(int i, vec3 p_W, vec3 n, vec3 to_eye, float shininess, inout vec3 irradiance,
             inout vec3 highlight) {
#if LAMP_COUNT > 0
  vec3 to_lamp = u_lamp_position_inv_range2[i].xyz - p_W;
  float d2 = dot(to_lamp, to_lamp);
  float r2 = d2 * u_lamp_position_inv_range2[i].w;
  float inv_d = inversesqrt(d2);
  vec3 l = to_lamp * inv_d;
  float lamp_cos = dot(n, l);
  float window = max(1.0 - r2 * r2, 0.0);  // 0 from the range on
  float falloff = window * window * min(inv_d * inv_d, 100.0);  // 1 / max(d2, 0.01)
#if SPOTS
  // smoothstep from the outer to the inner cone; exactly 1 for point lamps, which
  // is why groups of point lamps leave it out.
  float t = clamp((dot(-l, u_lamp_axis_spot_start[i].xyz) - u_lamp_axis_spot_start[i].w) *
                  u_lamp_rgb_spot_scale[i].w, 0.0, 1.0);
  falloff *= t * t * (3.0 - 2.0 * t);
#endif
  vec3 e = u_lamp_rgb_spot_scale[i].rgb * falloff;
  irradiance += e * max(lamp_cos, 0.0);
#if GLOSSY
  float blinn = PowerOfUnit(max(dot(n, normalize(l + to_eye)), 0.0), shininess);
  highlight += e * (lamp_cos > 0.0 ? blinn : 0.0);
#endif
#endif
}

vec3 Shade(ivec2 pixel, float depth_m, uvec4 surface) {
  // Window row j is image row v = j (the projection flips y), so the pixel is (u, v).
  vec3 p_C = depth_m * vec3((float(pixel.x) - u_intrinsics.z) / u_intrinsics.x,
                            (float(pixel.y) - u_intrinsics.w) / u_intrinsics.y, 1.0);
  vec3 p_W = u_R_WC * p_C + u_camera_W;
  vec3 to_eye = normalize(u_camera_W - p_W);
  // Degenerate (zero) normals from assets face the viewer instead of becoming NaN.
  vec3 n = vec3(unpackUnorm2x16(surface.z), unpackUnorm2x16(surface.w).x) * 2.0 - 1.0;
  n = dot(n, n) > 1e-6 ? normalize(n) : to_eye;
  // Assets are not consistently wound or closed: light the side we look at.
  if (dot(n, to_eye) < 0.0) n = -n;
  int material = int(surface.w >> 16);
  vec4 emissive_specular = texelFetch(u_materials, ivec2(material, 0), 0);
  vec4 albedo_shininess = unpackUnorm4x8(surface.y);
  float shininess = albedo_shininess.a * 255.0;

  // Matte pixels in glossy tiles compute a highlight too (llvmpipe would anyway)
  // and weigh it by their specular of 0: it is finite, so that adds exactly 0.
  vec3 irradiance = u_ambient_rgb;
  vec3 highlight = vec3(0.0);
#if SUN
  float sun_cos = dot(n, u_to_sun_W);
  float lit = 1.0;
#if SHADOWS
  vec4 s = u_shadow_from_world * vec4(p_W + n * u_shadow_offset_m, 1.0);
  lit = texture(u_shadow_map, s.xyz);
#endif
  irradiance += u_sun_rgb * (max(sun_cos, 0.0) * lit);
#if GLOSSY
  float sun_blinn = PowerOfUnit(max(dot(n, normalize(u_to_sun_W + to_eye)), 0.0), shininess);
  highlight += u_sun_rgb * (lit * (sun_cos > 0.0 ? sun_blinn : 0.0));
#endif
#endif
  // A constant trip count: the compiler unrolls it, slot order is summing order.
  for (int i = 0; i < LAMP_COUNT; ++i) {
    AddLamp(i, p_W, n, to_eye, shininess, irradiance, highlight);
  }
  vec3 albedo = albedo_shininess.rgb * albedo_shininess.rgb;
  return albedo * irradiance + emissive_specular.w * highlight + emissive_specular.rgb;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  // Drawn pixels have depth >= near_m > 0 and the target is cleared to 0, so depth
  // alone tells the sky apart (one fetch fewer than reading the id too).
  uvec4 surface = texelFetch(u_surface, pixel, 0);
  float depth_m = uintBitsToFloat(surface.x);
  vec3 radiance = depth_m > 0.0 ? Shade(pixel, depth_m, surface) : u_sky_rgb;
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
