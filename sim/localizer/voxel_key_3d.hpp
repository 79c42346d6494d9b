// One 64-bit key per cell of a 3D voxel grid, for hash sets and maps of voxels (NDT
// cells, map and scan thinning): 21 bits per axis, offset so negative indices pack
// too (+-2^20 voxels per axis). Sorting by key orders voxels x-major.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace vireloc::sim {

inline std::uint64_t VoxelKey3D(const Eigen::Vector3d& p, double voxel_size_m) {
  constexpr std::int64_t kOffset = std::int64_t{1} << 20;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  const auto index = [&](double v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel_size_m)) + kOffset) & kMask;
  };
  return (index(p.x()) << 42) | (index(p.y()) << 21) | index(p.z());
}

}  // namespace vireloc::sim
