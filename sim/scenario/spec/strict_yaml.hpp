// Strict reading of one YAML mapping: every key must be read exactly once, values must
// have the right type and range, and every error names the file, the key path, the
// value and the rule ("office.yaml: mapping.speed_mps = -1: must be > 0").
// Used by the scenario loader only; errors are thrown as StrictYamlError and turned into
// a Status at LoadScenario's boundary.
#pragma once

#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace vireloc::sim::scenario_yaml {

class StrictYamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A view of one mapping node at `path` (dotted, "" for the root) in `file`.
class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  // The child node, marked as used; throws if absent.
  YAML::Node Child(const std::string& key);
  StrictMap ChildMap(const std::string& key);

  // Typed readers. Required ones throw when the key is missing; optional ones leave
  // `out` untouched. Range checks are inclusive unless the rule says otherwise.
  std::string RequiredString(const std::string& key);
  void OptionalString(const std::string& key, std::string* out);
  double RequiredNumber(const std::string& key);
  void OptionalNumber(const std::string& key, double* out);
  void OptionalInt(const std::string& key, int* out);
  void OptionalBool(const std::string& key, bool* out);
  // One of `allowed` (compared exactly).
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback);

  // Fails with "<file>: <path.key> = <value>: <rule>".
  [[noreturn]] void Fail(const std::string& key, const std::string& rule) const;
  // Range helpers; `what` is the rule text on failure.
  void Check(bool ok, const std::string& key, const std::string& rule) const;

  // Throws naming the first key that was never read (a misspelling or an unknown field).
  void RejectUnknownKeys() const;

  const std::string& file() const { return file_; }
  std::string KeyPath(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

// Reads a scalar as a number; throws naming `file` and `key_path` if it is not one.
double ReadNumber(const YAML::Node& node, const std::string& file, const std::string& key_path);
// Text of a node for messages: the scalar itself, or its YAML flow form.
std::string DescribeNode(const YAML::Node& node);

}  // namespace vireloc::sim::scenario_yaml
