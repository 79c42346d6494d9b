#include "vireloc/detections_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "vireloc/file_io.hpp"

namespace vireloc {

Result<std::vector<Detection>> LoadDetectionsFile(const std::string& path, int camera_id) {
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  return ParseDetectionsJson(std::string(bytes->begin(), bytes->end()), path, camera_id);
}

Result<std::vector<Detection>> ParseDetectionsJson(const std::string& text,
                                                   const std::string& where, int camera_id) {
  const nlohmann::json json = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (json.is_discarded() || !json.is_array())
    return Status::Error(where + ": must be a JSON array of detections");
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const nlohmann::json& item = json[i];
    const std::string entry = where + ": [" + std::to_string(i) + "]";
    if (!item.is_object() || !item.contains("label") || !item["label"].is_string() ||
        !item.contains("box") || !item["box"].is_array() || item["box"].size() != 4) {
      return Status::Error(entry +
                           ": needs \"label\" (string) and \"box\" ([x_min, y_min, x_max, y_max])");
    }
    Detection detection;
    detection.label = item["label"].get<std::string>();
    detection.camera_id = camera_id;
    double box[4];
    for (int k = 0; k < 4; ++k) {
      if (!item["box"][k].is_number()) return Status::Error(entry + ".box: must be 4 numbers");
      box[k] = item["box"][k].get<double>();
    }
    detection.box = {box[0], box[1], box[2], box[3]};
    // value() would throw on a confidence that is not a number, past the file's name.
    if (item.contains("confidence") && !item["confidence"].is_number())
      return Status::Error(entry + ".confidence: must be a number in [0, 1]");
    detection.confidence = item.value("confidence", 1.0);
    if (!detection.box.valid() || !std::isfinite(detection.confidence) ||
        detection.confidence < 0 || detection.confidence > 1) {
      return Status::Error(entry +
                           ": box must have x_max > x_min, y_max > y_min; confidence in [0, 1]");
    }
    detections.push_back(detection);
  }
  return detections;
}

std::string DetectionsToJson(const std::vector<Detection>& detections) {
  nlohmann::json json = nlohmann::json::array();
  for (const Detection& d : detections) {
    json.push_back({{"label", d.label},
                    {"box", {d.box.x_min_px, d.box.y_min_px, d.box.x_max_px, d.box.y_max_px}},
                    {"confidence", d.confidence}});
  }
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace vireloc
