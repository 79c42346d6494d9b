#include "renderers/osmesa/lit_pass.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "renderers/osmesa/camera_matrices.hpp"
#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render {
namespace {

// Texture units: 0 the material's texture, 1 the sun shadow map.
constexpr int kMaterialTextureUnit = 0;
constexpr int kShadowTextureUnit = 1;

// Spots fade from full light at this fraction of the cone half angle to none at it.
constexpr float kSpotInnerFraction = 0.8f;

// 64-bit seed -> 32-bit key for the shader's per-pixel hash (splitmix64 finalizer).
std::uint32_t SeedKey(std::uint64_t seed) {
  seed += 0x9e3779b97f4a7c15ull;
  seed = (seed ^ (seed >> 30)) * 0xbf58476d1ce4e5b9ull;
  seed = (seed ^ (seed >> 27)) * 0x94d049bb133111ebull;
  seed ^= seed >> 31;
  return static_cast<std::uint32_t>(seed ^ (seed >> 32));
}

void SetVector3(int location, const Eigen::Vector3f& v) {
  glUniform3f(location, v.x(), v.y(), v.z());
}

}  // namespace

Result<LitPass> LitPass::Create(int max_lamps, float output_gamma) {
  if (!(output_gamma > 0.0f) || !std::isfinite(output_gamma)) {
    return Status::Error("options.output_gamma = " + std::to_string(output_gamma) +
                         ": must be finite and > 0");
  }
  LitPass pass;
  pass.max_lamps_ = max_lamps;
  pass.inv_gamma_ = 1.0f / output_gamma;
  Result<std::uint32_t> lit =
      BuildGlProgram("lit", shaders::LitVertex(), shaders::LitFragment(max_lamps));
  if (!lit.ok()) return lit.status();
  Result<std::uint32_t> sky = BuildGlProgram("sky", shaders::SkyVertex(), shaders::SkyFragment());
  if (!sky.ok()) return sky.status();
  pass.lit_program_ = *lit;
  pass.sky_program_ = *sky;

  const auto at = [&](const char* name) { return UniformLocation(pass.lit_program_, name); };
  Locations& l = pass.lit_;
  l.clip_from_world = at("u_clip_from_world");
  l.camera_W = at("u_camera_W");
  l.diffuse_rgb = at("u_diffuse_rgb");
  l.emissive_rgb = at("u_emissive_rgb");
  l.specular = at("u_specular");
  l.shininess = at("u_shininess");
  l.textured = at("u_textured");
  l.texture = at("u_texture");
  l.ambient_rgb = at("u_ambient_rgb");
  l.sun_rgb = at("u_sun_rgb");
  l.to_sun_W = at("u_to_sun_W");
  l.shadows = at("u_shadows");
  l.shadow_map = at("u_shadow_map");
  l.shadow_from_world = at("u_shadow_from_world");
  l.shadow_offset_m = at("u_shadow_offset_m");
  l.lamp_count = at("u_lamp_count");
  l.lamp_position_range = at("u_lamp_position_range");
  l.lamp_axis_cos_outer = at("u_lamp_axis_cos_outer");
  l.lamp_rgb_cos_inner = at("u_lamp_rgb_cos_inner");
  const auto sensor_of = [](std::uint32_t program) {
    SensorLocations s;
    s.exposure_gain = UniformLocation(program, "u_exposure_gain");
    s.inv_gamma = UniformLocation(program, "u_inv_gamma");
    s.noise_levels = UniformLocation(program, "u_noise_levels");
    s.seed_key = UniformLocation(program, "u_seed_key");
    return s;
  };
  l.sensor = sensor_of(pass.lit_program_);
  pass.sky_sensor_ = sensor_of(pass.sky_program_);
  pass.sky_rgb_location_ = UniformLocation(pass.sky_program_, "u_sky_rgb");

  glUseProgram(pass.lit_program_);
  glUniform1i(l.texture, kMaterialTextureUnit);
  glUniform1i(l.shadow_map, kShadowTextureUnit);
  glUseProgram(0);
  GLuint vertex_array = 0;
  glGenVertexArrays(1, &vertex_array);  // core profile: drawing needs some VAO bound
  pass.empty_vertex_array_ = vertex_array;
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("setting up the lit pass failed: " + error);
  }
  return pass;
}

void LitPass::SetSensorUniforms(const SensorLocations& at, const Lighting& lighting,
                                std::uint64_t noise_seed) const {
  glUniform1f(at.exposure_gain, lighting.exposure * lighting.gain);
  glUniform1f(at.inv_gamma, inv_gamma_);
  glUniform1f(at.noise_levels, std::max(0.0f, lighting.gain * lighting.noise_sigma));
  glUniform1ui(at.seed_key, SeedKey(noise_seed));
}

