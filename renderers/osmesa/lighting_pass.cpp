#include "renderers/osmesa/lighting_pass.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/shader_sources.hpp"

namespace vireloc::render {
namespace {

// Texture units: the G-buffer takes 0-3 (RenderTargets::BeginLighting), then these.
constexpr int kGBufferFirstUnit = 0;
constexpr int kShadowUnit = 4;
constexpr int kMaterialTableUnit = 5;
constexpr int kLampTilesUnit = 6;

// The lamp mask texel has one bit per shader lamp slot.
constexpr int kLampMaskBits = 32;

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

// One texel per material: emissive rgb and specular.
GLuint UploadMaterialTable(const std::vector<Material>& materials) {
  const int count = std::max<int>(1, static_cast<int>(materials.size()));
  std::vector<float> texels(static_cast<std::size_t>(count) * 4, 0.0f);
  for (int m = 0; m < static_cast<int>(materials.size()); ++m) {
    const Material& material = materials[m];
    float* row0 = &texels[static_cast<std::size_t>(m) * 4];
    row0[0] = material.emissive_rgb.x();
    row0[1] = material.emissive_rgb.y();
    row0[2] = material.emissive_rgb.z();
    row0[3] = material.specular;
  }
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, count, 1, 0, GL_RGBA, GL_FLOAT, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  return name;
}

}  // namespace

Result<LightingPass> LightingPass::Create(const std::vector<Material>& materials, int max_lamps,
                                          float output_gamma) {
  if (!(output_gamma > 0.0f) || !std::isfinite(output_gamma)) {
    return Status::Error("options.output_gamma = " + std::to_string(output_gamma) +
                         ": must be finite and > 0");
  }
  if (max_lamps > kLampMaskBits) {
    return Status::Error("max_lamps = " + std::to_string(max_lamps) + ": must be <= " +
                         std::to_string(kLampMaskBits) + " (one bit per lamp in a tile mask)");
  }
  if (materials.size() > 16384) {
    return Status::Error("materials.size() = " + std::to_string(materials.size()) +
                         ": must be <= 16384 (the material table is one texture row)");
  }
  Result<std::uint32_t> program =
      BuildGlProgram("lighting", shaders::ScreenVertex(),
                     shaders::LightingFragment(max_lamps, kLampTilePx));
  if (!program.ok()) return program.status();
  LightingPass pass;
  pass.inv_gamma_ = 1.0f / output_gamma;
  pass.program_ = *program;
  const auto at = [&](const char* name) { return UniformLocation(pass.program_, name); };
  Locations& l = pass.at_;
  l.intrinsics = at("u_intrinsics");
  l.R_WC = at("u_R_WC");
  l.camera_W = at("u_camera_W");
  l.sky_rgb = at("u_sky_rgb");
  l.ambient_rgb = at("u_ambient_rgb");
  l.sun_rgb = at("u_sun_rgb");
  l.to_sun_W = at("u_to_sun_W");
  l.shadows = at("u_shadows");
  l.shadow_from_world = at("u_shadow_from_world");
  l.shadow_offset_m = at("u_shadow_offset_m");
  l.lamp_position_inv_range2 = at("u_lamp_position_inv_range2");
  l.lamp_axis_spot_start = at("u_lamp_axis_spot_start");
  l.lamp_rgb_spot_scale = at("u_lamp_rgb_spot_scale");
  l.exposure_gain = at("u_exposure_gain");
  l.inv_gamma = at("u_inv_gamma");
  l.noise_levels = at("u_noise_levels");
  l.seed_key = at("u_seed_key");

  glUseProgram(pass.program_);
  glUniform1i(at("u_albedo"), kGBufferFirstUnit + 0);
  glUniform1i(at("u_normal_material"), kGBufferFirstUnit + 1);
  glUniform1i(at("u_depth_m"), kGBufferFirstUnit + 2);
  glUniform1i(at("u_shadow_map"), kShadowUnit);
  glUniform1i(at("u_materials"), kMaterialTableUnit);
  glUniform1i(at("u_lamp_tiles"), kLampTilesUnit);
  glUseProgram(0);
  pass.material_table_ = UploadMaterialTable(materials);
  GLuint lamp_tiles = 0;
  glGenTextures(1, &lamp_tiles);
  glBindTexture(GL_TEXTURE_2D, lamp_tiles);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  pass.lamp_tiles_ = lamp_tiles;
  GLuint vertex_array = 0;
  glGenVertexArrays(1, &vertex_array);  // core profile: drawing needs some VAO bound
  pass.empty_vertex_array_ = vertex_array;
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("setting up the lighting pass failed: " + error);
  }
  return pass;
}

void LightingPass::SetSunUniforms(const SunShadowMap& shadow_map,
                                  const Lighting& lighting) const {
  const bool sun_on = lighting.sun_enabled && lighting.sun_intensity > 0.0f &&
                      lighting.sun_direction_W.squaredNorm() > 0.0f;
  SetVector3(at_.sun_rgb, sun_on ? Eigen::Vector3f(lighting.sun_color_rgb *
                                                   lighting.sun_intensity)
                                 : Eigen::Vector3f::Zero());
  SetVector3(at_.to_sun_W, sun_on ? Eigen::Vector3f(-lighting.sun_direction_W.normalized())
                                  : Eigen::Vector3f::UnitZ());
  glUniform1i(at_.shadows, sun_on && lighting.sun_shadows ? 1 : 0);
  const Eigen::Matrix4f shadow_from_world = shadow_map.texture_from_world().cast<float>();
  glUniformMatrix4fv(at_.shadow_from_world, 1, GL_FALSE, shadow_from_world.data());
  glUniform1f(at_.shadow_offset_m, static_cast<float>(1.5 * shadow_map.texel_m()));
  glActiveTexture(GL_TEXTURE0 + kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_map.depth_texture());
}

