#include "sim/localizer/ndt_map_3d.hpp"

#include "sim/localizer/voxel_key_3d.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace vireloc::sim {
namespace {

struct Accumulator {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
  int count = 0;
};

}  // namespace

std::uint64_t NdtMap3D::Key(const Eigen::Vector3d& p_W) const {
  return VoxelKey3D(p_W, voxel_size_m_);
}

Result<NdtMap3D> NdtMap3D::Build(const std::vector<Eigen::Vector3d>& points_W,
                                 double voxel_size_m, int min_points) {
  if (!(voxel_size_m >= 0.05 && voxel_size_m <= 100.0)) {
    return Status::Error("ndt map: voxel_size_m = " + std::to_string(voxel_size_m) +
                         ": must be in [0.05, 100]");
  }
  NdtMap3D map;
  map.voxel_size_m_ = voxel_size_m;
  std::unordered_map<std::uint64_t, Accumulator> sums;
  for (const Eigen::Vector3d& p : points_W) {
    if (!p.allFinite()) continue;
    Accumulator& a = sums[map.Key(p)];
    a.sum += p;
    a.sum_outer += p * p.transpose();
    ++a.count;
  }
  for (const auto& [key, a] : sums) {
    if (a.count < std::max(min_points, 4)) continue;
    const Eigen::Vector3d mean = a.sum / a.count;
    Eigen::Matrix3d covariance = (a.sum_outer - a.count * mean * mean.transpose()) / (a.count - 1);
    // A plane gives one near-zero eigenvalue: floor it at 1% of the largest so
    // the information stays finite (Magnusson's regularisation).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    Eigen::Vector3d values = eigen.eigenvalues();
    const double floor_value = std::max(values.maxCoeff() * 0.01, 1e-6);
    values = values.cwiseMax(floor_value);
    const Eigen::Matrix3d& vectors = eigen.eigenvectors();
    Cell cell;
    cell.mean_W = mean;
    cell.information = vectors * values.cwiseInverse().asDiagonal() * vectors.transpose();
    cell.sqrt_information =
        values.cwiseInverse().cwiseSqrt().asDiagonal() * vectors.transpose();
    map.cells_.emplace(key, cell);
  }
  if (map.cells_.empty()) {
    return Status::Error("ndt map: no voxel of " + std::to_string(voxel_size_m) + " m has " +
                         std::to_string(min_points) + " points (" +
                         std::to_string(points_W.size()) + " points in total)");
  }
  return map;
}

const NdtMap3D::Cell* NdtMap3D::Find(const Eigen::Vector3d& p_W) const {
  const auto it = cells_.find(Key(p_W));
  return it == cells_.end() ? nullptr : &it->second;
}

void NdtMapBuilder3D::AddScan(const Pose& X_WB, const LidarPoints& scan) {
  const Pose X_WL = X_WB * scan.X_BL;
  for (const Eigen::Vector3d& p_L : scan.points_L) {
    if (p_L.allFinite()) points_W_.push_back(X_WL * p_L);
  }
}

}  // namespace vireloc::sim