void LitPass::SetLightingUniforms(const SunShadowMap& shadow_map, const Eigen::Isometry3d& X_WC,
                                  const Lighting& lighting, const std::vector<int>& lamps) const {
  SetVector3(lit_.camera_W, X_WC.translation().cast<float>());
  SetVector3(lit_.ambient_rgb, lighting.ambient_rgb);
  const bool sun_on = lighting.sun_enabled && lighting.sun_intensity > 0.0f &&
                      lighting.sun_direction_W.squaredNorm() > 0.0f;
  SetVector3(lit_.sun_rgb, sun_on ? Eigen::Vector3f(lighting.sun_color_rgb *
                                                    lighting.sun_intensity)
                                  : Eigen::Vector3f::Zero());
  SetVector3(lit_.to_sun_W, sun_on ? Eigen::Vector3f(-lighting.sun_direction_W.normalized())
                                   : Eigen::Vector3f::UnitZ());
  glUniform1i(lit_.shadows, sun_on && lighting.sun_shadows ? 1 : 0);
  const Eigen::Matrix4f shadow_from_world = ToFloat(shadow_map.texture_from_world());
  glUniformMatrix4fv(lit_.shadow_from_world, 1, GL_FALSE, shadow_from_world.data());
  glUniform1f(lit_.shadow_offset_m, static_cast<float>(1.5 * shadow_map.texel_m()));
  glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_map.depth_texture());

  std::vector<float> position_range, axis_cos_outer, rgb_cos_inner;
  for (int index : lamps) {
    const Lamp& lamp = lighting.lamps[index];
    const Eigen::Vector3f axis_W = lamp.direction_W.squaredNorm() > 0.0f
                                       ? Eigen::Vector3f(lamp.direction_W.normalized())
                                       : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
    const bool spot = lamp.kind == LampKind::kSpot;
    const Eigen::Vector3f rgb = lamp.color_rgb * lamp.intensity;
    position_range.insert(position_range.end(), {lamp.position_W.x(), lamp.position_W.y(),
                                                 lamp.position_W.z(), lamp.range_m});
    axis_cos_outer.insert(axis_cos_outer.end(),
                          {axis_W.x(), axis_W.y(), axis_W.z(),
                           spot ? std::cos(lamp.cone_half_angle_rad) : -2.0f});
    rgb_cos_inner.insert(rgb_cos_inner.end(),
                         {rgb.x(), rgb.y(), rgb.z(),
                          std::cos(kSpotInnerFraction * lamp.cone_half_angle_rad)});
  }
  const auto count = static_cast<GLsizei>(lamps.size());
  glUniform1i(lit_.lamp_count, count);
  if (count > 0) {
    glUniform4fv(lit_.lamp_position_range, count, position_range.data());
    glUniform4fv(lit_.lamp_axis_cos_outer, count, axis_cos_outer.data());
    glUniform4fv(lit_.lamp_rgb_cos_inner, count, rgb_cos_inner.data());
  }
}

void LitPass::Draw(const GpuScene& scene, const SunShadowMap& shadow_map,
                   const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC,
                   const Lighting& lighting, const std::vector<int>& lamps,
                   std::uint64_t noise_seed) const {
  glUseProgram(lit_program_);
  const Eigen::Matrix4f clip_from_world = ToFloat(ClipFromWorld(pinhole, X_WC));
  glUniformMatrix4fv(lit_.clip_from_world, 1, GL_FALSE, clip_from_world.data());
  SetLightingUniforms(shadow_map, X_WC, lighting, lamps);
  SetSensorUniforms(lit_.sensor, lighting, noise_seed);

  glActiveTexture(GL_TEXTURE0 + kMaterialTextureUnit);
  scene.Bind();
  for (const GpuBatch& batch : scene.batches()) {
    const Material& material = scene.materials()[batch.material];
    SetVector3(lit_.diffuse_rgb, material.diffuse_rgb);
    SetVector3(lit_.emissive_rgb, material.emissive_rgb);
    glUniform1f(lit_.specular, material.specular);
    glUniform1f(lit_.shininess, std::max(1.0f, material.shininess));
    glUniform1i(lit_.textured, batch.texture != 0 ? 1 : 0);
    if (batch.texture != 0) glBindTexture(GL_TEXTURE_2D, batch.texture);
    scene.Draw(batch);
  }
  DrawSky(lighting, noise_seed);
}

void LitPass::DrawSky(const Lighting& lighting, std::uint64_t noise_seed) const {
  glUseProgram(sky_program_);
  SetVector3(sky_rgb_location_, lighting.sky_rgb);
  SetSensorUniforms(sky_sensor_, lighting, noise_seed);
  // Passes only where the depth buffer still holds the cleared far value.
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace vireloc::render
