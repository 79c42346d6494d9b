// `vireloc sweep SCENARIO.yaml --vary KEY=V1,V2 [--vary ...] --out DIR [-j N]
//  [--set key=value ...] [--vocabulary FILE] [--emit-jobs [--cpus-per-run N]
//  [--time-limit T] [--mem-per-run M] [--max-running M]]` and `vireloc sweep --collect
// DIR`. Every combination is validated first and the sweep's plan written to
// DIR/sweep.json. Then either the runs go here, each as its own `vireloc run` process
// (so runs are isolated and -j of them go in parallel), one folder per run under DIR,
// or (--emit-jobs) DIR/jobs.txt and DIR/sweep.sbatch are written for Slurm or GNU
// parallel (sim/scenario/sweep/sweep_jobs.hpp). Either way the runs are read back by
// the same collector (sim/scenario/sweep/sweep_collect.hpp) into DIR/sweep.csv and
// DIR/sweep.html; --collect does that alone, as often as wanted. Exit 0 when every run
// passed its thresholds, 1 when some threshold failed, 2 on bad input or a run that
// failed or is missing; --emit-jobs exits 0 once the files are written.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/cli/cli_app.hpp"
#include "sim/scenario/sweep/sweep_collect.hpp"
#include "sim/scenario/sweep/sweep_jobs.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario, out_dir, vocabulary, collect_dir;
  std::vector<sim::SweepAxis> axes;
  std::vector<sim::ScenarioOverride> fixed;
  int jobs = 1;
  bool emit_jobs = false;
  sim::SlurmOptions slurm;
};

void AddSlurmOptions(CLI::App& app, CLI::Option* emit, sim::SlurmOptions* slurm) {
  app.add_option("--cpus-per-run", slurm->cpus_per_run, "with --emit-jobs: Slurm CPUs per run")
      ->check(CLI::Range(1, 256))
      ->needs(emit);
  app.add_option("--time-limit", slurm->time_limit,
                 "with --emit-jobs: Slurm time limit per run (M, M:S, H:M:S, D-H, D-H:M, D-H:M:S)")
      ->needs(emit);
  app.add_option("--mem-per-run", slurm->memory_per_run,
                 "with --emit-jobs: Slurm memory per run (a number with K, M, G or T)")
      ->needs(emit);
  app.add_option("--max-running", slurm->max_running,
                 "with --emit-jobs: array tasks Slurm runs at once")
      ->check(CLI::Range(1, 100000))
      ->needs(emit);
}

// What CLI11 cannot say alone: which options go together. nullopt to go on, or 2.
std::optional<int> CheckCombination(const CLI::App& app, const SweepArgs& sweep) {
  if (!sweep.collect_dir.empty()) {
    for (const char* other :
         {"SCENARIO", "--vary", "--out", "--set", "--vocabulary", "-j", "--emit-jobs"}) {
      if (app.count(other) > 0)
        return BadInput(app, std::string("--collect DIR reads what DIR/sweep.json says; ") + other +
                                 " does not go with it");
    }
    return std::nullopt;
  }
  for (const char* needed : {"SCENARIO", "--vary", "--out"}) {
    if (app.count(needed) == 0)
      return BadInput(app, std::string(needed) + " is required (or --collect DIR)");
  }
  if (!sim::IsSlurmTime(sweep.slurm.time_limit))
    return BadInput(app, "--time-limit " + sweep.slurm.time_limit +
                             ": must be M, M:S, H:M:S, D-H, D-H:M or D-H:M:S");
  if (!sim::IsSlurmMemory(sweep.slurm.memory_per_run))
    return BadInput(app, "--mem-per-run " + sweep.slurm.memory_per_run +
                             ": must be a whole number with an optional K, M, G or T");
  return std::nullopt;
}

