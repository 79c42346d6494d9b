#include "sim/scenario/guess_merge.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::sim {
namespace {

constexpr double kDuplicateDistanceM = 0.3;
constexpr double kDuplicateAngleRad = 5.0 * M_PI / 180.0;

bool SamePlace(const RankedGuess& a, const RankedGuess& b) {
  return (a.X_WB.translation() - b.X_WB.translation()).norm() < kDuplicateDistanceM &&
         AngleBetween(a.X_WB, b.X_WB) < kDuplicateAngleRad;
}

bool Corroborated(const RankedGuess& object, const std::vector<RankedGuess>& points, const AgreementWindow& window) {
  return std::any_of(points.begin(), points.end(), [&](const RankedGuess& point) {
    return (point.X_WB.translation() - object.X_WB.translation()).norm() <= window.distance_m &&
           AngleBetween(point.X_WB, object.X_WB) <= window.angle_rad;
  });
}

}  // namespace

std::vector<RankedGuess> SortPointGuesses(std::vector<RankedGuess> guesses) {
  std::stable_sort(guesses.begin(), guesses.end(),
                   [](const RankedGuess& a, const RankedGuess& b) { return a.score > b.score; });
  return guesses;
}

std::vector<RankedGuess> SortObjectGuesses(std::vector<RankedGuess> guesses) {
  std::stable_sort(guesses.begin(), guesses.end(),
                   [](const RankedGuess& a, const RankedGuess& b) { return a.score < b.score; });
  return guesses;
}

std::vector<RankedGuess> Deduplicate(const std::vector<RankedGuess>& guesses, int top_k) {
  std::vector<RankedGuess> kept;
  for (const RankedGuess& guess : guesses) {
    if (static_cast<int>(kept.size()) >= top_k) break;
    const bool duplicate =
        std::any_of(kept.begin(), kept.end(), [&](const RankedGuess& other) { return SamePlace(guess, other); });
    if (!duplicate) kept.push_back(guess);
  }
  return kept;
}

std::vector<RankedGuess> MergeGuesses(const std::vector<RankedGuess>& points,
                                      const std::vector<RankedGuess>& objects, double object_trust_score,
                                      int top_k, const AgreementWindow& window) {
  constexpr int kMinInterleavedSupport = 3;  // fewer: after all others
  std::vector<RankedGuess> merged;
  std::vector<RankedGuess> other_objects, weak_objects;
  for (const RankedGuess& object : objects) {
    const bool trusted = object.score <= object_trust_score && Corroborated(object, points, window);
    (trusted                                   ? merged
     : object.support < kMinInterleavedSupport ? weak_objects
                                               : other_objects)
        .push_back(object);
  }
  std::size_t next_point = 0, next_object = 0;
  while (next_point < points.size() || next_object < other_objects.size()) {
    if (next_point < points.size()) merged.push_back(points[next_point++]);
    if (next_object < other_objects.size()) merged.push_back(other_objects[next_object++]);
  }
  merged.insert(merged.end(), weak_objects.begin(), weak_objects.end());
  return Deduplicate(merged, top_k);
}

}  // namespace vireloc::sim
