// `vireloc run SCENARIO.yaml --out DIR [--seed N | --seeds N,N,...] [--set key=value ...]
// [--vocabulary FILE] [--max-minutes M] [--record-bag FILE]`: one scenario end to end
// (sim/scenario/scenario_runner.hpp), or one per seed with their attempts pooled
// (sim/scenario/evaluation/seed_pool.hpp). Progress on stderr; the summary path on stdout. Exit 0
// all thresholds hold, 1 a threshold failed, 2 bad input or a run that could not complete.
// --record-bag (ROS builds) also writes the run as a ROS 1 bag (bag_session_recorder.hpp).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sim/cli/bag_options.hpp"
#include "sim/cli/cli_app.hpp"
#include "sim/scenario/evaluation/seed_pool.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"
#include "vireloc/file_io.hpp"
#ifdef VIRELOC_WITH_ROS
#include "ros/record/bag_session_recorder.hpp"
#endif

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

Result<sim::RunResult> RunOnce(const sim::ScenarioSpec& spec, const std::string& out_dir,
                               const std::string& vocabulary, const sim::Deadline& deadline,
                               sim::SessionRecorder* recorder = nullptr) {
  sim::RunOptions options;
  options.recorder = recorder;
  options.out_dir = out_dir;
  options.vocabulary_file = vocabulary;
  options.progress = DrawProgress;
  options.deadline = deadline;
  auto result = sim::RunScenario(spec, options);
  if (isatty(STDERR_FILENO) == 1) std::fprintf(stderr, "\n");
  return result;
}

void PrintHeadline(const sim::RunResult& result) {
  const sim::RunMetrics& m = result.metrics;
  const sim::RateInterval success = m.rate_intervals.count("success_rate")
                                        ? m.rate_intervals.at("success_rate")
                                        : sim::RateInterval{};
  std::fprintf(stderr,
               "%s: %d attempts, success %.1f %% (95 %% interval %.0f-%.0f %%), wrong accepts %.1f "
               "%%, top guess "
               "error p50 %.2f m, final error p50 %.3f m\n",
               result.scenario.c_str(), m.attempts, 100.0 * m.success_rate, 100.0 * success.low,
               100.0 * success.high, 100.0 * m.wrong_accept_rate, m.guess_error_m.p50,
               m.final_error_m.p50);
  for (const sim::ThresholdResult& threshold : result.thresholds) {
    const char* verdict = threshold.pass                            ? "ok"
                          : threshold.spec.expected_failure.empty() ? "FAIL"
                                                                    : "xfail";
    std::fprintf(stderr, "  %-5s %s %s %g (value %g)\n", verdict, threshold.spec.metric.c_str(),
                 threshold.spec.comparator.c_str(), threshold.spec.limit, threshold.value);
  }
}

// "1,2,3": distinct non-negative integers.
Result<std::vector<std::uint64_t>> ParseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream parts(text);
  for (std::string part; std::getline(parts, part, ',');) {
    char* end = nullptr;
    const unsigned long long seed = std::strtoull(part.c_str(), &end, 10);
    if (part.empty() || part[0] == '-' || *end != '\0') {
      return Status::Error("--seeds = " + text +
                           ": must be non-negative integers, comma separated");
    }
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) {
      return Status::Error("--seeds = " + text + ": seed " + part + " given twice");
    }
    seeds.push_back(seed);
  }
  if (seeds.empty()) return Status::Error("--seeds = " + text + ": no seed");
  return seeds;
}

// Every seed into out_dir/seed_<N>, then the pool's summary.json and attempts.csv.
int RunSeeds(const CLI::App& app, const std::string& scenario,
             std::vector<sim::ScenarioOverride> overrides, const std::vector<std::uint64_t>& seeds,
             const std::string& out_dir, const std::string& vocabulary,
             const sim::Deadline& deadline) {
  std::vector<sim::RunResult> runs;
  std::optional<sim::ScenarioSpec> first;
  overrides.push_back({"seed", ""});
  for (std::uint64_t seed : seeds) {
    overrides.back().value = std::to_string(seed);
    auto spec = sim::LoadScenario(scenario, overrides);
    if (!spec.ok()) return BadInput(app, spec.message());
    if (!first) first = *spec;
    std::fprintf(stderr, "[seed %llu]\n", static_cast<unsigned long long>(seed));
    auto result = RunOnce(*spec, out_dir + "/seed_" + std::to_string(seed), vocabulary, deadline);
    if (!result.ok()) return BadInput(app, result.message());
    PrintHeadline(*result);
    runs.push_back(std::move(*result));
  }
  const sim::RunResult pooled = sim::PoolSeeds(*first, runs);
  const std::string summary = sim::PooledSummaryJson(pooled, runs)
                                  .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                              "\n";
  const std::string attempts = sim::AttemptsCsv(pooled.attempts);
  // summary.json last, as a single run writes it: it stands for a complete folder.
  for (const auto& [file, text] :
       {std::pair{"/attempts.csv", &attempts}, std::pair{"/summary.json", &summary}}) {
    if (Status s = WriteFileAtomically(out_dir + file,
                                       std::vector<std::uint8_t>(text->begin(), text->end()));
        !s.ok()) {
      return BadInput(app, s.message());
    }
  }
  std::fprintf(stderr, "pooled over %zu seeds:\n", seeds.size());
  PrintHeadline(pooled);
  std::printf("%s/summary.json\n", out_dir.c_str());
  return pooled.AllThresholdsPass() ? 0 : 1;
}

}  // namespace

