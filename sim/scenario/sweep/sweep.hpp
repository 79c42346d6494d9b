// `vireloc sweep`: the cross product of `--vary KEY=V1,V2,...` over one scenario,
// one run folder per combination, and the sweep's own outputs: sweep.csv (one row
// per run with its values and headline metrics) and sweep.html (the runs' error
// CDFs overlaid, one curve per run). Running the combinations is the CLI's job.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/scenario/spec/scenario_loader.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct SweepAxis {
  std::string key_path;
  std::vector<std::string> values;
};

// "KEY=V1,V2": commas inside [] or {} belong to the value ("k=[1,2],[3,4]").
Result<SweepAxis> ParseSweepAxis(const std::string& text);

// One run of the sweep: its overrides (one per axis) and its folder name.
struct SweepRun {
  std::vector<ScenarioOverride> overrides;
  std::string folder;  // "relocalization.offset_m=0.8__seed=2", made filesystem-safe
};

// Every combination, the first axis varying slowest.
std::vector<SweepRun> CrossProduct(const std::vector<SweepAxis>& axes);

// A finished run as the sweep reads it back from its folder.
struct SweepRunResult {
  SweepRun run;
  int exit_code = 2;
  nlohmann::json summary;             // empty when the run failed
  std::vector<double> guess_error_m;  // per attempt (infinite: no guess)
  std::vector<double> final_error_m;
};

// Reads summary.json and attempts.csv of a run folder.
Result<SweepRunResult> ReadSweepRun(const std::string& folder, const SweepRun& run, int exit_code);

std::string SweepCsv(const std::vector<SweepAxis>& axes, const std::vector<SweepRunResult>& runs);
std::string SweepHtml(const std::string& scenario, const std::vector<SweepAxis>& axes,
                      const std::vector<SweepRunResult>& runs);

}  // namespace vireloc::sim
