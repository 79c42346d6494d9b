#include "sim/scenario/spec/strict_yaml.hpp"

#include <cmath>
#include <sstream>

namespace vireloc::sim::scenario_yaml {

std::string DescribeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(null)";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

double ReadNumber(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  if (!node.IsScalar()) {
    throw StrictYamlError(file + ": " + key_path + " = " + DescribeNode(node) + ": must be a number");
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    throw StrictYamlError(file + ": " + key_path + " = " + node.Scalar() + ": must be a number");
  }
  return value;
}

StrictMap::StrictMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw StrictYamlError(file_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + " = " +
                          DescribeNode(node_) + ": must be a mapping of keys to values");
  }
}

std::string StrictMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool StrictMap::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node StrictMap::Child(const std::string& key) {
  const YAML::Node child = node_[key];
  if (!child) throw StrictYamlError(file_ + ": " + KeyPath(key) + ": is required but missing");
  used_.insert(key);
  return child;
}

StrictMap StrictMap::ChildMap(const std::string& key) { return StrictMap(Child(key), file_, KeyPath(key)); }

void StrictMap::Fail(const std::string& key, const std::string& rule) const {
  const YAML::Node child = node_[key];
  throw StrictYamlError(file_ + ": " + KeyPath(key) + " = " + DescribeNode(child) + ": " + rule);
}

void StrictMap::Check(bool ok, const std::string& key, const std::string& rule) const {
  if (!ok) Fail(key, rule);
}

std::string StrictMap::RequiredString(const std::string& key) {
  const YAML::Node child = Child(key);
  if (!child.IsScalar()) Fail(key, "must be a string");
  return child.Scalar();
}

void StrictMap::OptionalString(const std::string& key, std::string* out) {
  if (Has(key)) *out = RequiredString(key);
}

double StrictMap::RequiredNumber(const std::string& key) {
  return ReadNumber(Child(key), file_, KeyPath(key));
}

void StrictMap::OptionalNumber(const std::string& key, double* out) {
  if (Has(key)) *out = RequiredNumber(key);
}

void StrictMap::OptionalInt(const std::string& key, int* out) {
  if (!Has(key)) return;
  const YAML::Node child = Child(key);
  long long value = 0;
  if (!child.IsScalar() || !YAML::convert<long long>::decode(child, value) || value < -2147483647LL ||
      value > 2147483647LL) {
    Fail(key, "must be an integer");
  }
  *out = static_cast<int>(value);
}

void StrictMap::OptionalBool(const std::string& key, bool* out) {
  if (!Has(key)) return;
  const YAML::Node child = Child(key);
  bool value = false;
  if (!child.IsScalar() || !YAML::convert<bool>::decode(child, value)) Fail(key, "must be true or false");
  *out = value;
}

std::string StrictMap::Choice(const std::string& key, const std::vector<std::string>& allowed,
                              const std::string& fallback) {
  if (!Has(key)) {
    if (fallback.empty()) Child(key);  // throws "required"
    return fallback;
  }
  const std::string value = RequiredString(key);
  for (const std::string& option : allowed) {
    if (value == option) return value;
  }
  std::ostringstream rule;
  rule << "must be one of";
  for (std::size_t i = 0; i < allowed.size(); ++i) rule << (i ? ", " : " ") << allowed[i];
  Fail(key, rule.str());
}

void StrictMap::RejectUnknownKeys() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!used_.count(key)) {
      throw StrictYamlError(file_ + ": " + KeyPath(key) + " = " + DescribeNode(entry.second) +
                            ": unknown key (misspelled, or not part of the scenario schema)");
    }
  }
}

}  // namespace vireloc::sim::scenario_yaml
