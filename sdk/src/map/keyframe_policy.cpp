#include "map/keyframe_policy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vireloc::internal {

double NewWordFraction(const std::vector<std::uint32_t>& words,
                       const std::vector<std::uint32_t>& previous) {
  if (words.empty()) return 1.0;
  std::size_t fresh = 0;
  for (std::uint32_t w : words) {
    if (!std::binary_search(previous.begin(), previous.end(), w)) ++fresh;
  }
  return double(fresh) / double(words.size());
}

PolicyDecision DecideKeyframe(const KeyframePolicy& policy, const Pose* previous_X_WC,
                              const Pose& X_WC, double new_word_fraction) {
  if (!previous_X_WC) return {true, "first frame of this camera"};
  const double moved_m = (X_WC.translation() - previous_X_WC->translation()).norm();
  const double turned_deg = AngleBetween(*previous_X_WC, X_WC) * 180.0 / M_PI;
  char text[160];
  if (moved_m > policy.min_translation_m) {
    std::snprintf(text, sizeof text, "moved %.3f m > %.3f m", moved_m, policy.min_translation_m);
    return {true, text};
  }
  if (turned_deg > policy.min_rotation_deg) {
    std::snprintf(text, sizeof text, "turned %.2f deg > %.2f deg", turned_deg,
                  policy.min_rotation_deg);
    return {true, text};
  }
  if (new_word_fraction >= policy.min_new_word_fraction) {
    std::snprintf(text, sizeof text, "new words %.2f >= %.2f", new_word_fraction,
                  policy.min_new_word_fraction);
    return {true, text};
  }
  std::snprintf(text, sizeof text,
                "too close to the last keyframe: moved %.3f m, turned %.2f deg, new words %.2f",
                moved_m, turned_deg, new_word_fraction);
  return {false, text};
}

}  // namespace vireloc::internal
