#include "sim/scenario/sweep/sweep_jobs.hpp"

#include <filesystem>
#include <regex>

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

std::string Joined(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& word : words) line += (line.empty() ? "" : " ") + ShellQuote(word);
  return line;
}

}  // namespace

std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string JobLine(const SweepPlan& plan, const SweepRun& run, const std::string& run_dir) {
  const fs::path dir(run_dir);
  const std::string folder = ShellQuote(run_dir), log = ShellQuote((dir / "run.log").string()),
                    marker = ShellQuote((dir / "exit_code").string()),
                    partial = ShellQuote((dir / "exit_code.partial").string());
  // POSIX sh only: parallel runs the line in the shell it was started from.
  return "mkdir -p " + folder + " && rm -f " + marker + " && " +
         Joined(RunArguments(plan, run, run_dir)) + " > " + log + " 2>&1; code=$?; echo $code > " +
         partial + " && mv -f " + partial + " " + marker + "; exit $code";
}

bool IsSlurmTime(const std::string& text) {
  static const std::regex kForms(R"((\d+-)?\d+(:\d+){0,2})");
  return std::regex_match(text, kForms);
}

bool IsSlurmMemory(const std::string& text) {
  static const std::regex kForm(R"([1-9]\d*[KMGT]?)");
  return std::regex_match(text, kForm);
}

std::string SbatchScript(const std::string& scenario_name, const std::string& out_dir,
                         std::size_t run_count, const SlurmOptions& options) {
  const fs::path dir(out_dir);
  const std::string jobs = ShellQuote((dir / "jobs.txt").string());
  return "#!/bin/bash\n"
         "# Written by `vireloc sweep --emit-jobs`: scenario " +
         scenario_name + ", " + std::to_string(run_count) +
         " runs as one Slurm array job.\n"
         "# Task i runs line i + 1 of jobs.txt. Submit: sbatch " +
         ShellQuote((dir / "sweep.sbatch").string()) +
         "\n# When (some) tasks are done: vireloc sweep --collect " + ShellQuote(out_dir) +
         "\n#SBATCH --job-name=vireloc-sweep\n"
         "#SBATCH --array=0-" +
         std::to_string(run_count - 1) + "%" + std::to_string(options.max_running) +
         "\n#SBATCH --cpus-per-task=" + std::to_string(options.cpus_per_run) +
         "\n#SBATCH --mem=" + options.memory_per_run + "\n#SBATCH --time=" + options.time_limit +
         "\n#SBATCH --output=\"" + (dir / "slurm" / "%A_%a.log").string() +
         "\"\nset -u\n"
         "# llvmpipe starts one rasterizer thread per CPU of the node unless told; give it\n"
         "# the task's CPUs (Embree casts the LiDAR rays on one thread).\n"
         "export LP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-" +
         std::to_string(options.cpus_per_run) +
         "}\"\n"
         "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " +
         jobs +
         ")\n"
         "if [ -z \"$line\" ]; then\n"
         "  echo \"sweep.sbatch: \"" +
         jobs +
         "\" has no line $((SLURM_ARRAY_TASK_ID + 1))\" >&2\n"
         "  exit 2\n"
         "fi\n"
         "exec /bin/sh -c \"$line\"\n";
}

}  // namespace vireloc::sim
