// The 3D LiDAR map of the NDT localizer stand-in: map points (from 3D scans at the
// mapping poses) summarised per cubic voxel as a Gaussian (mean, covariance), the
// Normal Distributions Transform of Biber & Strasser / Magnusson. Built once,
// read-only afterwards (safe to share between threads).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "vireloc/frames.hpp"
#include "vireloc/primary_localizer.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

class NdtMap3D {
 public:
  struct Cell {
    Eigen::Vector3d mean_W;
    Eigen::Matrix3d information;       // inverse covariance (eigenvalues floored)
    Eigen::Matrix3d sqrt_information;  // L with L^T L = information
  };

  // Voxels with fewer than min_points points are left out (their covariance is
  // not trustworthy). Error on a bad voxel size or when no voxel survives.
  static Result<NdtMap3D> Build(const std::vector<Eigen::Vector3d>& points_W, double voxel_size_m,
                                int min_points);

  // The Gaussian of the voxel containing p_W, nullptr if there is none.
  const Cell* Find(const Eigen::Vector3d& p_W) const;
  std::size_t CellCount() const { return cells_.size(); }
  double voxel_size_m() const { return voxel_size_m_; }

 private:
  std::uint64_t Key(const Eigen::Vector3d& p_W) const;
  double voxel_size_m_ = 1.0;
  std::unordered_map<std::uint64_t, Cell> cells_;
};

// Collects the map points of a mapping session: every return of every 3D scan,
// moved into W with the mapping pose.
class NdtMapBuilder3D {
 public:
  void AddScan(const Pose& X_WB, const LidarPoints& scan);
  const std::vector<Eigen::Vector3d>& points_W() const { return points_W_; }

 private:
  std::vector<Eigen::Vector3d> points_W_;
};

}  // namespace vireloc::sim
