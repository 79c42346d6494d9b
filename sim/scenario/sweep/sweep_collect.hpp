// Reading a sweep's run folders back, however the runs were started (the local
// `vireloc sweep`, a Slurm array, GNU parallel): a run counts only once its folder
// holds an `exit_code` file, which is written after `vireloc run` has returned (and
// removed before it starts). Without one the run is missing: not started, still
// running, or killed with its shell. So is a run whose recorded code says a signal
// ended it (128 + N, what a shell records when only `vireloc run` was killed): rerun
// it. Runs with an exit code are merged into sweep.csv and sweep.html exactly as the
// local sweep writes them, in run order; missing runs are left out and listed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/sweep/sweep_plan.hpp"

namespace vireloc::sim {

// The run's folder's `exit_code`: nullopt when there is none, an error when it holds
// anything but one integer.
Result<std::optional<int>> ReadExitCode(const std::string& run_dir);
// Writes `exit_code` atomically, as the job lines do.
Status WriteExitCode(const std::string& run_dir, int exit_code);

// A run the collector could not merge as a pass or a threshold failure.
struct UncollectedRun {
  std::size_t index = 0;  // in run order: the line of jobs.txt is index + 1
  std::string folder;
  std::optional<int> exit_code;  // as recorded; nullopt when there is none
  std::string reason;            // a sentence: why it is missing or failed
  std::string log_tail;          // the last lines of its run.log, if it has one
};

struct SweepCollection {
  std::vector<SweepRunResult> results;  // every run with an exit code, in run order
  std::vector<UncollectedRun> failed;   // exit code 2 or another error, or unreadable outputs
  std::vector<UncollectedRun> missing;  // no exit code, or killed by a signal
  // The sweep's exit code: 2 when a run failed or is missing, else the largest of the
  // runs' (0 all thresholds held, 1 some failed).
  int ExitCode() const;
};

// Reads every run of `runs` under `out_dir`.
SweepCollection CollectSweep(const std::string& out_dir, const std::vector<SweepRun>& runs);

// Writes out_dir/sweep.csv and out_dir/sweep.html (each atomically) from the results.
Status WriteSweepOutputs(const std::string& out_dir, const SweepPlan& plan,
                         const SweepCollection& collection);

// What a person reads after collecting: counts, then each failed and missing run with
// its exit code, reason and log tail, then how to rerun them.
std::string CollectionReport(const SweepCollection& collection, std::size_t run_count,
                             const std::string& out_dir);

}  // namespace vireloc::sim
