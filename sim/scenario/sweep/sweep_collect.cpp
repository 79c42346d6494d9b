#include "sim/scenario/sweep/sweep_collect.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/sweep/sweep_jobs.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kFirstSignalExitCode = 128;  // a shell records 128 + N for signal N
constexpr std::size_t kLogTailLines = 8;

std::string LogTail(const fs::path& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > kLogTailLines) lines.erase(lines.begin());
  }
  std::string tail;
  for (const std::string& line : lines) tail += line + "\n";
  return tail;
}

Status WriteText(const fs::path& path, const std::string& text) {
  return WriteFileAtomically(path.string(), std::vector<std::uint8_t>(text.begin(), text.end()));
}

// One run's place in the collection.
void CollectRun(const fs::path& dir, std::size_t index, const SweepRun& run,
                SweepCollection* collection) {
  UncollectedRun entry{index, run.folder, std::nullopt, "", LogTail(dir / "run.log")};
  const auto recorded = ReadExitCode(dir.string());
  if (!recorded.ok() || !recorded->has_value()) {
    entry.reason = !recorded.ok()                ? recorded.message()
                   : fs::exists(dir / "run.log") ? "no exit_code: still running, or killed"
                                                 : "not started";
    collection->missing.push_back(entry);
    return;
  }
  entry.exit_code = **recorded;
  if (*entry.exit_code >= kFirstSignalExitCode) {
    entry.reason = "killed by signal " + std::to_string(*entry.exit_code - kFirstSignalExitCode);
    collection->missing.push_back(entry);
    return;
  }
  if (*entry.exit_code != 0 && *entry.exit_code != 1) {
    SweepRunResult failed;
    failed.run = run;
    failed.exit_code = *entry.exit_code;
    collection->results.push_back(failed);
    entry.reason = "vireloc run could not complete";
    collection->failed.push_back(entry);
    return;
  }
  auto result = ReadSweepRun(dir.string(), run, *entry.exit_code);
  if (!result.ok()) {
    SweepRunResult failed;  // as the local sweep always listed it: exit code 2, no metrics
    failed.run = run;
    collection->results.push_back(failed);
    entry.reason = result.message();
    collection->failed.push_back(entry);
    return;
  }
  collection->results.push_back(*result);
}

std::string Indented(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) out += "    | " + line + "\n";
  return out;
}

std::string Described(const char* kind, const UncollectedRun& run) {
  return std::string("  ") + kind + " " + run.folder + " (jobs.txt line " +
         std::to_string(run.index + 1) + ", exit code " +
         (run.exit_code ? std::to_string(*run.exit_code) : std::string("none")) +
         "): " + run.reason + "\n" + Indented(run.log_tail);
}

}  // namespace

Result<std::optional<int>> ReadExitCode(const std::string& run_dir) {
  const fs::path path = fs::path(run_dir) / "exit_code";
  if (!fs::exists(path)) return std::optional<int>();
  std::ifstream in(path);
  int code = -1;
  std::string rest;
  if (!(in >> code) || (in >> rest) || code < 0 || code > 255)
    return Status::Error(path.string() + ": not one exit code (0-255)");
  return std::optional<int>(code);
}

Status WriteExitCode(const std::string& run_dir, int exit_code) {
  return WriteText(fs::path(run_dir) / "exit_code", std::to_string(exit_code) + "\n");
}

int SweepCollection::ExitCode() const {
  if (!failed.empty() || !missing.empty()) return 2;
  int code = 0;
  for (const SweepRunResult& result : results) code = std::max(code, result.exit_code);
  return code;
}

SweepCollection CollectSweep(const std::string& out_dir, const std::vector<SweepRun>& runs) {
  SweepCollection collection;
  for (std::size_t i = 0; i < runs.size(); ++i)
    CollectRun(fs::path(out_dir) / runs[i].folder, i, runs[i], &collection);
  return collection;
}

Status WriteSweepOutputs(const std::string& out_dir, const SweepPlan& plan,
                         const SweepCollection& collection) {
  const fs::path dir(out_dir);
  if (Status s = WriteText(dir / "sweep.csv", SweepCsv(plan.axes, collection.results)); !s.ok())
    return s;
  return WriteText(dir / "sweep.html",
                   SweepHtml(plan.scenario_name, plan.axes, collection.results));
}

std::string CollectionReport(const SweepCollection& collection, std::size_t run_count,
                             const std::string& out_dir) {
  const std::size_t done = collection.results.size() - collection.failed.size();
  std::string report = std::to_string(done) + " of " + std::to_string(run_count) +
                       " runs collected, " + std::to_string(collection.failed.size()) +
                       " failed, " + std::to_string(collection.missing.size()) + " missing\n";
  for (const UncollectedRun& run : collection.failed) report += Described("failed", run);
  for (const UncollectedRun& run : collection.missing) report += Described("missing", run);
  if (collection.failed.empty() && collection.missing.empty()) return report;
  std::vector<std::size_t> indices;
  for (const auto* list : {&collection.failed, &collection.missing}) {
    for (const UncollectedRun& run : *list) indices.push_back(run.index);
  }
  std::sort(indices.begin(), indices.end());
  std::string tasks, lines;
  for (std::size_t index : indices) {
    tasks += (tasks.empty() ? "" : ",") + std::to_string(index);
    lines += std::to_string(index + 1) + "p;";
  }
  const fs::path dir(out_dir);
  report += "rerun them: sbatch --array=" + tasks + " " +
            ShellQuote((dir / "sweep.sbatch").string()) + "\n  or: sed -n '" + lines + "' " +
            ShellQuote((dir / "jobs.txt").string()) + " | parallel -j N\n";
  return report;
}

}  // namespace vireloc::sim
