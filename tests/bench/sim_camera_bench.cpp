// Camera throughput on the office: our OsmesaCamera (one MRT pass for RGB + ids +
// depth, per-pixel lamps, sensor model, readback of all three) against the fair
// baseline, a bare OSMesa loop (minimal shader, same image size, glFinish) drawing
// only the meshes inside the view frustum, as the camera does
// (renderers/osmesa/raw_render_baseline.hpp). Product and baseline frames alternate,
// eight views round the room, 104 rounds; medians of wall and process CPU time.
// camera_to_raw_culled_ratio = baseline ms / camera ms (1 = as fast as the bare loop;
// no target). The unculled loop and ids + depth alone are informative. One JSON
// object per line on stdout; progress goes to stderr.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "renderers/osmesa/osmesa_camera.hpp"
#include "renderers/osmesa/raw_render_baseline.hpp"
#include "sim/world/world.hpp"
#include "vireloc/units.hpp"

namespace {

using namespace vireloc::render;

constexpr int kViews = 8;  // the camera turns through these yaws while being timed
constexpr int kRepeats = 13 * kViews;  // rounds: every view equally often
using vireloc::kPi;

// A deterministic value-noise photograph stand-in: blotches at several scales.
Texture NoiseTexture(int size_px, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  Texture texture;
  texture.width_px = texture.height_px = size_px;
  texture.rgb.resize(static_cast<std::size_t>(size_px) * size_px * 3);
  const int cells = 16;
  std::vector<int> lattice(cells * cells * 3);
  for (int& value : lattice) value = byte(rng);
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      const int cx = x * cells / size_px, cy = y * cells / size_px;
      for (int c = 0; c < 3; ++c) {
        const int coarse = lattice[(cy * cells + cx) * 3 + c];
        texture.rgb[(static_cast<std::size_t>(y) * size_px + x) * 3 + c] =
            static_cast<std::uint8_t>((coarse * 3 + byte(rng)) / 4);
      }
    }
  }
  return texture;
}

