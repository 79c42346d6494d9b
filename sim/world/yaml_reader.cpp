#include "sim/world/yaml_reader.hpp"

#include <cmath>
#include <sstream>

namespace vireloc::sim {
namespace {

std::string Scalar(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "null";
}

std::string Range(double min, double max) {
  std::ostringstream out;
  out << "must be in [" << min << ", " << max << "]";
  return out.str();
}

}  // namespace

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw YamlError(file_ + ": " + (path_.empty() ? std::string("the document") : path_) +
                    " must be a mapping of keys to values, found " + Scalar(node_) + Line(node_));
  }
}

std::string YamlReader::Line(const YAML::Node& node) const {
  const int line = node.Mark().line;
  return line >= 0 ? " (line " + std::to_string(line + 1) + ")" : "";
}

std::string YamlReader::ChildPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlReader::Where(const std::string& key) const { return file_ + ": " + ChildPath(key); }

void YamlReader::Fail(const std::string& key, const std::string& rule) const {
  const YAML::Node value = Has(key) ? node_[key] : YAML::Node();
  const std::string shown = Has(key) ? " = '" + Scalar(value) + "'" : "";
  throw YamlError(Where(key) + shown + ": " + rule + (Has(key) ? Line(value) : Line(node_)));
}

bool YamlReader::Has(const std::string& key) const { return node_[key].IsDefined(); }

YAML::Node YamlReader::Get(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) Fail(key, "is required");
  return node_[key];
}

double YamlReader::Number(const std::string& key, double min, double max) {
  const YAML::Node value = Get(key);
  double number = 0.0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) || !std::isfinite(number)) {
    Fail(key, "must be a number");
  }
  if (number < min || number > max) Fail(key, Range(min, max));
  return number;
}

double YamlReader::Number(const std::string& key, double fallback, double min, double max) {
  used_.insert(key);
  return Has(key) ? Number(key, min, max) : fallback;
}

int YamlReader::Integer(const std::string& key, int fallback, int min, int max) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node value = node_[key];
  long long number = 0;
  if (!value.IsScalar() || !YAML::convert<long long>::decode(value, number)) {
    Fail(key, "must be an integer");
  }
  if (number < min || number > max) Fail(key, Range(min, max));
  return static_cast<int>(number);
}

std::string YamlReader::Text(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsScalar()) Fail(key, "must be a text value");
  return value.Scalar();
}

std::string YamlReader::Text(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  return Has(key) ? Text(key) : fallback;
}

std::string YamlReader::Choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  const std::string value = Text(key, fallback);
  for (const std::string& option : allowed) {
    if (value == option) return value;
  }
  std::string list;
  for (const std::string& option : allowed) list += (list.empty() ? "" : ", ") + option;
  Fail(key, "must be one of: " + list);
}

bool YamlReader::Flag(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node value = node_[key];
  bool flag = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, flag)) {
    Fail(key, "must be true or false");
  }
  return flag;
}

std::vector<double> YamlReader::Numbers(const std::string& key, std::size_t count, double min,
                                        double max) {
  const YAML::Node value = Get(key);
  if (!value.IsSequence() || value.size() != count) {
    Fail(key, "must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> numbers;
  for (const YAML::Node& element : value) {
    double number = 0.0;
    if (!element.IsScalar() || !YAML::convert<double>::decode(element, number) ||
        !std::isfinite(number)) {
      Fail(key, "must be a list of " + std::to_string(count) + " numbers");
    }
    if (number < min || number > max) Fail(key, "every element " + Range(min, max));
    numbers.push_back(number);
  }
  return numbers;
}

Eigen::Vector2d YamlReader::Vector2(const std::string& key, double min, double max) {
  const auto n = Numbers(key, 2, min, max);
  return {n[0], n[1]};
}

Eigen::Vector3d YamlReader::Vector3(const std::string& key, double min, double max) {
  const auto n = Numbers(key, 3, min, max);
  return {n[0], n[1], n[2]};
}

Eigen::Vector3d YamlReader::Vector3(const std::string& key, const Eigen::Vector3d& fallback,
                                    double min, double max) {
  used_.insert(key);
  return Has(key) ? Vector3(key, min, max) : fallback;
}

std::vector<Eigen::Vector2d> YamlReader::Points(const std::string& key, std::size_t min_points) {
  const YAML::Node value = Get(key);
  const std::string rule = "must be a list of at least " + std::to_string(min_points) +
                           " [x, y] points in metres";
  if (!value.IsSequence() || value.size() < min_points) Fail(key, rule);
  std::vector<Eigen::Vector2d> points;
  for (const YAML::Node& element : value) {
    double x = 0.0, y = 0.0;
    if (!element.IsSequence() || element.size() != 2 || !element[0].IsScalar() ||
        !element[1].IsScalar() || !YAML::convert<double>::decode(element[0], x) ||
        !YAML::convert<double>::decode(element[1], y) || !std::isfinite(x) || !std::isfinite(y)) {
      Fail(key, rule + " (element " + std::to_string(points.size()) + " is not)");
    }
    points.emplace_back(x, y);
  }
  return points;
}

std::vector<YAML::Node> YamlReader::Sequence(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return {};
  const YAML::Node value = node_[key];
  if (!value.IsSequence()) Fail(key, "must be a list");
  return {value.begin(), value.end()};
}

YamlReader YamlReader::Child(const std::string& key) {
  return YamlReader(Get(key), file_, ChildPath(key));
}

YAML::Node YamlReader::Raw(const std::string& key) {
  used_.insert(key);
  return Has(key) ? node_[key] : YAML::Node(YAML::NodeType::Undefined);
}

void YamlReader::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (used_.count(key) == 0) {
      throw YamlError(Where(key) + ": unknown key" + Line(entry.first) +
                      " (misspelled? it is not part of the scene format)");
    }
  }
}

}  // namespace vireloc::sim
