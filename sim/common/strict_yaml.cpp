#include "sim/common/strict_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vireloc::sim::rig_yaml {
namespace {

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

[[noreturn]] void Throw(const std::string& file, const std::string& field, const std::string& value,
                        const std::string& rule) {
  throw ConfigError(file + ": " + field + " = " + value + ": " + rule);
}

}  // namespace

std::string DescribeYaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(missing)";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node;
  std::string text = out.c_str();
  std::replace(text.begin(), text.end(), '\n', ' ');
  constexpr std::size_t kMaxChars = 80;
  if (text.size() > kMaxChars) text = text.substr(0, kMaxChars) + "...";
  return text;
}

StrictYamlMap::StrictYamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    Throw(file_, path_.empty() ? "(top level)" : path_, DescribeYaml(node_),
          "must be a mapping of key: value");
  }
}

bool StrictYamlMap::Has(const std::string& key) const {
  const YAML::Node value = node_[key];
  return value.IsDefined() && !value.IsNull();
}

std::string StrictYamlMap::FieldName(const std::string& key) const { return Join(path_, key); }

YAML::Node StrictYamlMap::Take(const std::string& key) {
  used_.push_back(key);
  YAML::Node value = node_[key];
  if (!value.IsDefined() || value.IsNull())
    Throw(file_, FieldName(key), "(missing)", "is required");
  return value;
}

void StrictYamlMap::Fail(const std::string& key, const std::string& rule) const {
  Throw(file_, FieldName(key), DescribeYaml(node_[key]), rule);
}

double StrictYamlMap::Double(const std::string& key) {
  const YAML::Node value = Take(key);
  double number = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) ||
      !std::isfinite(number)) {
    Fail(key, "must be a finite number");
  }
  return number;
}

int StrictYamlMap::Int(const std::string& key) {
  const YAML::Node value = Take(key);
  int number = 0;
  if (!value.IsScalar() || !YAML::convert<int>::decode(value, number)) {
    Fail(key, "must be an integer");
  }
  return number;
}

bool StrictYamlMap::Bool(const std::string& key) {
  const YAML::Node value = Take(key);
  bool flag = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, flag)) {
    Fail(key, "must be true or false");
  }
  return flag;
}

std::string StrictYamlMap::String(const std::string& key) {
  const YAML::Node value = Take(key);
  if (!value.IsScalar() || value.Scalar().empty()) Fail(key, "must be a non-empty string");
  return value.Scalar();
}

std::vector<double> StrictYamlMap::Doubles(const std::string& key, int expected_size) {
  const YAML::Node value = Take(key);
  if (!value.IsSequence()) Fail(key, "must be a list of numbers");
  std::vector<double> numbers;
  for (const YAML::Node& item : value) {
    double number = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, number) ||
        !std::isfinite(number)) {
      Fail(key, "every entry must be a finite number");
    }
    numbers.push_back(number);
  }
  if (expected_size >= 0 && static_cast<int>(numbers.size()) != expected_size) {
    Fail(key, "must have " + std::to_string(expected_size) + " numbers");
  }
  return numbers;
}

YAML::Node StrictYamlMap::Node(const std::string& key) { return Take(key); }

StrictYamlMap StrictYamlMap::Map(const std::string& key) {
  return StrictYamlMap(Take(key), file_, FieldName(key));
}

double StrictYamlMap::DoubleOr(const std::string& key, double fallback) {
  if (!Has(key)) {
    used_.push_back(key);
    return fallback;
  }
  return Double(key);
}

int StrictYamlMap::IntOr(const std::string& key, int fallback) {
  if (!Has(key)) {
    used_.push_back(key);
    return fallback;
  }
  return Int(key);
}

bool StrictYamlMap::BoolOr(const std::string& key, bool fallback) {
  if (!Has(key)) {
    used_.push_back(key);
    return fallback;
  }
  return Bool(key);
}

std::string StrictYamlMap::StringOr(const std::string& key, const std::string& fallback) {
  if (!Has(key)) {
    used_.push_back(key);
    return fallback;
  }
  return String(key);
}

void StrictYamlMap::AllowOnly(const std::vector<std::string>& allowed) const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string names;
      for (const std::string& name : allowed) names += (names.empty() ? "" : ", ") + name;
      Throw(file_, FieldName(key), DescribeYaml(entry.second),
            "unknown key (allowed here: " + names + ")");
    }
  }
}

void StrictYamlMap::RejectUnknownKeys() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(used_.begin(), used_.end(), key) == used_.end()) {
      Throw(file_, FieldName(key), DescribeYaml(entry.second),
            "unknown key (misspelled or not supported here)");
    }
  }
}

std::vector<YAML::Node> SequenceItems(const YAML::Node& node, const std::string& file,
                                      const std::string& field) {
  if (!node.IsSequence()) Throw(file, field, DescribeYaml(node), "must be a list");
  std::vector<YAML::Node> items;
  for (const YAML::Node& item : node) items.push_back(item);
  return items;
}

}  // namespace vireloc::sim::rig_yaml