void AddQuad(SceneGeometry& scene, const Eigen::Vector3f& corner, const Eigen::Vector3f& u,
             const Eigen::Vector3f& v, float uv_scale, int material, std::uint32_t id) {
  Mesh mesh;
  mesh.positions_W = {corner, corner + u, corner + u + v, corner + v};
  const Eigen::Vector3f n = u.cross(v).normalized();
  mesh.normals_W = {n, n, n, n};
  mesh.uvs = {{0, 0}, {uv_scale, 0}, {uv_scale, uv_scale}, {0, uv_scale}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.material = material;
  mesh.instance_id = id;
  scene.meshes.push_back(std::move(mesh));
}

void AddSphere(SceneGeometry& scene, const Eigen::Vector3f& centre, float radius_m, int rings,
               int segments, int material, std::uint32_t id) {
  Mesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const float polar = static_cast<float>(kPi) * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const float azimuth = 2.0f * static_cast<float>(kPi) * s / segments;
      const Eigen::Vector3f n(std::sin(polar) * std::cos(azimuth),
                              std::sin(polar) * std::sin(azimuth), std::cos(polar));
      mesh.positions_W.push_back(centre + radius_m * n);
      mesh.normals_W.push_back(n);
      mesh.uvs.emplace_back(static_cast<float>(s) / segments, static_cast<float>(r) / rings);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = r * (segments + 1) + s, b = a + 1;
      const std::uint32_t c = a + segments + 1, d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  mesh.material = material;
  mesh.instance_id = id;
  scene.meshes.push_back(std::move(mesh));
}

// An office-sized stand-in: a 25 x 20 x 3 m room with textured walls and floor and
// ~420 textured round objects (~150k triangles), used only if the office scene
// does not load (the JSON lines name the scene measured).
SceneGeometry SyntheticOffice() {
  SceneGeometry scene;
  for (std::uint32_t t = 0; t < 6; ++t) scene.textures.push_back(NoiseTexture(512, t + 1));
  for (int m = 0; m < 12; ++m) {
    Material material;
    material.texture = m % 2 == 0 ? m / 2 : -1;
    material.diffuse_rgb = Eigen::Vector3f(0.5f + 0.04f * m, 0.7f, 0.9f - 0.05f * m);
    material.specular = m % 3 == 0 ? 0.3f : 0.0f;
    scene.materials.push_back(material);
  }
  std::uint32_t id = 1;
  AddQuad(scene, {-12.5f, -10, 0}, {25, 0, 0}, {0, 20, 0}, 8, 0, id++);    // floor
  AddQuad(scene, {-12.5f, 10, 3}, {25, 0, 0}, {0, -20, 0}, 4, 1, id++);    // ceiling
  AddQuad(scene, {-12.5f, -10, 0}, {25, 0, 0}, {0, 0, 3}, 4, 2, id++);     // walls
  AddQuad(scene, {12.5f, 10, 0}, {-25, 0, 0}, {0, 0, 3}, 4, 4, id++);
  AddQuad(scene, {-12.5f, 10, 0}, {0, -20, 0}, {0, 0, 3}, 4, 6, id++);
  AddQuad(scene, {12.5f, -10, 0}, {0, 20, 0}, {0, 0, 3}, 4, 8, id++);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> x(-12.0f, 12.0f), y(-9.5f, 9.5f), r(0.15f, 0.45f);
  while (scene.TriangleCount() < 150000) {
    const float radius_m = r(rng);
    Eigen::Vector3f centre(x(rng), y(rng), radius_m + 0.4f);
    if (centre.head<2>().norm() < 1.5f) continue;  // keep the camera free
    AddSphere(scene, centre, radius_m, 12, 15, static_cast<int>(id % 12), id);
    ++id;
  }
  return scene;
}

Lighting DayWithLamps() {
  Lighting lighting;  // defaults: ambient, shadowed sun, noise 1 level
  for (int i = 0; i < 8; ++i) {
    Lamp lamp;
    lamp.position_W = Eigen::Vector3f(-10.0f + 2.8f * i, (i % 2) ? 4.0f : -4.0f, 2.9f);
    lamp.kind = i % 2 ? LampKind::kSpot : LampKind::kPoint;
    lamp.intensity = 2.0f;
    lamp.range_m = 8.0f;
    lighting.lamps.push_back(lamp);
  }
  return lighting;
}

// Camera height of the paper's forward camera on a ground robot, roughly.
constexpr double kCameraHeightM = 1.2;

Eigen::Isometry3d View(int index) {
  const double yaw_rad = 2.0 * kPi * index / kViews;
  Eigen::Matrix3d R_W_level;  // looking along world +x, z up; C is x right, y down
  R_W_level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * R_W_level;
  X_WC.translation() = Eigen::Vector3d(0.0, 0.0, kCameraHeightM);
  return X_WC;
}

// JSON members: the median of each stage over `stages`, in ms, and of the draw count.
std::string StageMedians(const std::vector<CameraStageTimes>& stages) {
  const auto median_of = [&](auto field) {
    std::vector<double> values;
    for (const CameraStageTimes& s : stages) values.push_back(static_cast<double>(s.*field));
    return std::to_string(vireloc::bench::Median(values));
  };
  return "\"stage_median_ms\": {\"shadow_map\": " + median_of(&CameraStageTimes::shadow_map_ms) +
         ", \"geometry\": " + median_of(&CameraStageTimes::geometry_ms) +
         ", \"ids_depth_readback\": " + median_of(&CameraStageTimes::ids_depth_readback_ms) +
         ", \"lamp_tiles\": " + median_of(&CameraStageTimes::lamp_tiles_ms) +
         ", \"lighting\": " + median_of(&CameraStageTimes::lighting_ms) +
         ", \"rgb_readback\": " + median_of(&CameraStageTimes::rgb_readback_ms) +
         "}, \"lighting_draws\": " + median_of(&CameraStageTimes::lighting_draws);
}

}  // namespace

