// The LiDAR-only global search on a 2D grid: the whole map at every heading
// (Cartographer's global localization, branch and bound over the full submap), with
// the robot's own grid, matcher and acceptance score, and no guess at all.
#pragma once

#include <memory>

#include "sim/localizer/global_search.hpp"
#include "sim/localizer/grid_localizer_2d.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

class GlobalSearch2D final : public GlobalSearch {
 public:
  // `options` as the robot's localizer has them; the search window becomes the whole
  // map (from its centre, half its diagonal, every heading) and the prior on the
  // distance from a guess is switched off (there is no guess). Errors as
  // GridLocalizer2D::Create.
  static Result<GlobalSearch2D> Create(const GridMap& map, const GridLocalizerOptions2D& options);

  // The best match over the whole map, accepted at the localizer's min_score, or not
  // found. Thread-safe (const).
  Result<PrimaryLocalization> Localize(const LidarPoints& scan) const override;
  std::string Description() const override;

 private:
  GlobalSearch2D(std::unique_ptr<GridLocalizer2D> localizer, Pose X_W_centre)
      : localizer_(std::move(localizer)), X_W_centre_(X_W_centre) {}
  std::shared_ptr<GridLocalizer2D> localizer_;
  Pose X_W_centre_;
};

}  // namespace vireloc::sim