void LightingPass::SetLampUniforms(const Lighting& lighting,
                                   const std::vector<int>& lamps) const {
  // Why per-lamp constants: the shader evaluates every listed lamp at every pixel,
  // so 1 / range^2 and the spot ramp's start and 1 / width are computed here once
  // instead of as divisions per pixel. A point lamp gets a ramp that is 1 for every
  // cosine in [-1, 1] (start -3, scale 1), so the shader needs no per-kind branch.
  std::vector<float> position_inv_range2, axis_spot_start, rgb_spot_scale;
  for (int index : lamps) {
    const Lamp& lamp = lighting.lamps[index];
    const Eigen::Vector3f axis_W = lamp.direction_W.squaredNorm() > 0.0f
                                       ? Eigen::Vector3f(lamp.direction_W.normalized())
                                       : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
    const bool spot = lamp.kind == LampKind::kSpot;
    const Eigen::Vector3f rgb = lamp.color_rgb * lamp.intensity;
    const float cos_outer = std::cos(lamp.cone_half_angle_rad);
    const float cos_inner = std::cos(kSpotInnerFraction * lamp.cone_half_angle_rad);
    const float spot_start = spot ? cos_outer : -3.0f;
    const float spot_scale = spot ? 1.0f / std::max(cos_inner - cos_outer, 1e-6f) : 1.0f;
    position_inv_range2.insert(position_inv_range2.end(),
                               {lamp.position_W.x(), lamp.position_W.y(), lamp.position_W.z(),
                                1.0f / (lamp.range_m * lamp.range_m)});
    axis_spot_start.insert(axis_spot_start.end(), {axis_W.x(), axis_W.y(), axis_W.z(), spot_start});
    rgb_spot_scale.insert(rgb_spot_scale.end(), {rgb.x(), rgb.y(), rgb.z(), spot_scale});
  }
  const auto count = static_cast<GLsizei>(lamps.size());
  if (count > 0) {
    glUniform4fv(at_.lamp_position_inv_range2, count, position_inv_range2.data());
    glUniform4fv(at_.lamp_axis_spot_start, count, axis_spot_start.data());
    glUniform4fv(at_.lamp_rgb_spot_scale, count, rgb_spot_scale.data());
  }
}

void LightingPass::UploadLampTiles(const LampTiles& tiles) const {
  // Why a mask: the shader used to fetch the count and then one texel per listed
  // lamp; one 32-bit mask per tile (bit k = slot k) is a single fetch per pixel, and
  // walking its set bits from the lowest visits the same slots in the same order.
  // The second channel is the tile's glossy flag.
  static_assert(kLampMaskBits == 32, "one bit per lamp slot in a 32-bit texel");
  const std::size_t tile_count = static_cast<std::size_t>(tiles.tiles_x) * tiles.tiles_y;
  std::vector<std::uint32_t> texels(tile_count * 2, 0u);
  for (std::size_t t = 0; t < tile_count; ++t) {
    const std::int32_t* entry = &tiles.entries[t * tiles.stride];
    for (int k = 0; k < entry[0]; ++k) texels[2 * t] |= 1u << entry[1 + k];
    texels[2 * t + 1] = tiles.glossy.empty() ? 0u : tiles.glossy[t];
  }
  glActiveTexture(GL_TEXTURE0 + kLampTilesUnit);
  glBindTexture(GL_TEXTURE_2D, lamp_tiles_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32UI, tiles.tiles_x, tiles.tiles_y, 0, GL_RG_INTEGER,
               GL_UNSIGNED_INT, texels.data());
}

void LightingPass::Draw(const RenderTargets& targets, const SunShadowMap& shadow_map,
                        const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC,
                        const Lighting& lighting, const std::vector<int>& lamps,
                        const LampTiles& tiles, std::uint64_t noise_seed) const {
  targets.BeginLighting(kGBufferFirstUnit);
  glUseProgram(program_);
  glUniform4f(at_.intrinsics, static_cast<float>(pinhole.fx_px),
              static_cast<float>(pinhole.fy_px), static_cast<float>(pinhole.cx_px),
              static_cast<float>(pinhole.cy_px));
  const Eigen::Matrix3f R_WC = X_WC.linear().cast<float>();
  glUniformMatrix3fv(at_.R_WC, 1, GL_FALSE, R_WC.data());
  SetVector3(at_.camera_W, X_WC.translation().cast<float>());
  SetVector3(at_.sky_rgb, lighting.sky_rgb);
  SetVector3(at_.ambient_rgb, lighting.ambient_rgb);
  SetSunUniforms(shadow_map, lighting);
  SetLampUniforms(lighting, lamps);
  glUniform1f(at_.exposure_gain, lighting.exposure * lighting.gain);
  glUniform1f(at_.inv_gamma, inv_gamma_);
  glUniform1f(at_.noise_levels, std::max(0.0f, lighting.gain * lighting.noise_sigma));
  glUniform1ui(at_.seed_key, SeedKey(noise_seed));
  glActiveTexture(GL_TEXTURE0 + kMaterialTableUnit);
  glBindTexture(GL_TEXTURE_2D, material_table_);
  UploadLampTiles(tiles);

  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(empty_vertex_array_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace vireloc::render