// Parses the arguments: nullopt to go on, or the exit code.
std::optional<int> ParseSweepArgs(const Args& args, SweepArgs* out) {
  std::vector<std::string> varied, fixed;
  CLI::App app("Run a scenario over the cross product of varied values (sweep.csv, sweep.html).",
               "vireloc sweep");
  app.option_defaults()->always_capture_default();
  app.add_option("SCENARIO", out->scenario, "the scenario file (YAML)");
  app.add_option("--vary", varied, "KEY=V1,V2,...: a scenario key and its values (repeatable)");
  app.add_option("--out", out->out_dir, "the output folder (one subfolder per run)");
  app.add_option("-j", out->jobs, "runs at once")->check(CLI::Range(1, 64));
  app.add_option("--set", fixed, "key.path=value for every run (repeatable)");
  app.add_option("--vocabulary", out->vocabulary,
                 "the ORB vocabulary (default: the installed one)");
  CLI::Option* emit = app.add_flag(
      "--emit-jobs", out->emit_jobs,
      "run nothing: write DIR/jobs.txt (for GNU parallel) and DIR/sweep.sbatch (for Slurm)");
  emit->excludes("-j");
  AddSlurmOptions(app, emit, &out->slurm);
  app.add_option("--collect", out->collect_dir,
                 "merge the finished runs of DIR (an emitted or interrupted sweep) into "
                 "DIR/sweep.csv and DIR/sweep.html; list the failed and missing ones");
  if (auto exit_code = ParseArgs(app, args)) return exit_code;
  if (auto exit_code = CheckCombination(app, *out)) return exit_code;
  for (const std::string& item : varied) {
    auto axis = sim::ParseSweepAxis(item);
    if (!axis.ok()) return BadInput(app, axis.message());
    out->axes.push_back(*axis);
  }
  for (const std::string& item : fixed) {
    auto parsed = sim::ParseOverride(item);
    if (!parsed.ok()) return BadInput(app, parsed.message());
    out->fixed.push_back(*parsed);
  }
  return std::nullopt;
}

Status WriteText(const fs::path& path, const std::string& text) {
  return WriteFileAtomically(path.string(), std::vector<std::uint8_t>(text.begin(), text.end()));
}

int Failed(const std::string& message) {
  std::fprintf(stderr, "vireloc sweep: %s\n", message.c_str());
  return 2;
}

// A path jobs.txt can hold: line-based files and double-quoted #SBATCH lines.
bool FitsJobFiles(const std::string& path) {
  return path.find('\n') == std::string::npos && path.find('"') == std::string::npos;
}

// Validates every combination and makes the plan; nullopt on bad input (said on stderr).
std::optional<sim::SweepPlan> MakePlan(const SweepArgs& sweep) {
  sim::SweepPlan plan;
  std::error_code error;
  plan.scenario_file = fs::absolute(sweep.scenario).lexically_normal().string();
  plan.cli = fs::read_symlink("/proc/self/exe", error).string();
  if (error) {
    Failed("cannot find this program's own path (/proc/self/exe): " + error.message());
    return std::nullopt;
  }
  if (!sweep.vocabulary.empty())
    plan.vocabulary = fs::absolute(sweep.vocabulary).lexically_normal().string();
  plan.fixed = sweep.fixed;
  plan.axes = sweep.axes;
  for (const sim::SweepRun& run : sim::CrossProduct(sweep.axes)) {
    std::vector<sim::ScenarioOverride> overrides = sweep.fixed;
    overrides.insert(overrides.end(), run.overrides.begin(), run.overrides.end());
    auto spec = sim::LoadScenario(sweep.scenario, overrides);
    if (!spec.ok()) {
      Failed("run " + run.folder + ": " + spec.message());
      return std::nullopt;
    }
    plan.scenario_name = spec->name;
  }
  return plan;
}

// Starts `vireloc run` for one combination; its stdout and stderr go to <folder>/run.log.
pid_t StartRun(const sim::SweepPlan& plan, const sim::SweepRun& run, const fs::path& folder) {
  fs::create_directories(folder);
  fs::remove(folder / "exit_code");
  std::vector<std::string> argv = sim::RunArguments(plan, run, folder.string());
  const std::string log = (folder / "run.log").string();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log_fd >= 0) {
    dup2(log_fd, STDERR_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    close(log_fd);
  }
  std::vector<char*> c_argv;
  for (std::string& text : argv) c_argv.push_back(text.data());
  c_argv.push_back(nullptr);
  execv(plan.cli.c_str(), c_argv.data());
  _exit(2);
}

// As a shell records it, so the collector reads local and emitted runs alike.
int ExitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 2;
}

