// The LiDAR-only global search on a 3D point cloud: NDT from a lattice of seeds over
// the whole map. NDT converges only from a seed within a few metres and some tens of
// degrees, so the seeds cover every spot of the map where the robot could stand (2D
// cells of the cloud holding ground returns) at `spacing_m` and every `heading_step_deg`.
// Registering thousands of seeds would take minutes per attempt, so it searches coarse
// to fine: every seed is scored on the coarsest NDT map as it stands (cheap), and only
// the `refine_count` best are registered by the robot's own localizer; of those its
// acceptance rule passes, the best score wins (as the 2D search takes the best match
// over the map). Reads only the map and the scan.
#pragma once

#include <memory>
#include <vector>

#include "sim/localizer/global_search.hpp"
#include "sim/localizer/ndt_localizer_3d.hpp"

namespace vireloc::sim {

struct GlobalSearchOptions3D {
  double spacing_m = 4.0;          // lattice step: the farthest spot is 2.8 m from a seed
  double heading_step_deg = 30.0;  // the farthest heading is 15 deg from a seed's
  int refine_count = 16;           // seeds registered with the full NDT
};

class GlobalSearch3D final : public GlobalSearch {
 public:
  // The seeds from `map_points_W`; the localizer built from the same points with the
  // robot's `options`. Errors: an empty map, bad options, no ground in the map.
  static Result<std::unique_ptr<GlobalSearch3D>> Create(
      const std::vector<Eigen::Vector3d>& map_points_W, const NdtLocalizerOptions3D& options,
      const GlobalSearchOptions3D& search = {});

  Result<PrimaryLocalization> Localize(const LidarPoints& scan) const override;
  std::string Description() const override;

  const std::vector<Pose>& seeds_X_WB() const { return seeds_X_WB_; }

 private:
  GlobalSearch3D(std::unique_ptr<NdtLocalizer3D> localizer, std::vector<Pose> seeds,
                 GlobalSearchOptions3D search)
      : localizer_(std::move(localizer)), seeds_X_WB_(std::move(seeds)), search_(search) {}
  std::unique_ptr<NdtLocalizer3D> localizer_;
  std::vector<Pose> seeds_X_WB_;
  GlobalSearchOptions3D search_;
};

}  // namespace vireloc::sim
