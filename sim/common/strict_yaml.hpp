// Strict reading of one YAML mapping for the rig and camera loaders: every key is
// read at most once, a key nobody asked for is an error, and every error names the
// file, the dotted field path, the value and the rule it breaks, e.g.
//   "rigs/a.yaml: cameras[0].X_BC.xyz = [1, 2]: must have 3 numbers".
// Errors are thrown as ConfigError inside sim/rig only; the public Load* functions
// catch them and return Status values.
#pragma once

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace vireloc::sim::rig_yaml {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A short, one-line rendering of a node for error messages.
std::string DescribeYaml(const YAML::Node& node);

class StrictYamlMap {
 public:
  // `file` is the source named in errors; `path` the dotted field prefix ("" = root).
  // Throws ConfigError if `node` is not a mapping.
  StrictYamlMap(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  // The dotted name of `key` under this map, as errors print it.
  std::string FieldName(const std::string& key) const;
  const std::string& file() const { return file_; }

  // Required values; throw ConfigError when missing or of the wrong type.
  double Double(const std::string& key);
  int Int(const std::string& key);
  bool Bool(const std::string& key);
  std::string String(const std::string& key);
  // A sequence of numbers; `expected_size` < 0 accepts any length.
  std::vector<double> Doubles(const std::string& key, int expected_size);
  // The raw node (marks the key used); the caller validates it.
  YAML::Node Node(const std::string& key);
  StrictYamlMap Map(const std::string& key);

  // Optional values: `fallback` when the key is absent.
  double DoubleOr(const std::string& key, double fallback);
  int IntOr(const std::string& key, int fallback);
  bool BoolOr(const std::string& key, bool fallback);
  std::string StringOr(const std::string& key, const std::string& fallback);

  // Throws ConfigError naming `key`, its value as written and `rule`.
  [[noreturn]] void Fail(const std::string& key, const std::string& rule) const;
  // Throws ConfigError naming the first key not in `allowed`: call it first, so a
  // misspelled key is reported as such rather than as a missing required one.
  void AllowOnly(const std::vector<std::string>& allowed) const;
  // Throws ConfigError naming the first key that was never read.
  void RejectUnknownKeys() const;

 private:
  YAML::Node Take(const std::string& key);  // required; marks used

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> used_;
};

// The entries of a YAML sequence field, for "cameras[2]"-style paths. Throws when
// the node is not a sequence.
std::vector<YAML::Node> SequenceItems(const YAML::Node& node, const std::string& file,
                                      const std::string& field);

}  // namespace vireloc::sim::rig_yaml
