#include "sim/cli/cli_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "vireloc/file_io.hpp"

namespace vireloc::cli {

Result<std::vector<double>> ParseNumberList(const std::string& flag, const std::string& text,
                                            std::size_t count, const std::string& rule) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value)) {
      return Status::Error(flag + " = " + text + ": " + rule);
    }
    values.push_back(value);
    start = comma + 1;
  }
  if (values.size() != count) return Status::Error(flag + " = " + text + ": " + rule);
  return values;
}

Result<Pose> ParseMountingPose(const std::string& text) {
  const std::string rule = "must be x,y,z,qx,qy,qz,qw with a unit quaternion";
  auto v = ParseNumberList("--X_BC", text, 7, rule);
  if (!v.ok()) return v.status();
  const Eigen::Quaterniond q((*v)[6], (*v)[3], (*v)[4], (*v)[5]);
  if (std::abs(q.norm() - 1.0) > 1e-3) return Status::Error("--X_BC = " + text + ": " + rule);
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  return X;
}

Result<std::vector<Detection>> LoadDetectionsJson(const std::string& path, int camera_id) {
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  return ParseDetectionsJson(std::string(bytes->begin(), bytes->end()), path, camera_id);
}

Result<std::vector<Detection>> ParseDetectionsJson(const std::string& text, const std::string& path,
                                                   int camera_id) {
  const nlohmann::json json = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (json.is_discarded() || !json.is_array())
    return Status::Error(path + ": must be a JSON array of detections");
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const nlohmann::json& item = json[i];
    const std::string where = path + ": [" + std::to_string(i) + "]";
    if (!item.is_object() || !item.contains("label") || !item["label"].is_string() ||
        !item.contains("box") || !item["box"].is_array() || item["box"].size() != 4) {
      return Status::Error(where +
                           ": needs \"label\" (string) and \"box\" ([x_min, y_min, x_max, y_max])");
    }
    Detection detection;
    detection.label = item["label"].get<std::string>();
    detection.camera_id = camera_id;
    double box[4];
    for (int k = 0; k < 4; ++k) {
      if (!item["box"][k].is_number()) return Status::Error(where + ".box: must be 4 numbers");
      box[k] = item["box"][k].get<double>();
    }
    detection.box = {box[0], box[1], box[2], box[3]};
    // value() would throw on a confidence that is not a number, past the file's name.
    if (item.contains("confidence") && !item["confidence"].is_number())
      return Status::Error(where + ".confidence: must be a number in [0, 1]");
    detection.confidence = item.value("confidence", 1.0);
    if (!detection.box.valid() || !std::isfinite(detection.confidence) ||
        detection.confidence < 0 || detection.confidence > 1) {
      return Status::Error(where +
                           ": box must have x_max > x_min, y_max > y_min; confidence in [0, 1]");
    }
    detections.push_back(detection);
  }
  return detections;
}

}  // namespace vireloc::cli
