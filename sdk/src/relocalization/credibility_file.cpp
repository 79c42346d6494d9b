// The credibility model file: JSON with every feature named, strict on load.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "vireloc/credibility.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc {
namespace {

constexpr const char* kFormat = "vireloc-credibility";
constexpr int kVersion = 1;

Status CheckTopLevel(const nlohmann::json& json, const std::string& path) {
  if (!json.is_object()) return Status::Error(path + ": top level must be an object");
  static const std::set<std::string> allowed = {"format", "version", "provenance", "weights"};
  for (const auto& item : json.items()) {
    if (!allowed.count(item.key()))
      return Status::Error(path + ": unknown key '" + item.key() +
                           "' (allowed: format, version, provenance, weights)");
  }
  if (!json.contains("format") || json["format"] != kFormat)
    return Status::Error(path + ": format: must be \"" + std::string(kFormat) + "\"");
  if (!json.contains("version") || !json["version"].is_number_integer() ||
      json["version"].get<long long>() != kVersion)
    return Status::Error(path + ": version: must be " + std::to_string(kVersion));
  if (json.contains("provenance") && !json["provenance"].is_string())
    return Status::Error(path + ": provenance: must be a string");
  if (!json.contains("weights") || !json["weights"].is_object())
    return Status::Error(path + ": weights: must be an object {feature: weight, ...}");
  return Status::Ok();
}

// JSON readers keep the last of repeated keys silently; a model file with a weight given
// twice is an error instead. The document (discarded when not JSON), and in `repeated`
// the first repeated key, or "".
nlohmann::json ParseNotingRepeatedKeys(const std::vector<std::uint8_t>& bytes,
                                       std::string* repeated_key) {
  std::vector<std::set<std::string>> open_objects;
  std::string& repeated = *repeated_key;
  const auto callback = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) open_objects.emplace_back();
    if (event == Event::object_end && !open_objects.empty()) open_objects.pop_back();
    if (event == Event::key && !open_objects.empty() && repeated.empty() &&
        !open_objects.back().insert(parsed.get<std::string>()).second)
      repeated = parsed.get<std::string>();
    return true;
  };
  return nlohmann::json::parse(bytes.begin(), bytes.end(), callback, false);
}

}  // namespace

Status SaveCredibilityModel(const std::string& path, const CredibilityModel& model) {
  nlohmann::json weights = nlohmann::json::object();
  for (int i = 0; i < kCredibilityFeatureCount; ++i) {
    if (!std::isfinite(model.weights[i]))
      return Status::Error(path + ": weight " + CredibilityFeatureNames()[i] + " is not finite");
    weights[CredibilityFeatureNames()[i]] = model.weights[i];
  }
  const nlohmann::json json = {{"format", kFormat},
                               {"version", kVersion},
                               {"provenance", model.provenance},
                               {"weights", weights}};
  const std::string text =
      json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  return WriteFileAtomically(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

Result<CredibilityModel> LoadCredibilityModel(const std::string& path) {
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  std::string repeated;
  const nlohmann::json json = ParseNotingRepeatedKeys(*bytes, &repeated);
  if (json.is_discarded()) return Status::Error(path + ": not valid JSON");
  if (!repeated.empty()) return Status::Error(path + ": key '" + repeated + "' given twice");
  if (Status ok = CheckTopLevel(json, path); !ok.ok()) return ok;
  const nlohmann::json& weights = json["weights"];
  CredibilityModel model;
  if (json.contains("provenance")) model.provenance = json["provenance"].get<std::string>();
  const auto& names = CredibilityFeatureNames();
  for (const auto& item : weights.items()) {
    if (std::find(names.begin(), names.end(), item.key()) == names.end())
      return Status::Error(path + ": weights." + item.key() + ": not a credibility feature");
  }
  for (int i = 0; i < kCredibilityFeatureCount; ++i) {
    const std::string where = path + ": weights." + names[i];
    if (!weights.contains(names[i])) return Status::Error(where + ": missing");
    const nlohmann::json& value = weights[names[i]];
    if (!value.is_number())
      return Status::Error(where + " = " + value.dump() + ": must be a number");
    model.weights[i] = value.get<double>();
    if (!std::isfinite(model.weights[i])) return Status::Error(where + ": must be finite");
  }
  return model;
}

}  // namespace vireloc
