// A sweep as jobs for schedulers other than `vireloc sweep -j` itself: DIR/jobs.txt,
// one self-contained shell command line per run (GNU parallel runs it as it is:
// `parallel -j N < DIR/jobs.txt`), and DIR/sweep.sbatch, a Slurm array job whose task
// i runs line i + 1. Each line runs `vireloc run` into the run's folder (the local
// sweep's layout: stdout and stderr in run.log) and, when `vireloc run` has returned,
// writes the exit code to the folder's `exit_code` file atomically (written beside it,
// then renamed). It removes that file before it starts, so a run that is killed or is
// still running has none, and `vireloc sweep --collect` reads it as missing.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/sweep/sweep_plan.hpp"

namespace vireloc::sim {

// `text` as one POSIX shell word: in single quotes, each ' as '\''.
std::string ShellQuote(const std::string& text);

// The job line of one run into `run_dir` (absolute), without a trailing newline.
std::string JobLine(const SweepPlan& plan, const SweepRun& run, const std::string& run_dir);

// What each array task asks Slurm for. The defaults fit the shipped scenarios (see
// docs/scale-out.md for the measurements): a run renders with llvmpipe on as many
// threads as it is given CPUs, and its LiDAR rays cast on one.
struct SlurmOptions {
  int cpus_per_run = 2;
  std::string time_limit = "01:00:00";  // Slurm's --time format
  std::string memory_per_run = "2G";    // Slurm's --mem format
  int max_running = 16;                 // the array's %M: tasks running at once
};

// Slurm's --time forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
bool IsSlurmTime(const std::string& text);
// Slurm's --mem form: a whole number with an optional K, M, G or T.
bool IsSlurmMemory(const std::string& text);

// sweep.sbatch for `run_count` runs whose lines are in `out_dir`/jobs.txt; each task's
// own log goes to `out_dir`/slurm/ARRAYJOB_TASK.log (the folder must exist before
// submitting). `out_dir` is absolute and holds no '"' or newline.
std::string SbatchScript(const std::string& scenario_name, const std::string& out_dir,
                         std::size_t run_count, const SlurmOptions& options);

}  // namespace vireloc::sim
