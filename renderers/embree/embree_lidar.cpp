#include "renderers/embree/embree_lidar.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>
#include <vector>

namespace vireloc::render {
namespace {

constexpr int kPacketSize = 16;
// Below this many rays a scan stays on the calling thread: starting a thread
// costs about as much as tracing a 2D scan.
constexpr int kMinRaysPerExtraThread = 8192;

// Counter-based random numbers: ray i's noise depends only on (seed, i, stream), so
// a scan does not depend on how rays are split between threads.
std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in (0, 1): never 0, so log() in Box-Muller stays finite.
double UniformOpen(std::uint64_t seed, std::uint64_t ray_index, std::uint64_t stream) {
  const std::uint64_t bits = SplitMix64(SplitMix64(seed ^ SplitMix64(ray_index)) + stream);
  return (static_cast<double>(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double StandardNormal(std::uint64_t seed, std::uint64_t ray_index) {
  const double u1 = UniformOpen(seed, ray_index, 1);
  const double u2 = UniformOpen(seed, ray_index, 2);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

std::string DeviceErrorText(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    default: return "unknown error";
  }
}

// Empty when every mesh can go into the BVH.
std::string CheckGeometry(const SceneGeometry& geometry) {
  if (geometry.TriangleCount() == 0) return "scene geometry: no triangles to ray cast against";
  for (std::size_t m = 0; m < geometry.meshes.size(); ++m) {
    const Mesh& mesh = geometry.meshes[m];
    std::ostringstream where;
    where << "scene geometry: meshes[" << m << "]";
    if (mesh.indices.size() % 3 != 0) {
      return where.str() + ".indices: size " + std::to_string(mesh.indices.size()) +
             " is not a multiple of 3";
    }
    for (std::uint32_t index : mesh.indices) {
      if (index >= mesh.positions_W.size()) {
        return where.str() + ".indices: index " + std::to_string(index) +
               " must be < the vertex count " + std::to_string(mesh.positions_W.size());
      }
    }
    for (const Eigen::Vector3f& p_W : mesh.positions_W) {
      if (!p_W.allFinite()) return where.str() + ".positions_W: a vertex is not finite";
    }
  }
  return {};
}

// The per-call constants of one scan. A ray's direction is separable:
// d_L = (ce * ca, ce * sa, se) for ring elevation e and azimuth a, so in W it is
// d_W = ce * (ca * R_WL.col(0) + sa * R_WL.col(1)) + se * R_WL.col(2), and the
// bracket is tabulated once per azimuth.
struct ScanSetup {
  Eigen::Vector3f p_WL;
  Eigen::Vector3f z_W;  // R_WL.col(2)
  std::vector<float> cos_elevation, sin_elevation;
  std::vector<float> cos_azimuth, sin_azimuth;
  std::vector<Eigen::Vector3f> horizontal_W;  // ca * R_WL.col(0) + sa * R_WL.col(1)
  int azimuth_count = 0;
  float min_range_m = 0.0f;
  float max_range_m = 0.0f;

  Eigen::Vector3f Direction_L(int ring, int column) const {
    return {cos_elevation[ring] * cos_azimuth[column], cos_elevation[ring] * sin_azimuth[column],
            sin_elevation[ring]};
  }
  Eigen::Vector3f Direction_W(int ring, int column) const {
    return cos_elevation[ring] * horizontal_W[column] + sin_elevation[ring] * z_W;
  }
};

ScanSetup MakeSetup(const LidarModel& model, const Eigen::Isometry3d& X_WL) {
  ScanSetup setup;
  const Eigen::Matrix3f R_WL = X_WL.linear().cast<float>();
  setup.p_WL = X_WL.translation().cast<float>();
  setup.z_W = R_WL.col(2);
  for (double elevation_rad : model.elevations_rad) {
    setup.cos_elevation.push_back(static_cast<float>(std::cos(elevation_rad)));
    setup.sin_elevation.push_back(static_cast<float>(std::sin(elevation_rad)));
  }
  for (int column = 0; column < model.azimuth_count; ++column) {
    const double azimuth_rad = model.azimuth_start_rad + column * model.azimuth_step_rad;
    const double ca = std::cos(azimuth_rad);
    const double sa = std::sin(azimuth_rad);
    setup.cos_azimuth.push_back(static_cast<float>(ca));
    setup.sin_azimuth.push_back(static_cast<float>(sa));
    setup.horizontal_W.push_back(
        (ca * X_WL.linear().col(0) + sa * X_WL.linear().col(1)).cast<float>());
  }
  setup.azimuth_count = model.azimuth_count;
  setup.min_range_m = static_cast<float>(model.min_range_m);
  setup.max_range_m = static_cast<float>(model.max_range_m);
  return setup;
}

}  // namespace

struct EmbreeLidar::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::uint32_t> instance_of_geometry;  // Embree geomID -> Mesh::instance_id
  std::size_t triangle_count = 0;
  int thread_count = 1;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  void AddMesh(const Mesh& mesh);
  void TraceRange(const LidarModel& model, const ScanSetup& setup, std::uint64_t seed,
                  int first_ray, int end_ray, LidarScan* scan) const;
  void StoreReturn(const LidarModel& model, const ScanSetup& setup, std::uint64_t seed,
                   int ray_index, int ring, int column, float hit_range_m,
                   unsigned geometry_id, LidarScan* scan) const;
};

void EmbreeLidar::Impl::AddMesh(const Mesh& mesh) {
  const std::size_t triangles = mesh.indices.size() / 3;
  if (triangles == 0) return;
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      mesh.positions_W.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    return;  // the device error is read by Create
  }
  for (std::size_t v = 0; v < mesh.positions_W.size(); ++v) {
    vertices[3 * v + 0] = mesh.positions_W[v].x();
    vertices[3 * v + 1] = mesh.positions_W[v].y();
    vertices[3 * v + 2] = mesh.positions_W[v].z();
  }
  std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
  rtcCommitGeometry(geometry);
  const unsigned geometry_id = rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  if (instance_of_geometry.size() <= geometry_id) instance_of_geometry.resize(geometry_id + 1);
  instance_of_geometry[geometry_id] = mesh.instance_id;
  triangle_count += triangles;
}

// Writes every output entry of one ray, "no return" included, so the scan
// buffers need no initialisation pass.
void EmbreeLidar::Impl::StoreReturn(const LidarModel& model, const ScanSetup& setup,
                                    std::uint64_t seed, int ray_index, int ring, int column,
                                    float hit_range_m, unsigned geometry_id,
                                    LidarScan* scan) const {
  const std::size_t i = static_cast<std::size_t>(ray_index);
  const bool dropped = model.dropout_probability > 0.0 &&
                       UniformOpen(seed, i, 0) < model.dropout_probability;
  if (geometry_id == RTC_INVALID_GEOMETRY_ID || hit_range_m < setup.min_range_m || dropped) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    scan->ranges_m[i] = nan;
    scan->points_L[i] = Eigen::Vector3f::Constant(nan);
    scan->instance_ids[i] = kNoInstance;
    return;
  }
  float range_m = hit_range_m;
  if (model.range_noise_sigma_m > 0.0) {
    range_m += static_cast<float>(model.range_noise_sigma_m * StandardNormal(seed, i));
    range_m = std::max(range_m, 0.0f);
  }
  scan->ranges_m[i] = range_m;
  scan->points_L[i] = setup.Direction_L(ring, column) * range_m;
  scan->instance_ids[i] = instance_of_geometry[geometry_id];
}

void EmbreeLidar::Impl::TraceRange(const LidarModel& model, const ScanSetup& setup,
                                   std::uint64_t seed, int first_ray, int end_ray,
                                   LidarScan* scan) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHit16 packet;
  int valid[kPacketSize];
  int ring_of[kPacketSize];
  int column_of[kPacketSize];
  int ring = first_ray / setup.azimuth_count;
  int column = first_ray % setup.azimuth_count;
  for (int start = first_ray; start < end_ray; start += kPacketSize) {
    const int lanes = std::min(kPacketSize, end_ray - start);
    for (int lane = 0; lane < kPacketSize; ++lane) {
      valid[lane] = lane < lanes ? -1 : 0;
      ring_of[lane] = ring;
      column_of[lane] = column;
      // Inactive lanes of the last packet repeat lane 0: (ring, column) has run
      // past the end there.
      const Eigen::Vector3f d_W =
          lane < lanes ? setup.Direction_W(ring, column)
                       : Eigen::Vector3f(packet.ray.dir_x[0], packet.ray.dir_y[0],
                                         packet.ray.dir_z[0]);
      if (lane < lanes && ++column == setup.azimuth_count) {
        column = 0;
        ++ring;
      }
      packet.ray.org_x[lane] = setup.p_WL.x();
      packet.ray.org_y[lane] = setup.p_WL.y();
      packet.ray.org_z[lane] = setup.p_WL.z();
      packet.ray.dir_x[lane] = d_W.x();
      packet.ray.dir_y[lane] = d_W.y();
      packet.ray.dir_z[lane] = d_W.z();
      packet.ray.tnear[lane] = 0.0f;
      packet.ray.tfar[lane] = setup.max_range_m;
      packet.ray.time[lane] = 0.0f;
      packet.ray.mask[lane] = 0xFFFFFFFFu;
      packet.ray.id[lane] = static_cast<unsigned>(lane);
      packet.ray.flags[lane] = 0;
      packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene, &context, &packet);
    for (int lane = 0; lane < lanes; ++lane) {
      StoreReturn(model, setup, seed, start + lane, ring_of[lane], column_of[lane],
                  packet.ray.tfar[lane], packet.hit.geomID[lane], scan);
    }
  }
}

