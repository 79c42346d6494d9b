// LiDAR throughput: our EmbreeLidar (ray generation, packets, noise, points, ids)
// against a bare Embree stream over the same scene, same rays and same thread
// count, measured in the same run. Prints medians as one JSON object per line.
#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"
#include "renderers/embree/embree_lidar.hpp"
#include "sim/world/world.hpp"

namespace {

using vireloc::render::EmbreeLidar;
using vireloc::render::LidarModel;
using vireloc::render::Mesh;
using vireloc::render::SceneGeometry;

constexpr int kRepeats = 41;
constexpr int kThreads = 2;

void AddBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, std::uint32_t id,
            SceneGeometry* geometry) {
  Mesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    mesh.positions_W.emplace_back((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                                  (corner & 4) ? hi.z() : lo.z());
  }
  mesh.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                  2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  mesh.instance_id = id;
  geometry->meshes.push_back(std::move(mesh));
}

void AddSphere(const Eigen::Vector3f& centre, float radius_m, int rings, int segments,
               std::uint32_t id, SceneGeometry* geometry) {
  Mesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const float polar = 3.14159265f * r / rings;
    for (int s = 0; s < segments; ++s) {
      const float azimuth = 2.0f * 3.14159265f * s / segments;
      mesh.positions_W.push_back(centre + radius_m * Eigen::Vector3f(std::sin(polar) * std::cos(azimuth),
                                                                     std::sin(polar) * std::sin(azimuth),
                                                                     std::cos(polar)));
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = r * segments + s;
      const std::uint32_t b = r * segments + (s + 1) % segments;
      const std::uint32_t c = a + segments;
      const std::uint32_t d = b + segments;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  mesh.instance_id = id;
  geometry->meshes.push_back(std::move(mesh));
}

// An office-sized stand-in (25 x 20 x 3 m room, 150 desks, ~420 round objects,
// about 200k triangles) until the office scene loads through sim/world.
SceneGeometry SyntheticOffice() {
  SceneGeometry geometry;
  geometry.materials.emplace_back();
  std::uint32_t id = 1;
  AddBox({-12.5f, -10.0f, -0.1f}, {12.5f, 10.0f, 0.0f}, id++, &geometry);
  AddBox({-12.5f, -10.0f, 3.0f}, {12.5f, 10.0f, 3.1f}, id++, &geometry);
  AddBox({-12.6f, -10.0f, 0.0f}, {-12.5f, 10.0f, 3.0f}, id++, &geometry);
  AddBox({12.5f, -10.0f, 0.0f}, {12.6f, 10.0f, 3.0f}, id++, &geometry);
  AddBox({-12.5f, -10.1f, 0.0f}, {12.5f, -10.0f, 3.0f}, id++, &geometry);
  AddBox({-12.5f, 10.0f, 0.0f}, {12.5f, 10.1f, 3.0f}, id++, &geometry);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> x(-12.0f, 12.0f), y(-9.5f, 9.5f);
  for (int desk = 0; desk < 150; ++desk) {
    const Eigen::Vector3f lo(x(rng), y(rng), 0.0f);
    AddBox(lo, lo + Eigen::Vector3f(1.6f, 0.8f, 0.75f), id++, &geometry);
  }
  std::uniform_real_distribution<float> radius(0.15f, 0.45f), height(0.3f, 2.2f);
  while (geometry.TriangleCount() < 200000) {
    AddSphere({x(rng), y(rng), height(rng)}, radius(rng), 20, 24, id++, &geometry);
  }
  return geometry;
}

// The same scene in Embree with the same build settings as EmbreeLidar, through the
// bare C API.
RTCScene RawScene(RTCDevice device, const SceneGeometry& geometry) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  for (const Mesh& mesh : geometry.meshes) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
        RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions_W.size()));
    for (std::size_t i = 0; i < mesh.positions_W.size(); ++i) {
      for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.positions_W[i][k];
    }
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
        RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.indices.size() / 3));
    std::copy(mesh.indices.begin(), mesh.indices.end(), idx);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene);
  return scene;
}

