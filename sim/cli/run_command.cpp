// `vireloc run SCENARIO.yaml --out DIR [--seed N] [--set key=value ...] [--vocabulary FILE]`:
// one scenario end to end (sim/scenario/scenario_runner.hpp). Progress on stderr;
// the summary path on stdout. Exit 0 all thresholds hold, 1 a threshold failed,
// 2 bad input or a run that could not complete.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/cli/commands.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"
#include "sim/scenario/scenario_runner.hpp"

namespace vireloc::cli {
namespace {

constexpr const char* kUsage =
    "usage: vireloc run SCENARIO.yaml --out DIR [--seed N] [--set key.path=value ...] [--vocabulary FILE]\n";

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  std::string vocabulary;
  std::vector<sim::ScenarioOverride> overrides;
  bool help = false;
};

// Parses the arguments; on failure prints why and returns false.
bool ParseRunArgs(const Args& args, RunArgs* out) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      out->help = true;
      return true;
    }
    const bool has_value = i + 1 < args.size();
    if ((arg == "--out" || arg == "--seed" || arg == "--set" || arg == "--vocabulary") && !has_value) {
      std::fprintf(stderr, "vireloc run: %s needs a value\n%s", arg.c_str(), kUsage);
      return false;
    }
    if (arg == "--out") {
      out->out_dir = args[++i];
    } else if (arg == "--vocabulary") {
      out->vocabulary = args[++i];
    } else if (arg == "--seed") {
      const std::string seed = args[++i];
      if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos) {
        std::fprintf(stderr, "vireloc run: --seed %s: must be a non-negative integer\n", seed.c_str());
        return false;
      }
      out->overrides.push_back({"seed", seed});
    } else if (arg == "--set") {
      auto parsed = sim::ParseOverride(args[++i]);
      if (!parsed.ok()) {
        std::fprintf(stderr, "vireloc run: %s\n", parsed.message().c_str());
        return false;
      }
      out->overrides.push_back(*parsed);
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "vireloc run: unknown option %s\n%s", arg.c_str(), kUsage);
      return false;
    } else if (out->scenario.empty()) {
      out->scenario = arg;
    } else {
      std::fprintf(stderr, "vireloc run: one scenario file only (got %s)\n%s", arg.c_str(), kUsage);
      return false;
    }
  }
  if (out->scenario.empty() || out->out_dir.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return false;
  }
  return true;
}

// Progress on stderr: on a terminal a one-line bar redrawn in place; otherwise (CI
// logs, files) plain lines, one per stage and one per tenth of its work.
void DrawProgress(const std::string& stage, int done, int total) {
  static const bool terminal = isatty(STDERR_FILENO) == 1;
  if (total <= 0) {
    std::fprintf(stderr, terminal ? "\n[%s]" : "[%s]\n", stage.c_str());
    std::fflush(stderr);
    return;
  }
  if (!terminal) {
    const int step = std::max(1, total / 10);
    if (done % step == 0 || done == total) std::fprintf(stderr, "%s %d/%d\n", stage.c_str(), done, total);
    return;
  }
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(static_cast<long long>(kWidth) * done / total);
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%-16s [%s] %d/%d", stage.c_str(), bar.c_str(), done, total);
  std::fflush(stderr);
}

}  // namespace

int RunRunCommand(const Args& args) {
  RunArgs run;
  if (!ParseRunArgs(args, &run)) return 2;
  if (run.help) {
    std::printf("%s", kUsage);
    return 0;
  }
  auto spec = sim::LoadScenario(run.scenario, run.overrides);
  if (!spec.ok()) {
    std::fprintf(stderr, "vireloc run: %s\n", spec.message().c_str());
    return 2;
  }
  sim::RunOptions options;
  options.out_dir = run.out_dir;
  options.vocabulary_file = run.vocabulary;
  options.progress = DrawProgress;
  auto result = sim::RunScenario(*spec, options);
  if (isatty(STDERR_FILENO) == 1) std::fprintf(stderr, "\n");
  if (!result.ok()) {
    std::fprintf(stderr, "vireloc run: %s\n", result.message().c_str());
    return 2;
  }
  const sim::RunMetrics& m = result->metrics;
  std::fprintf(stderr, "%s: %d attempts, success %.1f %%, top guess error p50 %.2f m, final error p50 %.3f m\n",
               result->scenario.c_str(), m.attempts, 100.0 * m.success_rate, m.guess_error_m.p50, m.final_error_m.p50);
  for (const sim::ThresholdResult& threshold : result->thresholds) {
    std::fprintf(stderr, "  %-4s %s %s %g (value %g)\n", threshold.pass ? "ok" : "FAIL", threshold.spec.metric.c_str(),
                 threshold.spec.comparator.c_str(), threshold.spec.limit, threshold.value);
  }
  std::printf("%s/report.html\n", run.out_dir.c_str());
  return result->AllThresholdsPass() ? 0 : 1;
}

}  // namespace vireloc::cli
