#include "sim/world/furniture_catalog.hpp"

#include <cstdlib>
#include <sstream>
#include <vector>

namespace vireloc::sim {
namespace {

// Java .properties escapes: \uXXXX (kept as UTF-8), \t \n \\ and escaped separators.
std::string Unescape(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '\\' || i + 1 >= raw.size()) {
      out += raw[i];
      continue;
    }
    const char next = raw[++i];
    if (next == 'u' && i + 4 < raw.size()) {
      const unsigned code = static_cast<unsigned>(std::strtoul(raw.substr(i + 1, 4).c_str(), nullptr, 16));
      i += 4;
      if (code < 0x80) {
        out += static_cast<char>(code);
      } else if (code < 0x800) {
        out += static_cast<char>(0xC0 | (code >> 6));
        out += static_cast<char>(0x80 | (code & 0x3F));
      } else {
        out += static_cast<char>(0xE0 | (code >> 12));
        out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code & 0x3F));
      }
    } else if (next == 't') {
      out += '\t';
    } else if (next == 'n') {
      out += '\n';
    } else {
      out += next;
    }
  }
  return out;
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\f");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\f");
  return s.substr(begin, end - begin + 1);
}

// Logical lines: a trailing unescaped backslash continues the line.
std::map<std::string, std::string> ParseProperties(const std::string& text) {
  std::map<std::string, std::string> values;
  std::stringstream stream(text);
  std::string line, logical;
  while (std::getline(stream, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string trimmed = Trim(line);
    if (logical.empty() && (trimmed.empty() || trimmed[0] == '#' || trimmed[0] == '!')) continue;
    std::size_t backslashes = 0;
    while (backslashes < trimmed.size() && trimmed[trimmed.size() - 1 - backslashes] == '\\') {
      ++backslashes;
    }
    if (backslashes % 2 == 1) {
      logical += trimmed.substr(0, trimmed.size() - 1);
      continue;
    }
    logical += trimmed;
    std::size_t split = std::string::npos;
    for (std::size_t i = 0; i < logical.size(); ++i) {
      if (logical[i] == '\\') {
        ++i;
      } else if (logical[i] == '=' || logical[i] == ':') {
        split = i;
        break;
      }
    }
    if (split != std::string::npos) {
      values[Unescape(Trim(logical.substr(0, split)))] = Unescape(Trim(logical.substr(split + 1)));
    }
    logical.clear();
  }
  return values;
}

Result<double> ParseNumber(const std::map<std::string, std::string>& values, const std::string& key,
                           const std::string& source) {
  const auto it = values.find(key);
  if (it == values.end()) return Status::Error(source + ": " + key + " is missing");
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str()) {
    return Status::Error(source + ": " + key + " = '" + it->second + "' is not a number");
  }
  return value;
}

Result<Eigen::Matrix3d> ParseRotation(const std::string& text, const std::string& where) {
  std::stringstream stream(text);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 9; ++i) {
    if (!(stream >> rotation(i / 3, i % 3))) {
      return Status::Error(where + " = '" + text + "': expected 9 numbers (row-major 3x3)");
    }
  }
  return rotation;
}

// .properties files are ISO-8859-1 (non-Latin text comes as \\u escapes).
std::string Latin1ToUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      out += c;
    } else {
      out += static_cast<char>(0xC0 | (byte >> 6));
      out += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return out;
}

}  // namespace

Result<FurnitureCatalog> ParseFurnitureCatalog(const std::string& properties_text,
                                               const std::string& pack, const std::string& source) {
  const std::map<std::string, std::string> values = ParseProperties(Latin1ToUtf8(properties_text));
  FurnitureCatalog catalog;
  catalog.pack = pack;
  if (auto it = values.find("license"); it != values.end()) catalog.license = it->second;
  auto get = [&](const std::string& key) {
    const auto it = values.find(key);
    return it == values.end() ? std::string() : it->second;
  };
  for (int n = 1; values.count("id#" + std::to_string(n)) != 0; ++n) {
    std::string suffix(1, '#');
    suffix += std::to_string(n);
    FurnitureEntry entry;
    entry.catalog_id = get("id" + suffix);
    entry.key = entry.catalog_id.substr(entry.catalog_id.rfind('#') + 1);
    entry.name = get("name" + suffix);
    entry.category = get("category" + suffix);
    entry.tags = get("tags" + suffix);
    entry.creator = get("creator" + suffix);
    std::string model = get("model" + suffix);
    while (!model.empty() && model[0] == '/') model.erase(0, 1);
    if (model.empty()) return Status::Error(source + ": model" + suffix + " is missing");
    entry.model_path = model;
    auto width = ParseNumber(values, "width" + suffix, source);
    auto depth = ParseNumber(values, "depth" + suffix, source);
    auto height = ParseNumber(values, "height" + suffix, source);
    if (!width) return width.status();
    if (!depth) return depth.status();
    if (!height) return height.status();
    entry.width_cm = *width;
    entry.depth_cm = *depth;
    entry.height_cm = *height;
    if (values.count("elevation" + suffix) != 0) {
      auto elevation = ParseNumber(values, "elevation" + suffix, source);
      if (!elevation) return elevation.status();
      entry.elevation_cm = *elevation;
    }
    if (const std::string rotation = get("modelRotation" + suffix); !rotation.empty()) {
      auto parsed = ParseRotation(rotation, source + ": modelRotation" + suffix);
      if (!parsed) return parsed.status();
      entry.model_rotation = *parsed;
    }
    catalog.entries[entry.key] = std::move(entry);
  }
  if (catalog.entries.empty()) return Status::Error(source + ": no furniture entries (id#1 missing)");
  return catalog;
}

Result<std::pair<std::string, std::string>> SplitAssetReference(const std::string& reference) {
  const auto hash = reference.find('#');
  if (hash == std::string::npos || hash == 0 || hash + 1 >= reference.size() ||
      reference.find('#', hash + 1) != std::string::npos) {
    return Status::Error("'" + reference +
                         "' is not an asset reference: expected '<pack>#<key>', e.g. "
                         "'BlendSwap-CC-0#armchair'");
  }
  return std::make_pair(reference.substr(0, hash), reference.substr(hash + 1));
}

}  // namespace vireloc::sim
