// What a sweep runs, written down once as DIR/sweep.json so that the runs can happen
// elsewhere (a Slurm array, GNU parallel on other machines) and `vireloc sweep
// --collect DIR` can read them back later: the scenario, the values every run sets, the
// varied axes (their cross product gives the runs and their folders), the vocabulary
// and the `vireloc` program the runs call. Paths are absolute, so a run does not
// depend on the folder it starts in. Running and collecting are other files' jobs.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/sweep/sweep.hpp"

namespace vireloc::sim {

struct SweepPlan {
  std::string scenario_file;            // absolute
  std::string scenario_name;            // the scenario's `name:`, for sweep.html's title
  std::string cli;                      // absolute path of the `vireloc` program the runs call
  std::string vocabulary;               // absolute; empty: the installed one
  std::vector<ScenarioOverride> fixed;  // --set of every run, in command-line order
  std::vector<SweepAxis> axes;
};

// The plan as sweep.json's text (stable key order, one trailing newline).
std::string SweepPlanJson(const SweepPlan& plan);

// Reads sweep.json's text; errors name `path` and the field that is wrong.
Result<SweepPlan> ParseSweepPlan(const std::string& text, const std::string& path);

// The argument list of one run's `vireloc run` into `run_dir`, starting with the
// program: the same for the local sweep and the emitted job lines, so both produce the
// same outputs.
std::vector<std::string> RunArguments(const SweepPlan& plan, const SweepRun& run,
                                      const std::string& run_dir);

}  // namespace vireloc::sim