int main() {
  using vireloc::bench::InterleavedMedians;
  using vireloc::bench::PrintJson;
  using vireloc::bench::Timing;
  const std::string office_path = std::string(VIRELOC_SOURCE_DIR) + "/scenes/office.yaml";
  vireloc::Result<vireloc::sim::World> world = vireloc::sim::World::Load(office_path);
  if (!world.ok()) {
    std::fprintf(stderr, "camera bench: office scene did not load (%s); using a synthetic one\n",
                 world.message().c_str());
  }
  const SceneGeometry scene = world.ok() ? world->geometry() : SyntheticOffice();
  const std::string scene_name = world.ok() ? "office" : "synthetic_office";
  PinholeModel pinhole;  // 640 x 480, fx = fy = 525
  std::fprintf(stderr, "camera bench: %s, %zu triangles, %zu meshes\n", scene_name.c_str(),
               scene.TriangleCount(), scene.meshes.size());

  vireloc::Result<OsmesaCamera> camera = OsmesaCamera::Create(scene, pinhole);
  if (!camera.ok()) {
    std::fprintf(stderr, "camera bench: %s\n", camera.message().c_str());
    return 1;
  }
  vireloc::Result<RawRenderBaseline> raw = RawRenderBaseline::Create(scene, pinhole);
  if (!raw.ok()) {
    std::fprintf(stderr, "camera bench: %s\n", raw.message().c_str());
    return 1;
  }
  // The office's day preset (its lamps as the preset sets them), or the stand-in's.
  const Lighting lighting = world.ok() ? world->Lighting(vireloc::sim::LightingSpec{})
                                       : DayWithLamps();
  camera->Render(View(0), lighting, 0);  // draws the shadow map once (static sun)
  raw->RenderOnce(View(0));

  // Interleaved: each round renders one view with every contender in turn, so load
  // from other processes hits them alike; medians over the rounds.
  const std::vector<Timing> ms =
      InterleavedMedians(kRepeats, {[&](int r) { camera->Render(View(r % kViews), lighting, r); },
                                    [&](int r) { raw->RenderOnceCulled(View(r % kViews)); },
                                    [&](int r) { raw->RenderOnce(View(r % kViews)); },
                                    [&](int r) { camera->RenderIdsAndDepth(View(r % kViews)); }});
  const Timing& product = ms[0];
  const Timing& culled = ms[1];
  const Timing& unculled = ms[2];
  const Timing& ids_depth = ms[3];

  // Where a frame's time goes: the same frames again, each stage waited for.
  std::vector<CameraStageTimes> stages(kRepeats);
  for (int i = 0; i < kRepeats; ++i) camera->Render(View(i % kViews), lighting, i, &stages[i]);

  const std::string extra = "\"scene\": \"" + scene_name + "\", \"triangles\": " +
                            std::to_string(scene.TriangleCount()) + ", \"width_px\": " +
                            std::to_string(pinhole.width_px) + ", \"height_px\": " +
                            std::to_string(pinhole.height_px);
  const auto timing = [](const Timing& t) {
    return ", \"median_ms\": " + std::to_string(t.wall_ms) +
           ", \"median_cpu_ms\": " + std::to_string(t.cpu_ms);
  };
  PrintJson("camera_fps", 1000.0 / product.wall_ms,
            extra + ", \"lamps\": " + std::to_string(lighting.lamps.size()) + timing(product));
  // The baseline: the bare loop drawing only the meshes the camera's view frustum may
  // see (the camera culls the same way), i.e. the least any renderer of this view must
  // pay in llvmpipe. No target: the old >= 0.7 (against the unculled loop) was retired
  // when per-pixel lamps, which lighting studies need, came to cost more than that.
  PrintJson("osmesa_raw_culled_fps", 1000.0 / culled.wall_ms, extra + timing(culled));
  PrintJson("camera_to_raw_culled_ratio", culled.wall_ms / product.wall_ms,
            "\"baseline\": \"frustum-culled bare loop\", \"interleaved\": true"
            ", \"cpu_time_ratio\": " +
                std::to_string(culled.cpu_ms / product.cpu_ms) +
                ", \"target\": null, \"retired_target\": 0.7");
  // The bare loop drawing every triangle, for continuity with older reports.
  PrintJson("osmesa_raw_fps", 1000.0 / unculled.wall_ms, extra + timing(unculled));
  PrintJson("camera_to_raw_ratio", unculled.wall_ms / product.wall_ms, "\"informative\": true");
  // The headline is the untimed frame's median (camera_fps); the stages are the timed
  // frames' medians, so they need not add up to it exactly.
  PrintJson("camera_stage_ms", product.wall_ms, StageMedians(stages) + ", \"informative\": true");
  // Ids + depth alone is the geometry pass without albedo and normals: the part of
  // camera_fps's CPU time that is not lighting, RGB G-buffer or RGB readback.
  PrintJson("camera_ids_depth_fps", 1000.0 / ids_depth.wall_ms, extra + timing(ids_depth));
  return 0;
}
