// The 3D primary-localizer stand-in (LIO-SAM + NDT-like): registers the current
// 3D scan to NDT maps (coarse then fine voxels) from each guess in turn, and
// accepts the first guess whose registration ends with enough inliers and within
// the correction window. Like the real thing it converges only from a seed within
// a few metres. It reads only the map, the scan and the guesses.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/localizer/ndt_map_3d.hpp"
#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

struct NdtLocalizerOptions3D {
  std::vector<double> voxel_sizes_m{4.0, 2.0, 1.0};  // coarse to fine
  int min_points_per_voxel = 6;
  int iterations_per_level = 8;     // re-association rounds
  double scan_voxel_size_m = 0.3;   // scan thinning
  double max_point_range_m = 60.0;
  // Accept when this share of scan points lies within the 95% ellipsoid (chi2 3 dof)
  // of its fine voxel's Gaussian...
  double min_inlier_ratio = 0.6;
  // ... and registration moved the guess by at most this much.
  double max_correction_m = 5.0;
  int min_points = 50;
  // The floor matches the floor anywhere: on an open lawn almost every return is
  // ground, and a seed 70 m away would pass the ratio above. So the ratio must also
  // hold for the structure points alone (higher than this above the base, B's z up),
  // and a scan needs this many of them to be verified at all.
  double structure_min_height_m = 0.3;
  int min_structure_points = 50;
};

class NdtLocalizer3D final : public PrimaryLocalizer {
 public:
  // Builds one NDT map per voxel size from the map points in W.
  static Result<std::unique_ptr<NdtLocalizer3D>> Create(const std::vector<Eigen::Vector3d>& map_points_W,
                                                        const NdtLocalizerOptions3D& options);
  ~NdtLocalizer3D() override;

  // See PrimaryLocalizer; score = the smaller of the inlier ratios of all points and
  // of the structure points. Thread-safe (const, no state).
  Result<PrimaryLocalization> Localize(const std::vector<Pose>& guesses_X_WB,
                                       const LidarPoints& scan) const override;
  std::string Name() const override { return "ndt_3d"; }

  // The acceptance score (as Localize's) of the scan at each pose as it stands, on the
  // coarsest map and without registration: a cheap first pass over many candidate
  // poses (GlobalSearch3D). 0 for every pose when the scan has too few points.
  std::vector<double> CoarseScores(const std::vector<Pose>& candidates_X_WB,
                                   const LidarPoints& scan) const;

 private:
  struct Impl;
  explicit NdtLocalizer3D(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc::sim
