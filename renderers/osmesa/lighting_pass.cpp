#include "renderers/osmesa/lighting_pass.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "renderers/osmesa/gl_program.hpp"
#include "renderers/osmesa/lamp_tile_groups.hpp"

namespace vireloc::render {
namespace {

// Texture units: the packed surface (RenderTargets::BeginLighting), then these.
constexpr int kSurfaceUnit = 0;
constexpr int kShadowUnit = 4;
constexpr int kMaterialTableUnit = 5;

// Uniform arrays of this many lamps still fit llvmpipe's constant buffer easily.
constexpr int kMaxLampSlots = 32;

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

std::uint32_t VariantKey(const shaders::LightingVariant& v) {
  return static_cast<std::uint32_t>(v.lamp_count) | (v.spots ? 1u << 8 : 0u) |
         (v.glossy ? 1u << 9 : 0u) | (v.sun ? 1u << 10 : 0u) | (v.shadows ? 1u << 11 : 0u) |
         (v.noise ? 1u << 12 : 0u) | (v.exact_powers ? 1u << 13 : 0u);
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

// A lamp slot's three shader vec4s (see the u_lamp_* uniforms). Why on the CPU: the
// shader evaluates the lamp at every pixel of its tiles, so 1 / range^2 and the spot
// ramp's start and 1 / width are computed once here instead of per pixel. A point
// lamp gets a ramp that is 1 for every cosine in [-1, 1] (start -3, scale 1).
struct LampSlot {
  std::array<float, 4> position_inv_range2, axis_spot_start, rgb_spot_scale;
  bool spot = false;
};

LampSlot MakeLampSlot(const Lamp& lamp) {
  const Eigen::Vector3f axis_W = lamp.direction_W.squaredNorm() > 0.0f
                                     ? Eigen::Vector3f(lamp.direction_W.normalized())
                                     : Eigen::Vector3f(0.0f, 0.0f, -1.0f);
  const bool spot = lamp.kind == LampKind::kSpot;
  const Eigen::Vector3f rgb = lamp.color_rgb * lamp.intensity;
  const float cos_outer = std::cos(lamp.cone_half_angle_rad);
  const float cos_inner = std::cos(kSpotInnerFraction * lamp.cone_half_angle_rad);
  const float spot_start = spot ? cos_outer : -3.0f;
  const float spot_scale = spot ? 1.0f / std::max(cos_inner - cos_outer, 1e-6f) : 1.0f;
  return LampSlot{{lamp.position_W.x(), lamp.position_W.y(), lamp.position_W.z(),
                   1.0f / (lamp.range_m * lamp.range_m)},
                  {axis_W.x(), axis_W.y(), axis_W.z(), spot_start},
                  {rgb.x(), rgb.y(), rgb.z(), spot_scale},
                  spot};
}

// Where one group's tiles sit in the frame's tile vertex buffer: whole tiles as
// points of side kLampTilePx (every 4 x 4 block fully covered, one primitive per
// tile), tiles cut by the image border as two triangles over their visible part.
struct GroupVertices {
  int first_point = 0, point_count = 0;
  int first_corner = 0, corner_count = 0;
};

void AddPartialTile(int x0, int y0, int x1, int y1, std::vector<float>& xy) {
  const float x[2] = {static_cast<float>(x0), static_cast<float>(x1)};
  const float y[2] = {static_cast<float>(y0), static_cast<float>(y1)};
  xy.insert(xy.end(), {x[0], y[0], x[1], y[0], x[1], y[1], x[0], y[0], x[1], y[1], x[0], y[1]});
}

// Window coordinates (x, y pairs) of every group's points then corners.
std::vector<GroupVertices> TileVertices(const std::vector<LampTileGroup>& groups,
                                        const LampTiles& tiles, int width_px, int height_px,
                                        std::vector<float>& xy) {
  std::vector<GroupVertices> ranges(groups.size());
  std::vector<int> partial;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    ranges[g].first_point = static_cast<int>(xy.size() / 2);
    partial.clear();
    for (int t : groups[g].tiles) {
      const int x0 = (t % tiles.tiles_x) * kLampTilePx, y0 = (t / tiles.tiles_x) * kLampTilePx;
      if (x0 + kLampTilePx > width_px || y0 + kLampTilePx > height_px) {
        partial.push_back(t);
        continue;
      }
      xy.insert(xy.end(), {x0 + 0.5f * kLampTilePx, y0 + 0.5f * kLampTilePx});
    }
    ranges[g].point_count = static_cast<int>(xy.size() / 2) - ranges[g].first_point;
    ranges[g].first_corner = static_cast<int>(xy.size() / 2);
    for (int t : partial) {
      const int x0 = (t % tiles.tiles_x) * kLampTilePx, y0 = (t / tiles.tiles_x) * kLampTilePx;
      AddPartialTile(x0, y0, std::min(x0 + kLampTilePx, width_px),
                     std::min(y0 + kLampTilePx, height_px), xy);
    }
    ranges[g].corner_count = static_cast<int>(xy.size() / 2) - ranges[g].first_corner;
  }
  return ranges;
}

// Uploads one group's lamps into slots 0..n-1 of the current program, in the order
// the tile list gives them (which is the order they are summed).
void SetGroupLamps(int position_location, int axis_location, int rgb_location,
                   const std::vector<LampSlot>& slots, const LampTileGroup& group) {
  if (group.slots.empty()) return;
  std::vector<float> position, axis, rgb;
  for (std::int32_t k : group.slots) {
    const LampSlot& slot = slots[k];
    position.insert(position.end(), slot.position_inv_range2.begin(),
                    slot.position_inv_range2.end());
    axis.insert(axis.end(), slot.axis_spot_start.begin(), slot.axis_spot_start.end());
    rgb.insert(rgb.end(), slot.rgb_spot_scale.begin(), slot.rgb_spot_scale.end());
  }
  const auto count = static_cast<GLsizei>(group.slots.size());
  glUniform4fv(position_location, count, position.data());
  glUniform4fv(axis_location, count, axis.data());
  glUniform4fv(rgb_location, count, rgb.data());
}

}  // namespace

struct LightingPass::FrameState {
  Eigen::Vector4f intrinsics;  // fx, fy, cx, cy
  Eigen::Matrix3f R_WC;
  Eigen::Vector3f camera_W, sky_rgb, ambient_rgb, sun_rgb, to_sun_W;
  Eigen::Matrix4f shadow_from_world;
  float shadow_offset_m = 0.0f, exposure = 1.0f, full_well_electrons = 1.0f,
        gain_per_electron = 1.0f, read_noise_variance = 0.0f;
  std::uint32_t seed_key = 0;
  Eigen::Vector2f ndc_per_px;
  shaders::LightingVariant variant;  // sun, shadows, noise; lamps are per group
};

Result<LightingPass::Program> LightingPass::BuildProgram(const shaders::LightingVariant& variant) {
  Result<std::uint32_t> built =
      BuildGlProgram("lighting", shaders::TileVertex(), shaders::LightingFragment(variant));
  if (!built.ok()) return built.status();
  Program program;
  program.name = *built;
  const auto at = [&](const char* name) { return UniformLocation(program.name, name); };
  Locations& l = program.at;
  l.intrinsics = at("u_intrinsics");
  l.R_WC = at("u_R_WC");
  l.camera_W = at("u_camera_W");
  l.sky_rgb = at("u_sky_rgb");
  l.ndc_per_px = at("u_ndc_per_px");
  l.ambient_rgb = at("u_ambient_rgb");
  l.sun_rgb = at("u_sun_rgb");
  l.to_sun_W = at("u_to_sun_W");
  l.shadow_from_world = at("u_shadow_from_world");
  l.shadow_offset_m = at("u_shadow_offset_m");
  l.lamp_position_inv_range2 = at("u_lamp_position_inv_range2");
  l.lamp_axis_spot_start = at("u_lamp_axis_spot_start");
  l.lamp_rgb_spot_scale = at("u_lamp_rgb_spot_scale");
  l.exposure = at("u_exposure");
  l.full_well_electrons = at("u_full_well_electrons");
  l.gain_per_electron = at("u_gain_per_electron");
  l.read_noise_variance = at("u_read_noise_variance");
  l.inv_gamma = at("u_inv_gamma");
  l.seed_key = at("u_seed_key");
  glUseProgram(program.name);
  glUniform1i(at("u_surface"), kSurfaceUnit);
  glUniform1i(at("u_shadow_map"), kShadowUnit);
  glUniform1i(at("u_materials"), kMaterialTableUnit);
  glUseProgram(0);
  return program;
}

Result<LightingPass> LightingPass::Create(const std::vector<Material>& materials, int max_lamps,
                                          float output_gamma, bool exact_powers) {
  if (!(output_gamma > 0.0f) || !std::isfinite(output_gamma)) {
    return Status::Error("options.output_gamma = " + std::to_string(output_gamma) +
                         ": must be finite and > 0");
  }
  if (max_lamps > kMaxLampSlots) {
    return Status::Error("max_lamps = " + std::to_string(max_lamps) + ": must be <= " +
                         std::to_string(kMaxLampSlots) + " (the shader's lamp slots)");
  }
  if (materials.size() > 16384) {
    return Status::Error("materials.size() = " + std::to_string(materials.size()) +
                         ": must be <= 16384 (the material table is one texture row)");
  }
  const shaders::LightingVariant costliest{max_lamps, true, true, true, true, true, exact_powers};
  Result<Program> program = BuildProgram(costliest);
  if (!program.ok()) return program.status();
  LightingPass pass;
  pass.inv_gamma_ = 1.0f / output_gamma;
  pass.exact_powers_ = exact_powers;
  pass.programs_[VariantKey(costliest)] = *program;
  pass.material_table_ = UploadMaterialTable(materials);
  GLuint vertex_array = 0, vertex_buffer = 0;
  glGenVertexArrays(1, &vertex_array);
  glGenBuffers(1, &vertex_buffer);
  glBindVertexArray(vertex_array);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  pass.tile_vertex_array_ = vertex_array;
  pass.tile_vertex_buffer_ = vertex_buffer;
  if (const std::string error = PendingGlError(); !error.empty()) {
    return Status::Error("setting up the lighting pass failed: " + error);
  }
  return pass;
}

LightingPass::Program& LightingPass::ProgramFor(const shaders::LightingVariant& variant) {
  const std::uint32_t key = VariantKey(variant);
  auto found = programs_.find(key);
  if (found != programs_.end()) return found->second;
  // Create built the costliest variant from the same source, so this one builds
  // too; a failure here is a bug in the shader text, not bad input.
  Result<Program> program = BuildProgram(variant);
  if (!program.ok()) std::abort();
  return programs_.emplace(key, *program).first->second;
}

LightingPass::FrameState LightingPass::MakeFrameState(const SunShadowMap& shadow_map,
                                                     const PinholeModel& pinhole,
                                                     const Eigen::Isometry3d& X_WC,
                                                     const Lighting& lighting,
                                                     std::uint64_t noise_seed) const {
  FrameState frame;
  frame.intrinsics = Eigen::Vector4d(pinhole.fx_px, pinhole.fy_px, pinhole.cx_px, pinhole.cy_px)
                         .cast<float>();
  frame.R_WC = X_WC.linear().cast<float>();
  frame.camera_W = X_WC.translation().cast<float>();
  frame.sky_rgb = lighting.sky_rgb;
  frame.ambient_rgb = lighting.ambient_rgb;
  const bool sun_on = lighting.sun_enabled && lighting.sun_intensity > 0.0f &&
                      lighting.sun_direction_W.squaredNorm() > 0.0f;
  frame.sun_rgb = sun_on ? Eigen::Vector3f(lighting.sun_color_rgb * lighting.sun_intensity)
                         : Eigen::Vector3f::Zero();
  frame.to_sun_W = sun_on ? Eigen::Vector3f(-lighting.sun_direction_W.normalized())
                          : Eigen::Vector3f::UnitZ();
  frame.shadow_from_world = shadow_map.texture_from_world().cast<float>();
  frame.shadow_offset_m = static_cast<float>(1.5 * shadow_map.texel_m());
  // Non-finite or negative settings would turn every pixel into NaN: read them as 0
  // (black), and a well of less than one electron as one.
  const auto non_negative = [](float v) { return std::isfinite(v) ? std::max(0.0f, v) : 0.0f; };
  frame.exposure = non_negative(lighting.exposure);
  frame.full_well_electrons = std::max(1.0f, non_negative(lighting.full_well_electrons));
  frame.gain_per_electron = non_negative(lighting.gain) / frame.full_well_electrons;
  const float read_noise_electrons = non_negative(lighting.read_noise_electrons);
  frame.read_noise_variance = read_noise_electrons * read_noise_electrons;
  frame.seed_key = SeedKey(noise_seed);
  frame.ndc_per_px = Eigen::Vector2f(2.0f / pinhole.width_px, 2.0f / pinhole.height_px);
  // A sun of zero colour adds exactly nothing, like no sun.
  frame.variant.sun = sun_on && frame.sun_rgb != Eigen::Vector3f::Zero();
  frame.variant.shadows = frame.variant.sun && lighting.sun_shadows;
  frame.variant.noise = lighting.sensor_noise;
  frame.variant.exact_powers = exact_powers_;
  return frame;
}

void LightingPass::SetFrameUniforms(const Program& program, const FrameState& frame) const {
  const Locations& at = program.at;
  glUniform4fv(at.intrinsics, 1, frame.intrinsics.data());
  glUniformMatrix3fv(at.R_WC, 1, GL_FALSE, frame.R_WC.data());
  SetVector3(at.camera_W, frame.camera_W);
  SetVector3(at.sky_rgb, frame.sky_rgb);
  glUniform2fv(at.ndc_per_px, 1, frame.ndc_per_px.data());
  SetVector3(at.ambient_rgb, frame.ambient_rgb);
  SetVector3(at.sun_rgb, frame.sun_rgb);
  SetVector3(at.to_sun_W, frame.to_sun_W);
  glUniformMatrix4fv(at.shadow_from_world, 1, GL_FALSE, frame.shadow_from_world.data());
  glUniform1f(at.shadow_offset_m, frame.shadow_offset_m);
  glUniform1f(at.exposure, frame.exposure);
  glUniform1f(at.full_well_electrons, frame.full_well_electrons);
  glUniform1f(at.gain_per_electron, frame.gain_per_electron);
  glUniform1f(at.read_noise_variance, frame.read_noise_variance);
  glUniform1f(at.inv_gamma, inv_gamma_);
  glUniform1ui(at.seed_key, frame.seed_key);
}

const LightingPass::Locations& LightingPass::UseGroupProgram(const FrameState& frame,
                                                             const LampTileGroup& group,
                                                             bool spots) {
  shaders::LightingVariant variant = frame.variant;
  variant.lamp_count = static_cast<int>(group.slots.size());
  variant.glossy = group.glossy;
  variant.spots = spots;
  Program& program = ProgramFor(variant);
  glUseProgram(program.name);
  if (program.frame != frame_count_) {  // uniforms stay with a program across draws
    SetFrameUniforms(program, frame);
    program.frame = frame_count_;
  }
  return program.at;
}

void LightingPass::BindFrameTextures(const SunShadowMap& shadow_map) const {
  glActiveTexture(GL_TEXTURE0 + kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_map.depth_texture());
  glActiveTexture(GL_TEXTURE0 + kMaterialTableUnit);
  glBindTexture(GL_TEXTURE_2D, material_table_);
}

int LightingPass::Draw(const RenderTargets& targets, const SunShadowMap& shadow_map,
                       const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC,
                       const Lighting& lighting, const std::vector<int>& lamps,
                       const LampTiles& tiles, std::uint64_t noise_seed) {
  ++frame_count_;
  const FrameState frame = MakeFrameState(shadow_map, pinhole, X_WC, lighting, noise_seed);
  std::vector<LampSlot> slots;
  for (int index : lamps) slots.push_back(MakeLampSlot(lighting.lamps[index]));
  const std::vector<LampTileGroup> groups = GroupLampTiles(tiles);
  std::vector<float> xy;
  const std::vector<GroupVertices> ranges =
      TileVertices(groups, tiles, pinhole.width_px, pinhole.height_px, xy);

  targets.BeginLighting(kSurfaceUnit);
  BindFrameTextures(shadow_map);
  glBindVertexArray(tile_vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, tile_vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xy.size() * sizeof(float)), xy.data(),
               GL_STREAM_DRAW);
  glDisable(GL_DEPTH_TEST);
  glPointSize(static_cast<float>(kLampTilePx));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const bool spots = std::any_of(groups[g].slots.begin(), groups[g].slots.end(),
                                   [&](std::int32_t k) { return slots[k].spot; });
    const Locations& at = UseGroupProgram(frame, groups[g], spots);
    SetGroupLamps(at.lamp_position_inv_range2, at.lamp_axis_spot_start, at.lamp_rgb_spot_scale,
                  slots, groups[g]);
    if (ranges[g].point_count > 0) {
      glDrawArrays(GL_POINTS, ranges[g].first_point, ranges[g].point_count);
    }
    if (ranges[g].corner_count > 0) {
      glDrawArrays(GL_TRIANGLES, ranges[g].first_corner, ranges[g].corner_count);
    }
  }
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
  return static_cast<int>(groups.size());
}

}  // namespace vireloc::render
