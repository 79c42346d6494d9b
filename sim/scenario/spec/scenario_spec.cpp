#include "sim/scenario/spec/scenario_spec.hpp"

namespace vireloc::sim {

const char* ToString(FeatureMode mode) {
  switch (mode) {
    case FeatureMode::kPoints:
      return "points";
    case FeatureMode::kObjects:
      return "objects";
    case FeatureMode::kBoth:
      return "both";
  }
  return "?";
}

const char* ToString(LocalizerKind kind) { return kind == LocalizerKind::k3D ? "3d" : "2d"; }

const char* ToString(PathSpec::Source source) {
  switch (source) {
    case PathSpec::Source::kWaypoints:
      return "waypoints";
    case PathSpec::Source::kCoverage:
      return "coverage";
    case PathSpec::Source::kLane:
      return "lane";
    case PathSpec::Source::kKeypoints:
      return "keypoints";
  }
  return "?";
}

}  // namespace vireloc::sim
