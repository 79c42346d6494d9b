#include "planning/map_server_yaml.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

namespace vireloc::internal {
namespace {

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// Removes a trailing `# comment` that is not inside quotes.
std::string StripComment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    *value = std::stod(text, &used);
  } catch (...) {
    return false;
  }
  return used == text.size() && std::isfinite(*value);
}

struct Entry {
  std::string value;
  int line = 0;
};

class Fields {
 public:
  Fields(std::map<std::string, Entry> entries, std::string source)
      : entries_(std::move(entries)), source_(std::move(source)) {}

  Status Error(const std::string& key, const std::string& rule) const {
    const auto it = entries_.find(key);
    if (it == entries_.end()) return Status::Error(source_ + ": " + key + ": " + rule);
    return Status::Error(source_ + ":" + std::to_string(it->second.line) + ": " + key + " = " +
                         it->second.value + ": " + rule);
  }
  bool Has(const std::string& key) const { return entries_.count(key) > 0; }
  const std::string& Raw(const std::string& key) const { return entries_.at(key).value; }

  Status Number(const std::string& key, double min, double max, double* out) const {
    if (!Has(key)) return Error(key, "missing required field");
    if (!ParseNumber(Raw(key), out)) return Error(key, "must be a number");
    if (*out < min || *out > max) {
      std::ostringstream rule;
      rule << "must be in [" << min << ", " << max << "]";
      return Error(key, rule.str());
    }
    return Status::Ok();
  }

 private:
  std::map<std::string, Entry> entries_;
  std::string source_;
};

Result<std::map<std::string, Entry>> SplitLines(const std::string& text,
                                                 const std::string& source) {
  std::map<std::string, Entry> entries;
  std::istringstream in(text);
  std::string raw;
  int line_number = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string line = Trim(StripComment(raw));
    if (line.empty() || line == "---") continue;
    const std::string where = source + ":" + std::to_string(line_number) + ": ";
    if (raw.find_first_not_of(" \t") != 0) {
      return Status::Error(where + "indented line '" + line +
                           "': only top-level `key: value` lines are allowed");
    }
    const auto colon = line.find(':');
    if (colon == std::string::npos || colon == 0) {
      return Status::Error(where + "'" + line + "': expected `key: value`");
    }
    const std::string key = Trim(line.substr(0, colon));
    const std::string value = Trim(line.substr(colon + 1));
    if (value.empty()) return Status::Error(where + key + ": missing value");
    if (entries.count(key)) {
      return Status::Error(where + key + ": duplicate key (first on line " +
                           std::to_string(entries[key].line) + ")");
    }
    entries[key] = Entry{value, line_number};
  }
  return entries;
}

Status ParseOrigin(const Fields& fields, MapServerYaml* yaml) {
  if (!fields.Has("origin")) return fields.Error("origin", "missing required field");
  std::string text = fields.Raw("origin");
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') {
    return fields.Error("origin", "must be a list [x, y, yaw]");
  }
  text = text.substr(1, text.size() - 2);
  std::vector<double> numbers;
  std::istringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    double v = 0;
    if (!ParseNumber(Trim(part), &v)) return fields.Error("origin", "elements must be numbers");
    numbers.push_back(v);
  }
  if (numbers.size() != 3) return fields.Error("origin", "must have exactly 3 numbers [x, y, yaw]");
  yaml->origin_x_m = numbers[0];
  yaml->origin_y_m = numbers[1];
  yaml->origin_yaw_rad = numbers[2];
  return Status::Ok();
}

Status ParseImage(const Fields& fields, MapServerYaml* yaml) {
  if (!fields.Has("image")) return fields.Error("image", "missing required field");
  std::string text = fields.Raw("image");
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'')) {
    if (text.back() != text.front()) return fields.Error("image", "unterminated quote");
    text = text.substr(1, text.size() - 2);
  }
  if (text.empty()) return fields.Error("image", "must name an image file");
  yaml->image = text;
  return Status::Ok();
}

Status ParseFlags(const Fields& fields, MapServerYaml* yaml) {
  if (!fields.Has("negate")) return fields.Error("negate", "missing required field");
  const std::string& negate = fields.Raw("negate");
  if (negate == "0" || negate == "false") {
    yaml->negate = false;
  } else if (negate == "1" || negate == "true") {
    yaml->negate = true;
  } else {
    return fields.Error("negate", "must be 0 or 1");
  }
  if (fields.Has("mode")) {
    const std::string& mode = fields.Raw("mode");
    if (mode == "trinary") {
      yaml->mode = MapMode::kTrinary;
    } else if (mode == "scale") {
      yaml->mode = MapMode::kScale;
    } else if (mode == "raw") {
      yaml->mode = MapMode::kRaw;
    } else {
      return fields.Error("mode", "must be trinary, scale or raw");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<MapServerYaml> ParseMapServerYaml(const std::string& text, const std::string& source) {
  auto entries = SplitLines(text, source);
  if (!entries.ok()) return entries.status();
  static const char* const kKnown[] = {"image",         "resolution",  "origin", "negate",
                                       "occupied_thresh", "free_thresh", "mode"};
  for (const auto& [key, entry] : *entries) {
    bool known = false;
    for (const char* k : kKnown) known = known || key == k;
    if (!known) {
      return Status::Error(source + ":" + std::to_string(entry.line) + ": unknown key '" + key +
                           "' (allowed: image, resolution, origin, negate, occupied_thresh, "
                           "free_thresh, mode)");
    }
  }
  const Fields fields(std::move(*entries), source);
  MapServerYaml yaml;
  if (Status s = ParseImage(fields, &yaml); !s.ok()) return s;
  if (Status s = fields.Number("resolution", 1e-6, 1e6, &yaml.resolution_m); !s.ok()) return s;
  if (Status s = ParseOrigin(fields, &yaml); !s.ok()) return s;
  if (Status s = ParseFlags(fields, &yaml); !s.ok()) return s;
  if (Status s = fields.Number("occupied_thresh", 0.0, 1.0, &yaml.occupied_thresh); !s.ok()) {
    return s;
  }
  if (Status s = fields.Number("free_thresh", 0.0, 1.0, &yaml.free_thresh); !s.ok()) return s;
  if (!(yaml.free_thresh < yaml.occupied_thresh)) {
    return fields.Error("free_thresh", "must be below occupied_thresh = " +
                                           fields.Raw("occupied_thresh"));
  }
  return yaml;
}

std::string FormatMapServerYaml(const MapServerYaml& yaml) {
  char buffer[512];
  const char* mode = yaml.mode == MapMode::kRaw ? "raw" : yaml.mode == MapMode::kScale ? "scale"
                                                                                      : "trinary";
  std::snprintf(buffer, sizeof(buffer),
                "image: %s\nmode: %s\nresolution: %.9g\norigin: [%.9g, %.9g, %.9g]\n"
                "negate: %d\noccupied_thresh: %.9g\nfree_thresh: %.9g\n",
                yaml.image.c_str(), mode, yaml.resolution_m, yaml.origin_x_m, yaml.origin_y_m,
                yaml.origin_yaw_rad, yaml.negate ? 1 : 0, yaml.occupied_thresh, yaml.free_thresh);
  return buffer;
}

}  // namespace vireloc::internal
