// sim/scenario/sweep/sweep_jobs.hpp and sweep_plan.hpp: job lines run as they are by a
// POSIX shell (paths with spaces and quotes, values with shell syntax reach `vireloc
// run` untouched; the exit code is recorded, an old one removed first), the plan's
// round trip through sweep.json, and the sbatch script's settings.
#include "sim/scenario/sweep/sweep_jobs.hpp"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "scratch_files.hpp"
#include "sim/scenario/sweep/sweep_collect.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

using testing::FreshDir;
using testing::ReadText;

// A stand-in for `vireloc`: writes its arguments one a line to ARGS_FILE, notes whether
// its folder still holds an exit_code, prints to both streams, exits with EXIT_CODE.
fs::path FakeCli(const fs::path& dir, int exit_code) {
  const fs::path path = dir / "fake cli's bin" / "vireloc";
  fs::create_directories(path.parent_path());
  std::ofstream(path)
      << "#!/bin/sh\n"
         "out=$4\n"
         "for a in \"$0\" \"$@\"; do printf '%s\\n' \"$a\"; done > \"$out/args.txt\"\n"
         "if [ -e \"$out/exit_code\" ]; then echo stale > \"$out/marker.txt\"; fi\n"
         "echo to-stdout; echo to-stderr >&2\n"
         "exit "
      << exit_code << "\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

int RunShell(const std::string& line) {
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

SweepPlan PlanFor(const fs::path& dir, int exit_code) {
  SweepPlan plan;
  plan.cli = FakeCli(dir, exit_code).string();
  plan.scenario_file = (dir / "it's a scenario.yaml").string();
  plan.vocabulary = (dir / "vocabulary dir" / "orb.voc").string();
  plan.fixed = {{"relocalization.lighting", "{preset: dark, ambient: 0.004}"},
                {"name", "$HOME `id` \"x\" ; exit 9"}};
  return plan;
}

TEST_CASE("a job line passes every argument through the shell untouched", "[scenario][sweep]") {
  const fs::path dir = FreshDir("vireloc_sweep_jobs_", "quoting with spaces");
  const SweepPlan plan = PlanFor(dir, 1);
  const auto axis = ParseSweepAxis("seed=3,4");
  REQUIRE(axis.ok());
  const SweepRun run = CrossProduct({*axis})[1];
  const fs::path run_dir = dir / "out dir" / run.folder;
  fs::create_directories(run_dir);
  std::ofstream(run_dir / "exit_code") << "0\n";  // left by an earlier run

  CHECK(RunShell(JobLine(plan, run, run_dir.string())) == 1);

  std::string expected;
  for (const std::string& word : RunArguments(plan, run, run_dir.string())) expected += word + "\n";
  CHECK(ReadText(run_dir / "args.txt") == expected);
  CHECK(expected.find("--set\nseed=4\n") != std::string::npos);
  CHECK(expected.find("--set\nname=$HOME `id` \"x\" ; exit 9\n") != std::string::npos);
  CHECK_FALSE(fs::exists(run_dir / "marker.txt"));  // the old exit code went before the run
  CHECK(ReadText(run_dir / "exit_code") == "1\n");
  CHECK_FALSE(fs::exists(run_dir / "exit_code.partial"));
  CHECK(ReadText(run_dir / "run.log") == "to-stdout\nto-stderr\n");
}

TEST_CASE("a job line creates its folder and records exit 0", "[scenario][sweep]") {
  const fs::path dir = FreshDir("vireloc_sweep_jobs_", "creates");
  const SweepPlan plan = PlanFor(dir, 0);
  const SweepRun run = CrossProduct({})[0];
  const fs::path run_dir = dir / "new" / run.folder;
  CHECK(RunShell(JobLine(plan, run, run_dir.string())) == 0);
  const auto code = ReadExitCode(run_dir.string());
  REQUIRE(code.ok());
  REQUIRE(code->has_value());
  CHECK(**code == 0);
}

TEST_CASE("ShellQuote", "[scenario][sweep]") {
  CHECK(ShellQuote("a b") == "'a b'");
  CHECK(ShellQuote("it's") == "'it'\\''s'");
  CHECK(ShellQuote("") == "''");
}

TEST_CASE("the sweep plan survives sweep.json", "[scenario][sweep]") {
  SweepPlan plan = PlanFor(FreshDir("vireloc_sweep_jobs_", "plan"), 0);
  plan.scenario_name = "office_points_fast";
  plan.axes = {*ParseSweepAxis("mapping.path=[[0,0],[5,0]],[[1,1],[2,2]]"),
               *ParseSweepAxis("seed=1,2")};
  const auto back = ParseSweepPlan(SweepPlanJson(plan), "sweep.json");
  REQUIRE(back.ok());
  CHECK(SweepPlanJson(*back) == SweepPlanJson(plan));
  REQUIRE(back->axes.size() == 2);
  CHECK(back->axes[0].values[1] == "[[1,1],[2,2]]");
  CHECK(back->fixed[0].value == "{preset: dark, ambient: 0.004}");

  const auto broken = ParseSweepPlan("{\"scenario_file\": 3}", "DIR/sweep.json");
  REQUIRE_FALSE(broken.ok());
  CHECK_THAT(broken.message(), Catch::Contains("DIR/sweep.json: scenario_file"));
  CHECK_FALSE(ParseSweepPlan("{", "sweep.json").ok());
}

TEST_CASE("sbatch script and Slurm option forms", "[scenario][sweep]") {
  SlurmOptions options;
  options.cpus_per_run = 3;
  options.max_running = 5;
  options.time_limit = "0:30:00";
  const std::string script = SbatchScript("office", "/shared/my sweep", 4, options);
  CHECK(script.rfind("#!/bin/bash\n", 0) == 0);
  CHECK_THAT(script, Catch::Contains("\n#SBATCH --array=0-3%5\n"));
  CHECK_THAT(script, Catch::Contains("\n#SBATCH --cpus-per-task=3\n"));
  CHECK_THAT(script, Catch::Contains("\n#SBATCH --time=0:30:00\n"));
  CHECK_THAT(script, Catch::Contains("\n#SBATCH --mem=2G\n"));
  CHECK_THAT(script, Catch::Contains("\n#SBATCH --output=\"/shared/my sweep/slurm/%A_%a.log\"\n"));
  CHECK_THAT(script, Catch::Contains("'/shared/my sweep/jobs.txt'"));
  CHECK_THAT(script, Catch::Contains("LP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-3}\""));
  for (const char* good : {"30", "30:00", "1:00:00", "2-0", "2-12:00", "1-00:00:00"})
    CHECK(IsSlurmTime(good));
  for (const char* bad : {"", "1h", "1:2:3:4", "-1", "1-", "a:b"}) CHECK_FALSE(IsSlurmTime(bad));
  for (const char* good : {"2G", "512M", "4096"}) CHECK(IsSlurmMemory(good));
  for (const char* bad : {"", "0", "2GB", "-1G", "1.5G"}) CHECK_FALSE(IsSlurmMemory(bad));
}

}  // namespace
}  // namespace vireloc::sim
