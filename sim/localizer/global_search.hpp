// What a LiDAR-only robot does when it is lost: search its whole map for where the
// current scan fits, with no guess at all. The honest baseline the add-on's guesses are
// measured against (GlobalSearch2D on a grid, GlobalSearch3D on a point cloud). It
// never reads ground truth: only the map and the scan.
#pragma once

#include <string>

#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

class GlobalSearch {
 public:
  virtual ~GlobalSearch() = default;
  // The best match over the whole map, accepted by the localizer's own rule, or not
  // found (guess_index -1: no guess was given). Thread-safe (const).
  virtual Result<PrimaryLocalization> Localize(const LidarPoints& scan) const = 0;
  // What was searched, for reports ("whole grid, every heading (branch and bound)").
  virtual std::string Description() const = 0;
};

}  // namespace vireloc::sim
