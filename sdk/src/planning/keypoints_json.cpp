// LoadKeyPointsJson: {"keypoints": [{"x": .., "y": ..}, ...]}, strict.
#include <cmath>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc {
namespace {

Result<double> Coordinate(const nlohmann::json& point, const char* key, const std::string& where) {
  if (!point.contains(key)) return Status::Error(where + "." + key + ": missing");
  const auto& value = point.at(key);
  if (!value.is_number()) return Status::Error(where + "." + key + " = " + value.dump() + ": must be a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) return Status::Error(where + "." + key + ": must be finite");
  return v;
}

}  // namespace

Result<std::vector<Eigen::Vector2d>> LoadKeyPointsJson(const std::string& json_path) {
  auto bytes = internal::ReadWholeFile(json_path);
  if (!bytes.ok()) return bytes.status();
  const nlohmann::json json = nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false);
  if (json.is_discarded()) return Status::Error(json_path + ": not valid JSON");
  if (!json.is_object()) return Status::Error(json_path + ": top level must be an object");
  for (const auto& item : json.items()) {
    if (item.key() != "keypoints") {
      return Status::Error(json_path + ": unknown key '" + item.key() + "' (allowed: keypoints)");
    }
  }
  if (!json.contains("keypoints") || !json["keypoints"].is_array()) {
    return Status::Error(json_path + ": keypoints: must be an array of {\"x\": .., \"y\": ..}");
  }
  std::vector<Eigen::Vector2d> points;
  const auto& list = json["keypoints"];
  if (list.size() > kMaxKeyPoints) {
    return Status::Error(json_path + ": keypoints has " + std::to_string(list.size()) +
                         " entries: at most " + std::to_string(kMaxKeyPoints) + " (kMaxKeyPoints)");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = json_path + ": keypoints[" + std::to_string(i) + "]";
    const auto& point = list[i];
    if (!point.is_object()) return Status::Error(where + ": must be an object {\"x\": .., \"y\": ..}");
    for (const auto& item : point.items()) {
      if (item.key() != "x" && item.key() != "y") {
        return Status::Error(where + ": unknown key '" + item.key() + "' (allowed: x, y)");
      }
    }
    auto x = Coordinate(point, "x", where);
    if (!x.ok()) return x.status();
    auto y = Coordinate(point, "y", where);
    if (!y.ok()) return y.status();
    points.emplace_back(*x, *y);
  }
  if (points.size() < 2) {
    return Status::Error(json_path + ": keypoints has " + std::to_string(points.size()) +
                         " entries: need at least 2");
  }
  return points;
}

}  // namespace vireloc
