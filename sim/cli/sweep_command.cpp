// `vireloc sweep SCENARIO.yaml --vary KEY=V1,V2 [--vary ...] --out DIR [-j N]
//  [--set key=value ...] [--vocabulary FILE]`: runs the cross product of the varied
// values, each as its own `vireloc run` process (so runs are isolated and -j of them
// go in parallel), one folder per run under DIR, then writes DIR/sweep.csv and
// DIR/sweep.html. Every combination is validated before anything runs. Exit 0 when
// every run passed its thresholds, 1 when some threshold failed, 2 on bad input or a
// run that could not complete.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/cli/cli_app.hpp"
#include "sim/scenario/sweep/sweep.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc::cli {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario, out_dir, vocabulary;
  std::vector<sim::SweepAxis> axes;
  std::vector<sim::ScenarioOverride> fixed;
  int jobs = 1;
};

// Parses the arguments: nullopt to go on, or the exit code.
std::optional<int> ParseSweepArgs(const Args& args, SweepArgs* out) {
  std::vector<std::string> varied, fixed;
  CLI::App app("Run a scenario over the cross product of varied values (sweep.csv, sweep.html).",
               "vireloc sweep");
  app.option_defaults()->always_capture_default();
  app.add_option("SCENARIO", out->scenario, "the scenario file (YAML)")->required();
  app.add_option("--vary", varied, "KEY=V1,V2,...: a scenario key and its values (repeatable)")
      ->required();
  app.add_option("--out", out->out_dir, "the output folder (one subfolder per run)")->required();
  app.add_option("-j", out->jobs, "runs at once")->check(CLI::Range(1, 64));
  app.add_option("--set", fixed, "key.path=value for every run (repeatable)");
  app.add_option("--vocabulary", out->vocabulary,
                 "the ORB vocabulary (default: the installed one)");
  if (auto exit_code = ParseArgs(app, args)) return exit_code;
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

// Starts `vireloc run` for one combination; its stderr goes to <folder>/run.log.
pid_t StartRun(const SweepArgs& sweep, const sim::SweepRun& run) {
  const fs::path folder = fs::path(sweep.out_dir) / run.folder;
  fs::create_directories(folder);
  std::vector<std::string> argv = {"vireloc", "run", sweep.scenario, "--out", folder.string()};
  for (const auto& item : sweep.fixed) argv.insert(argv.end(), {"--set", item.key_path + "=" + item.value});
  for (const auto& item : run.overrides) argv.insert(argv.end(), {"--set", item.key_path + "=" + item.value});
  if (!sweep.vocabulary.empty()) argv.insert(argv.end(), {"--vocabulary", sweep.vocabulary});
  const std::string log = (folder / "run.log").string();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // Child: quiet stdout, stderr to the log, then become `vireloc run`.
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log_fd >= 0) {
    dup2(log_fd, STDERR_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    close(log_fd);
  }
  std::vector<char*> c_argv;
  for (std::string& text : argv) c_argv.push_back(text.data());
  c_argv.push_back(nullptr);
  execv("/proc/self/exe", c_argv.data());
  _exit(2);
}

int ExitCodeOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 2; }

// Runs every combination, at most `jobs` at once; exit codes in run order.
std::vector<int> RunAll(const SweepArgs& sweep, const std::vector<sim::SweepRun>& runs) {
  std::vector<int> codes(runs.size(), 2);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  while (done < runs.size()) {
    while (next < runs.size() && static_cast<int>(running.size()) < sweep.jobs) {
      const pid_t pid = StartRun(sweep, runs[next]);
      if (pid < 0) {
        ++done;  // could not fork: stays exit code 2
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
    codes[found->second] = ExitCodeOf(status);
    running.erase(found);
    ++done;
    std::fprintf(stderr, "\rsweep [%zu/%zu] %s -> exit %d\n", done, runs.size(), runs[found->second].folder.c_str(),
                 codes[found->second]);
  }
  return codes;
}

Status WriteText(const fs::path& path, const std::string& text) {
  return WriteFileAtomically(path.string(), std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace

int RunSweepCommand(const Args& args) {
  SweepArgs sweep;
  if (auto exit_code = ParseSweepArgs(args, &sweep)) return *exit_code;
  const std::vector<sim::SweepRun> runs = sim::CrossProduct(sweep.axes);
  std::string scenario_name;
  for (const sim::SweepRun& run : runs) {
    std::vector<sim::ScenarioOverride> overrides = sweep.fixed;
    overrides.insert(overrides.end(), run.overrides.begin(), run.overrides.end());
    auto spec = sim::LoadScenario(sweep.scenario, overrides);
    if (!spec.ok()) {
      std::fprintf(stderr, "vireloc sweep: run %s: %s\n", run.folder.c_str(), spec.message().c_str());
      return 2;
    }
    scenario_name = spec->name;
  }
  std::error_code error;
  fs::create_directories(sweep.out_dir, error);
  if (error) {
    std::fprintf(stderr, "vireloc sweep: %s: %s\n", sweep.out_dir.c_str(), error.message().c_str());
    return 2;
  }
  const std::vector<int> codes = RunAll(sweep, runs);
  std::vector<sim::SweepRunResult> results;
  int exit_code = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto result = sim::ReadSweepRun((fs::path(sweep.out_dir) / runs[i].folder).string(), runs[i], codes[i]);
    if (!result.ok()) {
      std::fprintf(stderr, "vireloc sweep: %s\n", result.message().c_str());
      sim::SweepRunResult failed;
      failed.run = runs[i];
      results.push_back(failed);
      exit_code = 2;
      continue;
    }
    results.push_back(*result);
    exit_code = std::max(exit_code, codes[i]);
  }
  const fs::path dir(sweep.out_dir);
  for (const Status& status : {WriteText(dir / "sweep.csv", sim::SweepCsv(sweep.axes, results)),
                               WriteText(dir / "sweep.html", sim::SweepHtml(scenario_name, sweep.axes, results))}) {
    if (!status.ok()) {
      std::fprintf(stderr, "vireloc sweep: %s\n", status.message().c_str());
      return 2;
    }
  }
  std::printf("%s/sweep.html\n", sweep.out_dir.c_str());
  return exit_code;
}

}  // namespace vireloc::cli
