#include "sim/scenario/sweep/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/scenario/report/svg_plot.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

std::string SafeName(const std::string& text) {
  std::string out;
  for (char c : text)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ||
            c == '=')
               ? c
               : '_';
  return out;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

double CellValue(const std::string& cell) {
  if (cell.empty()) return std::numeric_limits<double>::infinity();
  return std::strtod(cell.c_str(), nullptr);
}

std::string JsonNumber(const nlohmann::json& value) {
  if (!value.is_number()) return "";
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", value.get<double>());
  return text;
}

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                          "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};

std::string RunLabel(const SweepRun& run) {
  std::string label;
  for (const ScenarioOverride& item : run.overrides)
    label += (label.empty() ? "" : ", ") + item.key_path + "=" + item.value;
  return label;
}

}  // namespace

Result<SweepAxis> ParseSweepAxis(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    return Status::Error("--vary " + text + ": must be KEY=V1,V2,...");
  }
  SweepAxis axis;
  axis.key_path = text.substr(0, equals);
  int depth = 0;
  std::string value;
  for (char c : text.substr(equals + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      axis.values.push_back(value);
      value.clear();
    } else {
      value += c;
    }
  }
  axis.values.push_back(value);
  for (const std::string& one : axis.values) {
    if (one.empty()) return Status::Error("--vary " + text + ": empty value in the list");
  }
  return axis;
}

std::vector<SweepRun> CrossProduct(const std::vector<SweepAxis>& axes) {
  std::vector<SweepRun> runs(1);
  for (const SweepAxis& axis : axes) {
    std::vector<SweepRun> next;
    for (const SweepRun& run : runs) {
      for (const std::string& value : axis.values) {
        SweepRun extended = run;
        extended.overrides.push_back({axis.key_path, value});
        extended.folder +=
            (extended.folder.empty() ? "" : "__") + SafeName(axis.key_path + "=" + value);
        next.push_back(extended);
      }
    }
    runs = std::move(next);
  }
  if (axes.empty()) runs.front().folder = "base";
  return runs;
}

Result<SweepRunResult> ReadSweepRun(const std::string& folder, const SweepRun& run, int exit_code) {
  SweepRunResult result;
  result.run = run;
  result.exit_code = exit_code;
  const fs::path dir(folder);
  if (exit_code == 2) return result;  // the run did not complete: nothing to read
  try {
    result.summary = nlohmann::json::parse(Read(dir / "summary.json"));
  } catch (const nlohmann::json::exception& error) {
    return Status::Error((dir / "summary.json").string() + ": " + error.what());
  }
  std::istringstream lines(Read(dir / "attempts.csv"));
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t guess = column("top_guess_error_m"), final = column("final_error_m");
  if (guess >= header.size() || final >= header.size()) {
    return Status::Error((dir / "attempts.csv").string() + ": missing the error columns");
  }
  while (std::getline(lines, line)) {
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != header.size())
      return Status::Error((dir / "attempts.csv").string() + ": ragged row");
    result.guess_error_m.push_back(CellValue(cells[guess]));
    result.final_error_m.push_back(CellValue(cells[final]));
  }
  return result;
}

std::string SweepCsv(const std::vector<SweepAxis>& axes, const std::vector<SweepRunResult>& runs) {
  std::string csv = "run";
  for (const SweepAxis& axis : axes) csv += "," + axis.key_path;
  csv +=
      ",exit_code,attempts,success_rate,guess_error_m_p50,guess_error_m_p90,final_error_m_p50,"
      "within_0_25m_2deg,within_0_5m_5deg,within_5m_10deg,all_thresholds_pass\n";
  for (const SweepRunResult& run : runs) {
    csv += run.run.folder;
    for (const ScenarioOverride& item : run.run.overrides) csv += "," + item.value;
    const nlohmann::json& s = run.summary;
    csv += "," + std::to_string(run.exit_code);
    if (s.is_object()) {
      csv += "," + std::to_string(s.value("attempts", 0)) + "," + JsonNumber(s["success_rate"]) +
             "," + JsonNumber(s["guess_error_m"]["p50"]) + "," +
             JsonNumber(s["guess_error_m"]["p90"]) + "," + JsonNumber(s["final_error_m"]["p50"]) +
             "," + JsonNumber(s["shares"]["within_0_25m_2deg"]) + "," +
             JsonNumber(s["shares"]["within_0_5m_5deg"]) + "," +
             JsonNumber(s["shares"]["within_5m_10deg"]) + "," +
             (s.value("all_thresholds_pass", false) ? "1" : "0");
    } else {
      csv += ",,,,,,,,,";
    }
    csv += "\n";
  }
  return csv;
}

std::string SweepHtml(const std::string& scenario, const std::vector<SweepAxis>& axes,
                      const std::vector<SweepRunResult>& runs) {
  std::vector<CdfSeries> guess, final;
  double range = 1.0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].summary.is_object()) continue;
    const std::string color = kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
    guess.push_back({RunLabel(runs[i].run), color, runs[i].guess_error_m, i >= 10});
    final.push_back({RunLabel(runs[i].run), color, runs[i].final_error_m, i >= 10});
    for (double value : runs[i].guess_error_m) {
      if (std::isfinite(value)) range = std::max(range, std::min(20.0, std::ceil(value)));
    }
  }
  std::string html =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
      "<meta charset=\"utf-8\"/>\n<title>vireloc sweep: " +
      XmlEscape(scenario) +
      "</title>\n<style>\nbody { font-family: sans-serif; margin: 24px; }\n"
      "table { border-collapse: collapse; } th, td { border: 1px solid #ccc; padding: 3px 8px; "
      "font-size: 13px; }\n</style>\n</head>\n<body>\n<h1>vireloc sweep: " +
      XmlEscape(scenario) + "</h1>\n";
  html += "<p>Varied:";
  for (const SweepAxis& axis : axes) html += " <code>" + XmlEscape(axis.key_path) + "</code>";
  html +=
      "</p>\n<table><tr><th>run</th><th>exit</th><th>success rate</th><th>guess p50 "
      "[m]</th><th>final p50 [m]</th></tr>\n";
  for (const SweepRunResult& run : runs) {
    const nlohmann::json& s = run.summary;
    html += "<tr><td>" + XmlEscape(RunLabel(run.run)) + "</td><td>" +
            std::to_string(run.exit_code) + "</td><td>" +
            (s.is_object() ? JsonNumber(s["success_rate"]) : std::string("failed")) + "</td><td>" +
            (s.is_object() ? JsonNumber(s["guess_error_m"]["p50"]) : std::string()) + "</td><td>" +
            (s.is_object() ? JsonNumber(s["final_error_m"]["p50"]) : std::string()) +
            "</td></tr>\n";
  }
  html += "</table>\n<div>" +
          CdfSvg("Top guess error per run", "distance to ground truth [m]", guess, range) +
          "</div>\n<div>" +
          CdfSvg("Final error per run", "distance to ground truth [m]", final, 1.0) +
          "</div>\n</body>\n</html>\n";
  return html;
}

}  // namespace vireloc::sim
