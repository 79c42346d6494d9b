// LiDAR ray casting with Embree 3: builds one BVH over a SceneGeometry and casts
// 2D planar or 3D multi-beam scans (lidar_model.hpp) from any sensor pose, with
// range noise and dropout drawn from a caller-given seed. Embree types stay in
// embree_lidar.cpp. Which LiDARs a robot carries, and where, is the rig's job.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "renderers/common/scene_geometry.hpp"
#include "renderers/embree/lidar_model.hpp"

namespace vireloc::render {

struct EmbreeLidarOptions {
  // Threads one Scan may use (the calling thread plus thread_count - 1 helpers).
  // Scans below ~8k rays always run on the calling thread: spawning costs more.
  int thread_count = 1;
};

class EmbreeLidar {
 public:
  // Builds the BVH over every triangle of `geometry` (copied; `geometry` may go
  // away afterwards). Returns nullptr and sets *error when the geometry has no
  // triangles, an index is out of range, a vertex is not finite, or Embree fails.
  static std::unique_ptr<EmbreeLidar> Create(const SceneGeometry& geometry,
                                             const EmbreeLidarOptions& options,
                                             std::string* error);
  ~EmbreeLidar();
  EmbreeLidar(const EmbreeLidar&) = delete;
  EmbreeLidar& operator=(const EmbreeLidar&) = delete;

  // Casts every ray of `model` from the sensor at X_WL (pose of L in the world W).
  // Noise and dropout of ray i depend only on (seed, i), so the scan is the same
  // for any thread count. `model` must be valid (LidarModel::Validate() empty);
  // an invalid model returns an empty scan and sets *error when error != nullptr.
  // Thread-safe: several threads may Scan the same EmbreeLidar at once.
  LidarScan Scan(const LidarModel& model, const Eigen::Isometry3d& X_WL, std::uint64_t seed,
                 std::string* error = nullptr) const;

  // The same into *scan, reusing its buffers (no allocation once sized): for
  // simulation loops that scan every frame. Returns false (and sets *error) on an
  // invalid model or pose, leaving *scan empty.
  bool ScanInto(const LidarModel& model, const Eigen::Isometry3d& X_WL, std::uint64_t seed,
                LidarScan* scan, std::string* error = nullptr) const;

  std::size_t TriangleCount() const;

 private:
  struct Impl;
  explicit EmbreeLidar(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::render
