// The 3D LiDAR map of the NDT stand-in as the robot keeps it: the mapping scans,
// moved into W with the SLAM poses and thinned to one centroid per voxel, and its
// file, `lidar_map.pcd` (PCD v0.7, binary float32 x y z). PCD so that PCL,
// CloudCompare or Open3D open it as is; two header comment lines (which PCD readers
// skip) carry what the format lacks: a version and a CRC-32 of the data.
//
//   # .PCD v0.7 - Point Cloud Data file format
//   # vireloc lidar_map version 1 crc32 0123abcd
//   VERSION 0.7 / FIELDS x y z / SIZE 4 4 4 / TYPE F F F / COUNT 1 1 1
//   WIDTH N / HEIGHT 1 / VIEWPOINT 0 0 0 1 0 0 0 / POINTS N / DATA binary
//   <N * 12 bytes: little-endian float32 x y z, metres in W>
//
// Save writes atomically (temporary file + rename). Load checks every header line,
// the version, the data size and the checksum, and names the file in each error.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "vireloc/frames.hpp"
#include "vireloc/primary_localizer.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

inline constexpr int kPointCloudMapVersion = 1;

// Accumulates scans into voxel centroids as they arrive, so a long mapping run
// costs memory per occupied voxel, not per return.
class VoxelCloudBuilder3D {
 public:
  // voxel_size_m in [0.02, 10]; returns farther than max_range_m from the LiDAR
  // are dropped (their position error grows with the heading error of the pose).
  VoxelCloudBuilder3D(double voxel_size_m, double max_range_m);

  void AddScan(const Pose& X_WB, const LidarPoints& scan);
  // One centroid per voxel, ordered by voxel index (deterministic).
  std::vector<Eigen::Vector3d> Points() const;
  std::size_t VoxelCount() const { return voxels_.size(); }

 private:
  struct Sum {
    Eigen::Vector3d sum_W = Eigen::Vector3d::Zero();
    int count = 0;
  };
  double voxel_size_m_;
  double max_range_m_;
  std::unordered_map<std::uint64_t, Sum> voxels_;
};

// Errors: no points, a non-finite point, the atomic write failing.
Status SavePointCloudPcd(const std::string& path, const std::vector<Eigen::Vector3d>& points_W);
// Errors (each naming the file): unreadable, not a vireloc PCD, wrong version, a
// header field other than the layout above, truncated or oversized data, checksum
// mismatch, non-finite or empty cloud.
Result<std::vector<Eigen::Vector3d>> LoadPointCloudPcd(const std::string& path);

}  // namespace vireloc::sim
