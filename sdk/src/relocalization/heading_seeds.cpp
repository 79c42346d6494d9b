#include "relocalization/heading_seeds.hpp"

#include <algorithm>
#include <cmath>

#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

// 0, +step, -step, +2 step, ...: nearest the keyframe's heading first.
std::vector<double> HeadingOffsetsRad(double window_deg) {
  const int headings =
      static_cast<int>(std::ceil(360.0 / (2.0 * std::max(window_deg, 1.0)) - 1e-9));
  std::vector<double> offsets_rad = {0.0};
  for (int k = 1; k < headings; ++k) {
    const int steps = (k + 1) / 2 * (k % 2 ? 1 : -1);
    offsets_rad.push_back(steps * 2.0 * kPi / headings);
  }
  return offsets_rad;
}

}  // namespace

bool IsUpwardCamera(const Pose& X_BC, double min_elevation_deg) {
  const double axis_z = X_BC.rotation().col(2).z();
  return std::asin(std::clamp(axis_z, -1.0, 1.0)) >= DegToRad(min_elevation_deg);
}

LocalizerSeeds SeedsFromGuesses(const std::vector<PoseGuess>& guesses, double window_deg) {
  LocalizerSeeds out;
  const std::vector<double> all_headings_rad = HeadingOffsetsRad(window_deg);
  const std::vector<double> own_heading_rad = {0.0};
  for (std::size_t i = 0; i < guesses.size(); ++i) {
    for (double offset_rad : guesses[i].heading_known ? own_heading_rad : all_headings_rad) {
      // Turned about the base's own z axis: same position, another heading.
      out.seeds_X_WB.push_back(guesses[i].X_WB * PlanarPose(0.0, 0.0, offset_rad));
      out.guess_rank.push_back(static_cast<int>(i));
    }
  }
  return out;
}

}  // namespace vireloc::internal
