// Strict reading of one YAML mapping: every value is checked for type and range,
// and Finish() rejects keys nobody asked for, so a misspelled key is an error and
// never a silent default. Errors name the file, the key path (e.g.
// "objects[3].yaw_deg"), the value and the rule, and the line.
//
// Problems are thrown as YamlError inside the scene loader and turned into a
// Status at its boundary (scene_parser.cpp); nothing outside sim/world sees them.
#pragma once

#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

namespace vireloc::sim {

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Throws unless `node` is a mapping. `path` is the key path of the node ("" = root).
  YamlReader(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  // "file: path.key" for messages about this key.
  std::string Where(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& rule) const;

  double Number(const std::string& key, double min, double max);
  double Number(const std::string& key, double fallback, double min, double max);
  int Integer(const std::string& key, int fallback, int min, int max);
  std::string Text(const std::string& key);
  std::string Text(const std::string& key, const std::string& fallback);
  // One of `allowed`.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  bool Flag(const std::string& key, bool fallback);
  Eigen::Vector2d Vector2(const std::string& key, double min = -kInf, double max = kInf);
  Eigen::Vector3d Vector3(const std::string& key, double min = -kInf, double max = kInf);
  Eigen::Vector3d Vector3(const std::string& key, const Eigen::Vector3d& fallback, double min,
                          double max);
  // At least `min_points` [x, y] pairs.
  std::vector<Eigen::Vector2d> Points(const std::string& key, std::size_t min_points);
  // The elements of a sequence (empty when the key is absent).
  std::vector<YAML::Node> Sequence(const std::string& key);
  YamlReader Child(const std::string& key);
  // The node as is (undefined when absent), marked as used.
  YAML::Node Raw(const std::string& key);
  std::string ChildPath(const std::string& key) const;
  const std::string& file() const { return file_; }

  // Throws on the first key that was never read.
  void Finish() const;

 private:
  YAML::Node Get(const std::string& key);
  std::vector<double> Numbers(const std::string& key, std::size_t count, double min, double max);
  std::string Line(const YAML::Node& node) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace vireloc::sim
