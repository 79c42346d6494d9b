// What a LiDAR-only robot does when it is lost: search its whole map at every heading
// for where the current scan fits (Cartographer's global localization, branch and
// bound over the full submap). The honest baseline against which the add-on's guesses
// are measured: same grid, same matcher, same acceptance score, no guess at all.
// It never reads ground truth: only the map and the scan.
#pragma once

#include <memory>

#include "sim/localizer/grid_localizer_2d.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

class GlobalSearch2D {
 public:
  // `options` as the robot's localizer has them; the search window becomes the whole
  // map (from its centre, half its diagonal, every heading) and the prior on the
  // distance from a guess is switched off (there is no guess). Errors as
  // GridLocalizer2D::Create.
  static Result<GlobalSearch2D> Create(const GridMap& map, const GridLocalizerOptions2D& options);

  // The best match over the whole map, accepted at the localizer's min_score, or not
  // found. Thread-safe (const).
  Result<PrimaryLocalization> Localize(const LidarPoints& scan) const;

  // "whole grid, every heading (branch and bound)" for reports.
  static const char* Description();

 private:
  GlobalSearch2D(std::unique_ptr<GridLocalizer2D> localizer, Pose X_W_centre)
      : localizer_(std::move(localizer)), X_W_centre_(X_W_centre) {}
  std::shared_ptr<GridLocalizer2D> localizer_;
  Pose X_W_centre_;
};

}  // namespace vireloc::sim
