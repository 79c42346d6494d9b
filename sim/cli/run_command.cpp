// `vireloc run SCENARIO.yaml --out DIR [--seed N] [--set key=value ...] [--vocabulary FILE]`:
// one scenario end to end (sim/scenario/scenario_runner.hpp). Progress on stderr;
// the summary path on stdout. Exit 0 all thresholds hold, 1 a threshold failed,
// 2 bad input or a run that could not complete.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/cli/cli_app.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"

namespace vireloc::cli {
namespace {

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
    if (done % step == 0 || done == total)
      std::fprintf(stderr, "%s %d/%d\n", stage.c_str(), done, total);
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
  std::string scenario, out_dir, vocabulary;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  CLI::App app("Run one scenario headless: map, relocalize, evaluate, report.", "vireloc run");
  app.option_defaults()->always_capture_default();
  app.add_option("SCENARIO", scenario, "the scenario file (YAML)")->required();
  app.add_option("--out", out_dir, "the output folder")->required();
  app.add_option("--seed", seed, "the scenario's seed (overrides its seed:)");
  app.add_option("--set", sets, "key.path=value, overriding a scenario key (repeatable)");
  app.add_option("--vocabulary", vocabulary, "the ORB vocabulary (default: the installed one)");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  std::vector<sim::ScenarioOverride> overrides;
  if (seed) overrides.push_back({"seed", std::to_string(*seed)});
  for (const std::string& item : sets) {
    auto parsed = sim::ParseOverride(item);
    if (!parsed.ok()) return BadInput(app, parsed.message());
    overrides.push_back(*parsed);
  }
  auto spec = sim::LoadScenario(scenario, overrides);
  if (!spec.ok()) return BadInput(app, spec.message());
  sim::RunOptions options;
  options.out_dir = out_dir;
  options.vocabulary_file = vocabulary;
  options.progress = DrawProgress;
  auto result = sim::RunScenario(*spec, options);
  if (isatty(STDERR_FILENO) == 1) std::fprintf(stderr, "\n");
  if (!result.ok()) return BadInput(app, result.message());
  const sim::RunMetrics& m = result->metrics;
  std::fprintf(stderr, "%s: %d attempts, success %.1f %%, top guess error p50 %.2f m, final error p50 %.3f m\n",
               result->scenario.c_str(), m.attempts, 100.0 * m.success_rate, m.guess_error_m.p50, m.final_error_m.p50);
  for (const sim::ThresholdResult& threshold : result->thresholds) {
    std::fprintf(stderr, "  %-4s %s %s %g (value %g)\n", threshold.pass ? "ok" : "FAIL", threshold.spec.metric.c_str(),
                 threshold.spec.comparator.c_str(), threshold.spec.limit, threshold.value);
  }
  std::printf("%s/report.html\n", out_dir.c_str());
  return result->AllThresholdsPass() ? 0 : 1;
}

}  // namespace vireloc::cli