int RunRunCommand(const Args& args) {
  std::string scenario, out_dir, vocabulary;
  std::optional<std::uint64_t> seed;
  std::string seeds_text;
  std::vector<std::string> sets;
  CLI::App app("Run one scenario headless: map, relocalize, evaluate, report.", "vireloc run");
  app.option_defaults()->always_capture_default();
  app.add_option("SCENARIO", scenario, "the scenario file (YAML)")->required();
  app.add_option("--out", out_dir, "the output folder")->required();
  app.add_option("--seed", seed, "the scenario's seed (overrides its seed:)");
  app.add_option(
         "--seeds", seeds_text,
         "N,N,...: run each seed into DIR/seed_N and pool their attempts into DIR/summary.json "
         "(rates with 95 % Wilson intervals; thresholds on the pool)")
      ->excludes("--seed");
  app.add_option("--set", sets, "key.path=value, overriding a scenario key (repeatable)");
  app.add_option("--vocabulary", vocabulary, "the ORB vocabulary (default: the installed one)");
  std::optional<double> max_minutes;
  app.add_option("--max-minutes", max_minutes,
                 "stop with exit 2 once the run (all seeds) has taken this many minutes, checked "
                 "between mapping frames and attempts (default: no limit)");
  std::string record_bag;
  app.add_option("--record-bag", record_bag,
                 "also write the run (images, camera_info, scans, tf, ground truth) as a ROS 1 "
                 "bag; one seed only");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  if (max_minutes && !(*max_minutes > 0 && *max_minutes <= 1e6)) {
    return BadInput(app, "--max-minutes = " + std::to_string(*max_minutes) +
                             ": must be a number of minutes in (0, 1e6]");
  }
  const sim::Deadline deadline =
      max_minutes ? sim::Deadline::AfterMinutes(*max_minutes) : sim::Deadline();
  std::vector<sim::ScenarioOverride> overrides;
  if (seed) overrides.push_back({"seed", std::to_string(*seed)});
  for (const std::string& item : sets) {
    auto parsed = sim::ParseOverride(item);
    if (!parsed.ok()) return BadInput(app, parsed.message());
    overrides.push_back(*parsed);
  }
  if (!record_bag.empty() && !seeds_text.empty())
    return BadInput(app, "--record-bag records one run: give --seed, not --seeds");
  if (!seeds_text.empty()) {
    auto seeds = ParseSeeds(seeds_text);
    if (!seeds.ok()) return BadInput(app, seeds.message());
    return RunSeeds(app, scenario, overrides, *seeds, out_dir, vocabulary, deadline);
  }
  auto spec = sim::LoadScenario(scenario, overrides);
  if (!spec.ok()) return BadInput(app, spec.message());
  // The scenario's own `seeds:` list, unless --seed picks one.
  if (!spec->seeds.empty() && !seed) {
    if (!record_bag.empty())
      return BadInput(app, "--record-bag records one run: the scenario lists seeds, give --seed");
    return RunSeeds(app, scenario, overrides, spec->seeds, out_dir, vocabulary, deadline);
  }
  std::unique_ptr<sim::SessionRecorder> recorder;
  if (!record_bag.empty()) {
#ifdef VIRELOC_WITH_ROS
    recorder = std::make_unique<ros1::BagSessionRecorder>(record_bag);
#else
    return BadInput(app, std::string("--record-bag: ") + kBuiltWithoutRos);
#endif
  }
  auto result = RunOnce(*spec, out_dir, vocabulary, deadline, recorder.get());
  if (!result.ok()) return BadInput(app, result.message());
  PrintHeadline(*result);
  if (!record_bag.empty()) std::fprintf(stderr, "bag: %s\n", record_bag.c_str());
  std::printf("%s/report.html\n", out_dir.c_str());
  return result->AllThresholdsPass() ? 0 : 1;
}

}  // namespace vireloc::cli
