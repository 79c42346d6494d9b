#include "sim/scenario/evaluation/guesses_csv.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/scenario/evaluation/run_result.hpp"

namespace vireloc::sim {
namespace {

constexpr int kColumns = 18;

std::string Flag(bool value) { return value ? "1" : "0"; }

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// A whole cell as a finite number; an empty error cell (no estimate) reads as infinity.
bool ParseNumber(const std::string& cell, double* value) {
  if (cell.empty()) return false;
  std::size_t used = 0;
  try {
    *value = std::stod(cell, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == cell.size() && std::isfinite(*value);
}

}  // namespace

std::string GuessesCsv(const std::vector<AttemptRecord>& attempts) {
  std::string csv = std::string(kGuessesCsvHeader) + "\n";
  for (const AttemptRecord& a : attempts) {
    for (std::size_t rank = 0; rank < a.ranked.size(); ++rank) {
      const GuessOutcome& o = a.ranked[rank];
      const PoseGuess& g = o.guess;
      csv += std::to_string(a.index) + "," + std::to_string(rank) + "," + ToString(g.source) + "," +
             std::to_string(g.camera_id) + "," + Flag(g.metric) + "," + Flag(g.heading_known) +
             "," + std::to_string(g.matches) + "," + std::to_string(g.inliers) + "," +
             CsvCell(g.score) + "," + std::to_string(g.views) + "," +
             Flag(g.agreement.corroborated) + "," + CsvCell(g.agreement.view_agreement) + "," +
             CsvCell(g.agreement.rival_share) + "," + CsvCell(g.agreement.map_share) + "," +
             CsvCell(g.credibility) + "," + CsvCell(o.error.position_m) + "," +
             CsvCell(o.error.angle_deg) + "," + Flag(o.within_window) + "\n";
    }
  }
  return csv;
}

Result<std::vector<CredibilitySample>> ReadGuessesCsv(const std::string& path) {
  std::ifstream file(path);
  if (!file) return Status::Error(path + ": cannot open");
  std::string line;
  if (!std::getline(file, line) || line != kGuessesCsvHeader)
    return Status::Error(path + ": line 1: not a guesses.csv header (expected \"" +
                         std::string(kGuessesCsvHeader) + "\")");
  std::vector<CredibilitySample> samples;
  for (int number = 2; std::getline(file, line); ++number) {
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(number);
    const std::vector<std::string> cells = Split(line);
    if (static_cast<int>(cells.size()) != kColumns)
      return Status::Error(where + ": " + std::to_string(cells.size()) + " cells, expected " +
                           std::to_string(kColumns));
    // Columns by index, as kGuessesCsvHeader names them.
    const auto number_at = [&](int column, double* value) -> Status {
      if (ParseNumber(cells[column], value)) return Status::Ok();
      return Status::Error(where + ": column " + std::to_string(column + 1) + " = '" +
                           cells[column] + "': not a number");
    };
    if (cells[2] != "points" && cells[2] != "objects")
      return Status::Error(where + ": source = '" + cells[2] + "': must be points or objects");
    CredibilitySample sample;
    PoseGuess& g = sample.guess;
    g.source = cells[2] == "points" ? GuessSource::kPoints : GuessSource::kObjects;
    double metric, heading_known, matches, inliers, views, corroborated, within;
    for (const auto& [column, value] :
         std::initializer_list<std::pair<int, double*>>{{4, &metric},
                                                        {5, &heading_known},
                                                        {6, &matches},
                                                        {7, &inliers},
                                                        {8, &g.score},
                                                        {9, &views},
                                                        {10, &corroborated},
                                                        {11, &g.agreement.view_agreement},
                                                        {12, &g.agreement.rival_share},
                                                        {13, &g.agreement.map_share},
                                                        {17, &within}}) {
      if (Status ok = number_at(column, value); !ok.ok()) return ok;
    }
    g.metric = metric != 0;
    g.heading_known = heading_known != 0;
    g.matches = static_cast<int>(matches);
    g.inliers = static_cast<int>(inliers);
    g.views = static_cast<int>(views);
    g.agreement.corroborated = corroborated != 0;
    sample.within_window = within != 0;
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace vireloc::sim