std::vector<RTCRayHit> RaysInWorld(const LidarModel& model, const Eigen::Isometry3d& X_WL) {
  std::vector<RTCRayHit> rays(model.RayCount());
  for (int i = 0; i < model.RayCount(); ++i) {
    const Eigen::Vector3f d_W = (X_WL.linear() * model.RayDirection_L(i)).cast<float>();
    const Eigen::Vector3f p_W = X_WL.translation().cast<float>();
    RTCRayHit& r = rays[i];
    r.ray.org_x = p_W.x(); r.ray.org_y = p_W.y(); r.ray.org_z = p_W.z();
    r.ray.dir_x = d_W.x(); r.ray.dir_y = d_W.y(); r.ray.dir_z = d_W.z();
    r.ray.tnear = 0.0f;
    r.ray.tfar = static_cast<float>(model.max_range_m);
    r.ray.time = 0.0f;
    r.ray.mask = 0xFFFFFFFFu;
    r.ray.id = static_cast<unsigned>(i);
    r.ray.flags = 0;
    r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  return rays;
}

// Runs fn(first, end) over [0, count) split into `threads` contiguous chunks.
template <typename Fn>
void Parallel(int count, int threads, Fn fn) {
  const int chunk = (count + threads - 1) / threads;
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) {
    helpers.emplace_back(fn, std::min(count, t * chunk), std::min(count, (t + 1) * chunk));
  }
  fn(0, std::min(count, chunk));
  for (std::thread& helper : helpers) helper.join();
}

// Bare stream: reset the rays from the template (rtcIntersect overwrites them), trace.
void RawStream(RTCScene scene, const std::vector<RTCRayHit>& rays, int threads,
               std::vector<RTCRayHit>& work) {
  {
    Parallel(static_cast<int>(rays.size()), threads, [&](int first, int end) {
      std::copy(rays.begin() + first, rays.begin() + end, work.begin() + first);
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      rtcIntersect1M(scene, &context, work.data() + first, end - first, sizeof(RTCRayHit));
    });
  }
}

// Bare 16-wide packets built from the same rays.
void RawPacket(RTCScene scene, const std::vector<RTCRayHit>& rays, int threads) {
  {
    Parallel(static_cast<int>(rays.size()) / 16, threads, [&](int first_packet, int end_packet) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      RTCRayHit16 packet;
      int valid[16];
      std::fill(valid, valid + 16, -1);
      for (int p = first_packet; p < end_packet; ++p) {
        for (int lane = 0; lane < 16; ++lane) {
          const RTCRay& r = rays[p * 16 + lane].ray;
          packet.ray.org_x[lane] = r.org_x; packet.ray.org_y[lane] = r.org_y;
          packet.ray.org_z[lane] = r.org_z; packet.ray.dir_x[lane] = r.dir_x;
          packet.ray.dir_y[lane] = r.dir_y; packet.ray.dir_z[lane] = r.dir_z;
          packet.ray.tnear[lane] = r.tnear; packet.ray.tfar[lane] = r.tfar;
          packet.ray.time[lane] = 0.0f; packet.ray.mask[lane] = r.mask;
          packet.ray.id[lane] = r.id; packet.ray.flags[lane] = 0;
          packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
          packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &packet);
      }
    });
  }
}

using vireloc::bench::InterleavedMedians;
using vireloc::bench::Timing;

}  // namespace

