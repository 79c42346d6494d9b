#include "sim/common/strict_yaml.hpp"

#include <yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

namespace vireloc::sim {
namespace {

std::string Range(double min, double max) {
  std::ostringstream out;
  out << "must be in [" << min << ", " << max << "]";
  return out.str();
}

// yaml-cpp tags a quoted scalar "!" and a plain one "?": "3" in quotes is text.
bool Quoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

bool DecodeNumber(const YAML::Node& node, double* number) {
  return node.IsScalar() && !Quoted(node) && YAML::convert<double>::decode(node, *number) &&
         std::isfinite(*number);
}

std::string List(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

std::string DescribeYaml(const YAML::Node& node) {
  if (!node.IsDefined()) return "(missing)";
  if (node.IsNull()) return "(null)";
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

// yaml-cpp 0.7 (Debian 12) loops allocating without bound on some malformed text: a
// flow sequence followed by a comma at the top level ("  [1, 2], [3, 4]") took 24 GB
// and was killed (found by the scenario fuzz target). libyaml's event parser reads the
// text once, in constant memory per nesting level, and rejects what is not YAML with
// its line, so only well-formed text reaches yaml-cpp. It also loops forever on valid
// YAML: a top-level scalar with a tag or an anchor continued on a line that starts with
// a comma ("! F\n,2", found by the scenario fuzz target). Every file read here is a
// mapping at the top, so any other non-empty top-level node is refused first.
void CheckYamlSyntax(const std::string& text, const std::string& file) {
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) throw YamlError(file + ": cannot start the YAML parser");
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()),
                               text.size());
  std::string problem;
  std::size_t line = 0;
  bool at_document_root = false;  // the next event is a document's top-level node
  for (bool done = false; !done && problem.empty();) {
    yaml_event_t event;
    if (!yaml_parser_parse(&parser, &event)) {
      problem = parser.problem ? parser.problem : "unreadable";
      if (parser.context) problem += std::string(" ") + parser.context;
      line = parser.problem_mark.line + 1;
      break;
    }
    done = event.type == YAML_STREAM_END_EVENT;
    if (at_document_root) {
      const bool empty_scalar = event.type == YAML_SCALAR_EVENT && event.data.scalar.length == 0;
      if (event.type != YAML_MAPPING_START_EVENT && !empty_scalar) {
        problem = "the document must be a mapping of keys to values";
        line = event.start_mark.line + 1;
      }
    }
    at_document_root = event.type == YAML_DOCUMENT_START_EVENT;
    yaml_event_delete(&event);
  }
  yaml_parser_delete(&parser);
  if (!problem.empty()) {
    throw YamlError(file + ": not valid YAML: syntax error at line " + std::to_string(line) + ": " +
                    problem);
  }
}

YAML::Node ParseYamlDocument(const std::string& text, const std::string& file) {
  CheckYamlSyntax(text, file);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& error) {
    throw YamlError(file + ": not valid YAML: syntax error at line " +
                    std::to_string(error.mark.line + 1) + ": " + error.msg);
  }
  if (documents.empty() || documents.front().IsNull())
    throw YamlError(file + ": the file is empty");
  if (documents.size() > 1) {
    throw YamlError(file + ": holds " + std::to_string(documents.size()) +
                    " YAML documents (separated by ---); one is expected");
  }
  return documents.front();
}

YAML::Node LoadYamlFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw YamlError(path + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return ParseYamlDocument(text.str(), path);
}

double ReadNumber(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  double number = 0.0;
  if (!DecodeNumber(node, &number)) {
    throw YamlError(file + ": " + key_path + " = " + DescribeYaml(node) + ": must be a number" +
                    (Quoted(node) ? " (written without quotes)" : ""));
  }
  return number;
}

std::vector<YAML::Node> SequenceItems(const YAML::Node& node, const std::string& file,
                                      const std::string& field) {
  if (!node.IsSequence())
    throw YamlError(file + ": " + field + " = " + DescribeYaml(node) + ": must be a list");
  return {node.begin(), node.end()};
}

StrictYaml::StrictYaml(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  const std::string where = path_.empty() ? std::string("(top level)") : path_;
  if (!node_.IsMap()) {
    throw YamlError(file_ + ": " + where + " = " + DescribeYaml(node_) +
                    ": must be a mapping of keys to values" + Line(node_));
  }
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    if (!seen.insert(entry.first.Scalar()).second) {
      throw YamlError(file_ + ": " + KeyPath(entry.first.Scalar()) + ": the key appears twice" +
                      Line(entry.first));
    }
  }
}

std::string StrictYaml::Line(const YAML::Node& node) const {
  const int line = node.Mark().line;
  return line >= 0 ? " (line " + std::to_string(line + 1) + ")" : "";
}

bool StrictYaml::Has(const std::string& key) const { return node_[key].IsDefined(); }

std::string StrictYaml::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string StrictYaml::Where(const std::string& key) const { return file_ + ": " + KeyPath(key); }

void StrictYaml::Fail(const std::string& key, const std::string& rule) const {
  const YAML::Node value = node_[key];
  throw YamlError(Where(key) + " = " + DescribeYaml(value) + ": " + rule +
                  Line(value.IsDefined() ? value : node_));
}

void StrictYaml::Check(bool ok, const std::string& key, const std::string& rule) const {
  if (!ok) Fail(key, rule);
}

YAML::Node StrictYaml::Get(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) Fail(key, "is required");
  return node_[key];
}

