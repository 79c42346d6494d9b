// MappingPath <-> JSON (nlohmann_json), and the names of segment reasons.
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "vireloc/mapping_path.hpp"

namespace vireloc {

const char* SegmentReasonName(SegmentReason reason) {
  switch (reason) {
    case SegmentReason::kCorridor: return "corridor";
    case SegmentReason::kKeyPointLeg: return "keypoint_leg";
    case SegmentReason::kKeyPointReverse: return "keypoint_reverse";
    case SegmentReason::kCoverageSweep: return "coverage_sweep";
    case SegmentReason::kLaneChange: return "lane_change";
    case SegmentReason::kCellTransit: return "cell_transit";
    case SegmentReason::kSpin: return "spin";
  }
  return "unknown";
}

std::string MappingPathToJson(const MappingPath& path) {
  nlohmann::ordered_json json;
  json["frame"] = "map";
  json["poses"] = nlohmann::ordered_json::array();
  for (const PathPose& pose : path.poses) {
    json["poses"].push_back({{"x", pose.x_m}, {"y", pose.y_m}, {"yaw", pose.yaw_rad}});
  }
  json["segments"] = nlohmann::ordered_json::array();
  for (const PathSegment& segment : path.segments) {
    json["segments"].push_back({{"first_pose", segment.first_pose},
                                {"last_pose", segment.last_pose},
                                {"reason", SegmentReasonName(segment.reason)},
                                {"detail", segment.detail}});
  }
  const PathMetrics& m = path.metrics;
  json["metrics"] = {{"length_m", m.length_m},
                     {"turns", m.turns},
                     {"total_rotation_rad", m.total_rotation_rad},
                     {"coverage_radius_m", m.coverage_radius_m},
                     {"coverage_fraction", m.coverage_fraction},
                     {"reachable_coverage_fraction", m.reachable_coverage_fraction},
                     {"free_cells", m.free_cells},
                     {"covered_free_cells", m.covered_free_cells},
                     {"repeated_length_m", m.repeated_length_m},
                     {"min_clearance_m", m.min_clearance_m},
                     {"compute_time_ms", m.compute_time_ms}};
  json["keypoint_adjustments"] = nlohmann::ordered_json::array();
  for (const KeyPointAdjustment& a : path.keypoint_adjustments) {
    json["keypoint_adjustments"].push_back({{"index", a.index},
                                            {"requested", {a.requested_W.x(), a.requested_W.y()}},
                                            {"used", {a.used_W.x(), a.used_W.y()}},
                                            {"deviation_m", a.deviation_m}});
  }
  json["notes"] = path.notes;
  return json.dump(1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Status SaveMappingPathJson(const MappingPath& path, const std::string& json_path) {
  const std::string text = MappingPathToJson(path) + "\n";
  return internal::WriteFileAtomically(json_path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace vireloc