int main() {
  // The office scene when it loads; the synthetic stand-in otherwise (named in the JSON).
  const std::string office_path = std::string(VIRELOC_SOURCE_DIR) + "/scenes/office.yaml";
  auto world = vireloc::sim::World::Load(office_path);
  if (!world.ok()) std::fprintf(stderr, "office scene: %s\n", world.message().c_str());
  const SceneGeometry geometry = world.ok() ? world->geometry() : SyntheticOffice();
  const std::string scene_name = world.ok() ? "office" : "synthetic_office_200k";
  std::fprintf(stderr, "scene %s: %zu triangles\n", scene_name.c_str(), geometry.TriangleCount());

  const LidarModel model = LidarModel::MultiBeam(32, -25.0, 15.0, 0.2, 0.1, 100.0);
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  X_WL.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);  // the scene origin is free
  const double rays = model.RayCount();

  RTCDevice device = rtcNewDevice(("threads=" + std::to_string(kThreads)).c_str());
  RTCScene raw_scene = RawScene(device, geometry);
  const std::vector<RTCRayHit> world_rays = RaysInWorld(model, X_WL);

  for (int threads : {1, kThreads}) {
    std::string error;
    auto lidar = EmbreeLidar::Create(geometry, {threads}, &error);
    if (!lidar) {
      std::fprintf(stderr, "EmbreeLidar: %s\n", error.c_str());
      return 1;
    }
    std::uint64_t seed = 0;
    std::vector<RTCRayHit> work(world_rays.size());
    vireloc::render::LidarScan reused;  // a rig loop keeps its scan buffer
    const auto scan_into = [&](int) {
      if (!lidar->ScanInto(model, X_WL, ++seed, &reused)) std::abort();
    };
    const auto scan_allocating = [&](int) {
      const auto scan = lidar->Scan(model, X_WL, ++seed);
      if (scan.RayCount() != model.RayCount()) std::abort();
    };
    const auto stream = [&](int) { RawStream(raw_scene, world_rays, threads, work); };
    const auto packet = [&](int) { RawPacket(raw_scene, world_rays, threads); };
    const std::vector<Timing> ms =
        InterleavedMedians(kRepeats, {scan_into, scan_allocating, stream, packet});
    const double ours_ms = ms[0].wall_ms;
    const double allocating_ms = ms[1].wall_ms;
    const double stream_ms = ms[2].wall_ms;
    const double packet_ms = ms[3].wall_ms;
    const double cpu_ratio = std::min(ms[2].cpu_ms, ms[3].cpu_ms) / ms[0].cpu_ms;
    // The faster of the two bare paths is the ceiling we compare against.
    const double raw_ms = std::min(stream_ms, packet_ms);
    const double ours = rays / ours_ms / 1e3;
    const double raw = rays / raw_ms / 1e3;
    const std::string suffix = threads == kThreads ? "" : "_1thread";
    const std::string extra = "\"threads\": " + std::to_string(threads) +
                              ", \"rays\": " + std::to_string(model.RayCount()) +
                              ", \"scene\": \"" + scene_name + "\", \"triangles\": " +
                              std::to_string(geometry.TriangleCount());
    vireloc::bench::PrintJson("lidar3d_mrays_per_s" + suffix, ours,
                              extra + ", \"api\": \"ScanInto\", \"scan_alloc_mrays_per_s\": " +
                                  std::to_string(rays / allocating_ms / 1e3));
    vireloc::bench::PrintJson("embree_raw_mrays_per_s" + suffix, raw,
                              extra + ", \"stream_1m_mrays_per_s\": " +
                                  std::to_string(rays / stream_ms / 1e3) +
                                  ", \"packet16_mrays_per_s\": " +
                                  std::to_string(rays / packet_ms / 1e3));
    vireloc::bench::PrintJson("lidar3d_over_raw" + suffix, ours / raw,
                              extra + ", \"target\": 0.8, \"cpu_time_ratio\": " +
                                  std::to_string(cpu_ratio));
  }

  const LidarModel planar = LidarModel::Planar(360.0, 0.25, 0.1, 30.0);
  std::string error;
  auto lidar = EmbreeLidar::Create(geometry, {1}, &error);
  const double planar_ms = vireloc::bench::MedianMs(kRepeats * 4, [&] {
    const auto scan = lidar->Scan(planar, X_WL, 1);
    if (scan.RayCount() != planar.RayCount()) std::abort();
  });
  vireloc::bench::PrintJson("lidar2d_mrays_per_s", planar.RayCount() / planar_ms / 1e3,
                            "\"threads\": 1, \"rays\": 1440");
  rtcReleaseScene(raw_scene);
  rtcReleaseDevice(device);
  return 0;
}
