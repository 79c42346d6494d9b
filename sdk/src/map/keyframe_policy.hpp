// The keyframe policy as a pure function, so it is tested without images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::internal {

// Share of `words` (sorted) missing from `previous` (sorted); 1 when `words` is empty.
double NewWordFraction(const std::vector<std::uint32_t>& words,
                       const std::vector<std::uint32_t>& previous);

struct PolicyDecision {
  bool keep = false;
  std::string reason;
};

// `previous_X_WC` is null for a camera's first frame. Feature count is checked by
// the caller (it decides before computing words).
PolicyDecision DecideKeyframe(const KeyframePolicy& policy, const Pose* previous_X_WC,
                              const Pose& X_WC, double new_word_fraction);

}  // namespace vireloc::internal
