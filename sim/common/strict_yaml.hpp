// The harness's one strict YAML reader, for scenes, rigs, cameras, scenarios and the
// LiDAR stand-ins' options. Strict means: a key nobody reads is an error (Finish, or
// AllowOnly up front), a key given twice is an error, a file holds one document, a number
// written in quotes ("3") is text and not a number, and every value is checked for type
// and range. Every error names the file, the key path, the value, the rule and the line:
//   "office.yaml: mapping.speed_mps = -1: must be in [0.01, 5] (line 12)".
// Problems are thrown as YamlError inside a loader and turned into a Status at its
// boundary; no YAML type or exception leaves the loaders.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <climits>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace vireloc::sim {

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A short, one-line rendering of a node for error messages ("(missing)" when absent).
std::string DescribeYaml(const YAML::Node& node);

// Parses one YAML document; `file` names it in errors (syntax errors with their line,
// an empty text, several documents). Throws YamlError.
YAML::Node ParseYamlDocument(const std::string& text, const std::string& file);

// Reads and parses the one YAML document of `path`; `what` names the file's kind in the
// error when it cannot be opened ("the rig file"). Throws YamlError.
YAML::Node LoadYamlFile(const std::string& path, const std::string& what);

// The number a scalar holds (not quoted, finite); throws naming file and key_path.
double ReadNumber(const YAML::Node& node, const std::string& file, const std::string& key_path);

// The entries of a sequence field, for "cameras[2]"-style paths; throws when the node is
// not a sequence.
std::vector<YAML::Node> SequenceItems(const YAML::Node& node, const std::string& file,
                                      const std::string& field);

// One mapping node at `path` (dotted, "" for the document) of `file`.
class StrictYaml {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Throws unless `node` is a mapping without repeated keys.
  StrictYaml(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;             // present (null counts as present)
  std::string KeyPath(const std::string& key) const;  // "mapping.speed_mps"
  std::string Where(const std::string& key) const;    // "file: mapping.speed_mps"
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }  // "" for the document

  // Throws "<file>: <path.key> = <value>: <rule> (line N)".
  [[noreturn]] void Fail(const std::string& key, const std::string& rule) const;
  void Check(bool ok, const std::string& key, const std::string& rule) const;

  // Required values: missing is an error. Ranges are inclusive.
  double Number(const std::string& key, double min = -kInf, double max = kInf);
  int Integer(const std::string& key, int min = INT_MIN, int max = INT_MAX);
  bool Flag(const std::string& key);
  std::string Text(const std::string& key);  // a scalar, quoted or not
  // A list of numbers; count < 0 accepts any length.
  std::vector<double> Numbers(const std::string& key, int count, double min = -kInf,
                              double max = kInf);
  Eigen::Vector2d Vector2(const std::string& key, double min = -kInf, double max = kInf);
  Eigen::Vector3d Vector3(const std::string& key, double min = -kInf, double max = kInf);
  // At least `min_points` [x, y] pairs, each coordinate within [-max_abs, max_abs].
  std::vector<Eigen::Vector2d> Points(const std::string& key, std::size_t min_points,
                                      double max_abs = kInf);
  YAML::Node Node(const std::string& key);  // the node as is; the caller validates it
  StrictYaml Child(const std::string& key);

  // Optional values: `fallback` when the key is absent.
  double NumberOr(const std::string& key, double fallback, double min = -kInf, double max = kInf);
  int IntegerOr(const std::string& key, int fallback, int min = INT_MIN, int max = INT_MAX);
  bool FlagOr(const std::string& key, bool fallback);
  std::string TextOr(const std::string& key, const std::string& fallback);
  Eigen::Vector3d Vector3Or(const std::string& key, const Eigen::Vector3d& fallback,
                            double min = -kInf, double max = kInf);
  // One of `allowed`; an empty fallback makes the key required.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // The elements of a sequence (empty when the key is absent).
  std::vector<YAML::Node> Sequence(const std::string& key);
  // The node as is (undefined when absent), marked as read.
  YAML::Node Raw(const std::string& key);

  // Throws naming the first key not in `allowed`: call it first, so a misspelled key is
  // reported as such rather than as a missing required one.
  void AllowOnly(const std::vector<std::string>& allowed) const;
  // Throws naming the first key that was never read.
  void Finish() const;

 private:
  YAML::Node Get(const std::string& key);  // required; marks read
  std::string Line(const YAML::Node& node) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace vireloc::sim
