#include "relocalization/guess_merge.hpp"

#include <algorithm>

#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

constexpr double kDuplicateDistanceM = 0.3;
constexpr double kDuplicateAngleRad = DegToRad(5.0);
// Object guesses explaining fewer detections come after all others: two boxes fit
// many places among like objects.
constexpr int kMinInterleavedSupport = 3;

bool SamePlace(const PoseGuess& a, const PoseGuess& b) { return IsDuplicate(a.X_WB, b.X_WB); }

bool Corroborated(const PoseGuess& object, const std::vector<PoseGuess>& points,
                  const LocalizerWindow& window) {
  return std::any_of(points.begin(), points.end(), [&](const PoseGuess& point) {
    return WithinWindow(point.X_WB, object.X_WB, window);
  });
}

}  // namespace

bool WithinWindow(const Pose& a, const Pose& b, const LocalizerWindow& window,
                  bool compare_heading) {
  return (a.translation() - b.translation()).norm() <= window.distance_m &&
         (!compare_heading || AngleBetween(a, b) <= DegToRad(window.angle_deg));
}

bool GuessesAgree(const PoseGuess& a, const PoseGuess& b, const LocalizerWindow& window) {
  return WithinWindow(a.X_WB, b.X_WB, window, a.heading_known && b.heading_known);
}

bool IsDuplicate(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() < kDuplicateDistanceM &&
         AngleBetween(a, b) < kDuplicateAngleRad;
}

std::vector<PoseGuess> SortPointGuesses(std::vector<PoseGuess> guesses) {
  // Metric guesses (scored by PnP inliers) before keyframe poses (scored by matches).
  std::stable_sort(guesses.begin(), guesses.end(), [](const PoseGuess& a, const PoseGuess& b) {
    if (a.metric != b.metric) return a.metric;
    return a.score > b.score;
  });
  return guesses;
}

std::vector<PoseGuess> SortObjectGuesses(std::vector<PoseGuess> guesses) {
  std::stable_sort(guesses.begin(), guesses.end(),
                   [](const PoseGuess& a, const PoseGuess& b) { return a.score < b.score; });
  return guesses;
}

std::vector<PoseGuess> Deduplicate(const std::vector<PoseGuess>& guesses, int top_k) {
  std::vector<PoseGuess> kept;
  for (const PoseGuess& guess : guesses) {
    if (static_cast<int>(kept.size()) >= top_k) break;
    const bool duplicate = std::any_of(
        kept.begin(), kept.end(), [&](const PoseGuess& other) { return SamePlace(guess, other); });
    if (!duplicate) kept.push_back(guess);
  }
  return kept;
}

std::vector<PoseGuess> MergeGuesses(const std::vector<PoseGuess>& points,
                                    const std::vector<PoseGuess>& objects,
                                    double object_trust_score, int top_k,
                                    const LocalizerWindow& window) {
  std::vector<PoseGuess> merged;
  // Metric point guesses first (SortPointGuesses put them at the front).
  std::size_t next_point = 0;
  while (next_point < points.size() && points[next_point].metric)
    merged.push_back(points[next_point++]);
  std::vector<PoseGuess> other_objects, weak_objects;
  for (const PoseGuess& object : objects) {
    const bool trusted = object.score <= object_trust_score && Corroborated(object, points, window);
    (trusted                                   ? merged
     : object.matches < kMinInterleavedSupport ? weak_objects
                                               : other_objects)
        .push_back(object);
  }
  std::size_t next_object = 0;
  while (next_point < points.size() || next_object < other_objects.size()) {
    if (next_point < points.size()) merged.push_back(points[next_point++]);
    if (next_object < other_objects.size()) merged.push_back(other_objects[next_object++]);
  }
  merged.insert(merged.end(), weak_objects.begin(), weak_objects.end());
  return Deduplicate(merged, top_k);
}

}  // namespace vireloc::internal