EmbreeLidar::EmbreeLidar(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EmbreeLidar::~EmbreeLidar() = default;

std::unique_ptr<EmbreeLidar> EmbreeLidar::Create(const SceneGeometry& geometry,
                                                 const EmbreeLidarOptions& options,
                                                 std::string* error) {
  auto fail = [error](const std::string& message) {
    if (error != nullptr) *error = message;
    return std::unique_ptr<EmbreeLidar>();
  };
  if (options.thread_count < 1 || options.thread_count > 256) {
    return fail("lidar options.thread_count = " + std::to_string(options.thread_count) +
                ": must be in [1, 256]");
  }
  if (std::string problem = CheckGeometry(geometry); !problem.empty()) return fail(problem);

  auto impl = std::make_unique<Impl>();
  impl->thread_count = options.thread_count;
  // Embree's own build threads follow the same budget: these machines are shared.
  const std::string config = "threads=" + std::to_string(options.thread_count);
  impl->device = rtcNewDevice(config.c_str());
  if (impl->device == nullptr) {
    return fail("embree: rtcNewDevice failed: " + DeviceErrorText(rtcGetDeviceError(nullptr)));
  }
  impl->scene = rtcNewScene(impl->device);
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_HIGH);
  // Robust traversal keeps rays from slipping through shared triangle edges.
  rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST);
  for (const Mesh& mesh : geometry.meshes) impl->AddMesh(mesh);
  rtcCommitScene(impl->scene);
  if (const RTCError code = rtcGetDeviceError(impl->device); code != RTC_ERROR_NONE) {
    return fail("embree: building the scene failed: " + DeviceErrorText(code));
  }
  return std::unique_ptr<EmbreeLidar>(new EmbreeLidar(std::move(impl)));
}