double StrictYaml::Number(const std::string& key, double min, double max) {
  const YAML::Node value = Get(key);
  double number = 0.0;
  if (!DecodeNumber(value, &number))
    Fail(key, Quoted(value) ? "must be a number (written without quotes)" : "must be a number");
  if (number < min || number > max) Fail(key, Range(min, max));
  return number;
}

int StrictYaml::Integer(const std::string& key, int min, int max) {
  const YAML::Node value = Get(key);
  long long number = 0;
  if (!value.IsScalar() || Quoted(value) || !YAML::convert<long long>::decode(value, number)) {
    Fail(key, "must be an integer");
  }
  if (number < min || number > max) Fail(key, Range(min, max));
  return static_cast<int>(number);
}

bool StrictYaml::Flag(const std::string& key) {
  const YAML::Node value = Get(key);
  bool flag = false;
  if (!value.IsScalar() || Quoted(value) || !YAML::convert<bool>::decode(value, flag)) {
    Fail(key, "must be true or false");
  }
  return flag;
}

std::string StrictYaml::Text(const std::string& key) {
  const YAML::Node value = Get(key);
  if (!value.IsScalar()) Fail(key, "must be a text value");
  return value.Scalar();
}

std::vector<double> StrictYaml::Numbers(const std::string& key, int count, double min, double max) {
  const YAML::Node value = Get(key);
  const std::string rule = count < 0 ? std::string("must be a list of numbers")
                                     : "must be a list of " + std::to_string(count) + " numbers";
  if (!value.IsSequence() || (count >= 0 && static_cast<int>(value.size()) != count))
    Fail(key, rule);
  std::vector<double> numbers;
  for (const YAML::Node& element : value) {
    double number = 0.0;
    if (!DecodeNumber(element, &number)) Fail(key, rule);
    if (number < min || number > max) Fail(key, "every element " + Range(min, max));
    numbers.push_back(number);
  }
  return numbers;
}

Eigen::Vector2d StrictYaml::Vector2(const std::string& key, double min, double max) {
  const auto n = Numbers(key, 2, min, max);
  return {n[0], n[1]};
}

Eigen::Vector3d StrictYaml::Vector3(const std::string& key, double min, double max) {
  const auto n = Numbers(key, 3, min, max);
  return {n[0], n[1], n[2]};
}

std::vector<Eigen::Vector2d> StrictYaml::Points(const std::string& key, std::size_t min_points,
                                                double max_abs) {
  const YAML::Node value = Get(key);
  std::string rule =
      "must be a list of at least " + std::to_string(min_points) + " [x, y] points in metres";
  if (max_abs < kInf) rule += ", each coordinate " + Range(-max_abs, max_abs);
  if (!value.IsSequence() || value.size() < min_points) Fail(key, rule);
  std::vector<Eigen::Vector2d> points;
  for (const YAML::Node& element : value) {
    double x = 0.0, y = 0.0;
    if (!element.IsSequence() || element.size() != 2 || !DecodeNumber(element[0], &x) ||
        !DecodeNumber(element[1], &y) || std::abs(x) > max_abs || std::abs(y) > max_abs) {
      Fail(key, rule + " (element " + std::to_string(points.size()) + " is not)");
    }
    points.emplace_back(x, y);
  }
  return points;
}

YAML::Node StrictYaml::Node(const std::string& key) { return Get(key); }

StrictYaml StrictYaml::Child(const std::string& key) {
  return StrictYaml(Get(key), file_, KeyPath(key));
}

double StrictYaml::NumberOr(const std::string& key, double fallback, double min, double max) {
  used_.insert(key);
  return Has(key) ? Number(key, min, max) : fallback;
}

int StrictYaml::IntegerOr(const std::string& key, int fallback, int min, int max) {
  used_.insert(key);
  return Has(key) ? Integer(key, min, max) : fallback;
}

bool StrictYaml::FlagOr(const std::string& key, bool fallback) {
  used_.insert(key);
  return Has(key) ? Flag(key) : fallback;
}

std::string StrictYaml::TextOr(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  return Has(key) ? Text(key) : fallback;
}

Eigen::Vector3d StrictYaml::Vector3Or(const std::string& key, const Eigen::Vector3d& fallback,
                                      double min, double max) {
  used_.insert(key);
  return Has(key) ? Vector3(key, min, max) : fallback;
}

std::string StrictYaml::Choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  const std::string value = fallback.empty() ? Text(key) : TextOr(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    Fail(key, "must be one of: " + List(allowed));
  return value;
}

std::vector<YAML::Node> StrictYaml::Sequence(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return {};
  const YAML::Node value = node_[key];
  if (!value.IsSequence()) Fail(key, "must be a list");
  return {value.begin(), value.end()};
}

YAML::Node StrictYaml::Raw(const std::string& key) {
  used_.insert(key);
  return Has(key) ? node_[key] : YAML::Node(YAML::NodeType::Undefined);
}

void StrictYaml::AllowOnly(const std::vector<std::string>& allowed) const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw YamlError(Where(key) + " = " + DescribeYaml(entry.second) +
                      ": unknown key (allowed here: " + List(allowed) + ")" + Line(entry.first));
    }
  }
}

void StrictYaml::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (used_.count(key) == 0) {
      throw YamlError(Where(key) + " = " + DescribeYaml(entry.second) +
                      ": unknown key (misspelled, or not supported here)" + Line(entry.first));
    }
  }
}

}  // namespace vireloc::sim