// Runs every combination, at most `jobs` at once, recording each exit code in its folder.
void RunAll(const SweepArgs& sweep, const sim::SweepPlan& plan,
            const std::vector<sim::SweepRun>& runs) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  const auto folder = [&](std::size_t i) { return fs::path(sweep.out_dir) / runs[i].folder; };
  const auto finish = [&](std::size_t i, int code) {
    if (Status s = sim::WriteExitCode(folder(i).string(), code); !s.ok()) Failed(s.message());
    std::fprintf(stderr, "\rsweep [%zu/%zu] %s -> exit %d\n", ++done, runs.size(),
                 runs[i].folder.c_str(), code);
  };
  while (done < runs.size()) {
    while (next < runs.size() && static_cast<int>(running.size()) < sweep.jobs) {
      const pid_t pid = StartRun(plan, runs[next], folder(next));
      if (pid < 0) {
        finish(next, 2);  // could not fork
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t finished = waitpid(-1, &status, 0);
    const auto found = running.find(finished);
    if (found == running.end()) continue;
    finish(found->second, ExitCodeOf(status));
    running.erase(found);
  }
}

// Collects DIR's runs into sweep.csv and sweep.html; the sweep's exit code.
int Collect(const std::string& out_dir, const sim::SweepPlan& plan) {
  const std::vector<sim::SweepRun> runs = sim::CrossProduct(plan.axes);
  const sim::SweepCollection collection = sim::CollectSweep(out_dir, runs);
  if (Status s = sim::WriteSweepOutputs(out_dir, plan, collection); !s.ok())
    return Failed(s.message());
  std::fprintf(stderr, "vireloc sweep: %s",
               sim::CollectionReport(collection, runs.size(), out_dir).c_str());
  std::printf("%s/sweep.html\n", out_dir.c_str());
  return collection.ExitCode();
}

int CollectOnly(const std::string& out_dir) {
  const std::string path = (fs::path(out_dir) / "sweep.json").string();
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok())
    return Failed(bytes.message() + " (written by vireloc sweep ... --out " + out_dir + ")");
  auto plan = sim::ParseSweepPlan(std::string(bytes->begin(), bytes->end()), path);
  if (!plan.ok()) return Failed(plan.message());
  return Collect(out_dir, *plan);
}

// jobs.txt's text for runs under `dir` (absolute), or what makes one impossible.
Result<std::string> JobsText(const sim::SweepPlan& plan, const fs::path& dir) {
  for (const std::string& path : {dir.string(), plan.cli, plan.scenario_file, plan.vocabulary}) {
    if (!FitsJobFiles(path))
      return Status::Error(path + ": job files cannot name a path with '\"' or a newline");
  }
  std::string jobs;
  for (const sim::SweepRun& run : sim::CrossProduct(plan.axes)) {
    for (const std::string& word : sim::RunArguments(plan, run, (dir / run.folder).string())) {
      if (word.find('\n') != std::string::npos)
        return Status::Error("run " + run.folder + ": " + word +
                             ": jobs.txt has one line per run, so no newline");
    }
    jobs += sim::JobLine(plan, run, (dir / run.folder).string()) + "\n";
  }
  return jobs;
}

// jobs.txt and sweep.sbatch, and the folder Slurm writes the tasks' own logs into.
int EmitJobs(const SweepArgs& sweep, const sim::SweepPlan& plan, const fs::path& dir,
             const std::string& jobs) {
  const std::size_t run_count = sim::CrossProduct(plan.axes).size();
  std::error_code error;
  fs::create_directories(dir / "slurm", error);
  if (error) return Failed((dir / "slurm").string() + ": " + error.message());
  for (const Status& status :
       {WriteText(dir / "jobs.txt", jobs),
        WriteText(dir / "sweep.sbatch",
                  sim::SbatchScript(plan.scenario_name, dir.string(), run_count, sweep.slurm))}) {
    if (!status.ok()) return Failed(status.message());
  }
  std::fprintf(stderr, "vireloc sweep: %zu runs; submit: sbatch %s, or: parallel -j N < %s\n",
               run_count, (dir / "sweep.sbatch").c_str(), (dir / "jobs.txt").c_str());
  std::printf("%s\n", (dir / "jobs.txt").c_str());
  return 0;
}

}  // namespace

int RunSweepCommand(const Args& args) {
  SweepArgs sweep;
  if (auto exit_code = ParseSweepArgs(args, &sweep)) return *exit_code;
  if (!sweep.collect_dir.empty()) return CollectOnly(sweep.collect_dir);
  const std::optional<sim::SweepPlan> plan = MakePlan(sweep);
  if (!plan) return 2;
  const fs::path dir = fs::absolute(sweep.out_dir).lexically_normal();
  std::string jobs;
  if (sweep.emit_jobs) {  // checked before anything is written
    auto text = JobsText(*plan, dir);
    if (!text.ok()) return Failed(text.message());
    jobs = *text;
  }
  std::error_code error;
  fs::create_directories(sweep.out_dir, error);
  if (error) return Failed(sweep.out_dir + ": " + error.message());
  if (Status s = WriteText(dir / "sweep.json", sim::SweepPlanJson(*plan)); !s.ok())
    return Failed(s.message());
  if (sweep.emit_jobs) return EmitJobs(sweep, *plan, dir, jobs);
  RunAll(sweep, *plan, sim::CrossProduct(plan->axes));
  return Collect(sweep.out_dir, *plan);
}

}  // namespace vireloc::cli