LidarScan EmbreeLidar::Scan(const LidarModel& model, const Eigen::Isometry3d& X_WL,
                            std::uint64_t seed, std::string* error) const {
  LidarScan scan;
  ScanInto(model, X_WL, seed, &scan, error);
  return scan;
}

bool EmbreeLidar::ScanInto(const LidarModel& model, const Eigen::Isometry3d& X_WL,
                           std::uint64_t seed, LidarScan* out, std::string* error) const {
  LidarScan& scan = *out;
  auto fail = [&](const std::string& problem) {
    if (error != nullptr) *error = problem;
    scan = LidarScan();
    return false;
  };
  if (std::string problem = model.Validate(); !problem.empty()) return fail(problem);
  if (!X_WL.matrix().allFinite()) return fail("lidar pose X_WL: not finite");
  const int ray_count = model.RayCount();
  scan.ring_count = model.RingCount();
  scan.azimuth_count = model.azimuth_count;
  // Sized, not filled: TraceRange writes every entry.
  scan.ranges_m.resize(ray_count);
  scan.points_L.resize(ray_count);
  scan.instance_ids.resize(ray_count);
  const ScanSetup setup = MakeSetup(model, X_WL);

  const int threads =
      std::clamp(ray_count / kMinRaysPerExtraThread, 1, impl_->thread_count);
  // Chunks are whole packets so every thread traces full 16-ray packets.
  const int packets = (ray_count + kPacketSize - 1) / kPacketSize;
  const int packets_per_thread = (packets + threads - 1) / threads;
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) {
    const int first = std::min(ray_count, t * packets_per_thread * kPacketSize);
    const int end = std::min(ray_count, (t + 1) * packets_per_thread * kPacketSize);
    helpers.emplace_back([&, first, end] { impl_->TraceRange(model, setup, seed, first, end, &scan); });
  }
  impl_->TraceRange(model, setup, seed, 0, std::min(ray_count, packets_per_thread * kPacketSize),
                    &scan);
  for (std::thread& helper : helpers) helper.join();
  return true;
}

std::size_t EmbreeLidar::TriangleCount() const { return impl_->triangle_count; }

}  // namespace vireloc::render
