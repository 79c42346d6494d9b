// sim/scenario/sweep/sweep_collect.hpp: a sweep folder with runs in every state (passed,
// threshold failed, failed, killed mid-run with a half-written folder, killed by a
// signal, finished without outputs, not started) collects into the rows the local
// sweep writes for the runs that have an exit code, and lists the others.
#include "sim/scenario/sweep/sweep_collect.hpp"

#include <catch2/catch.hpp>
#include <fstream>

#include "scratch_files.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

using testing::FreshDir;
using testing::ReadText;

// The outputs of a finished `vireloc run` as far as the sweep reads them.
void WriteRunOutputs(const fs::path& dir, double success_rate) {
  std::ofstream(dir / "summary.json")
      << "{\"attempts\": 2, \"success_rate\": " << success_rate
      << ", \"guess_error_m\": {\"p50\": 0.5, \"p90\": 0.9}, \"final_error_m\": {\"p50\": 0.05},"
         " \"shares\": {\"within_0_25m_2deg\": 0.5, \"within_0_5m_5deg\": 1, \"within_5m_10deg\": "
         "1},"
         " \"all_thresholds_pass\": true}\n";
  std::ofstream(dir / "attempts.csv")
      << "attempt,top_guess_error_m,final_error_m\n0,0.4,0.04\n1,,\n";
}

struct Folder {
  int exit_code;  // -1: no exit_code file
  bool outputs;
  std::string log;
};

// Runs seed=0..6 laid out as below; returns the sweep's folder.
fs::path SweepFolder(const std::vector<SweepRun>& runs) {
  const fs::path dir = FreshDir("vireloc_sweep_collect_", "sweep");
  const std::vector<Folder> folders = {
      {0, true, "passed\n"},
      {1, true, "threshold failed\n"},
      {2, false, "line 1\nscenario.yaml: scene: missing\n"},
      {-1, false, "mapping 3/10\n"},  // killed mid-run: half-written below
      {137, false, "mapping 9/10\n"},
      {0, false, "finished, but its outputs are gone\n"},
  };  // seed=6: not started, no folder
  for (std::size_t i = 0; i < folders.size(); ++i) {
    const fs::path run_dir = dir / runs[i].folder;
    fs::create_directories(run_dir);
    std::ofstream(run_dir / "run.log") << folders[i].log;
    if (folders[i].outputs) WriteRunOutputs(run_dir, 0.5 + 0.25 * i);
    if (folders[i].exit_code >= 0)
      REQUIRE(WriteExitCode(run_dir.string(), folders[i].exit_code).ok());
  }
  // What a run killed while writing its outputs could leave: a summary without the rest.
  std::ofstream(dir / runs[3].folder / "summary.json") << "{\"attempts\": 2, \"success_rate\": 1";
  return dir;
}

TEST_CASE("collect merges the runs with an exit code and lists the rest", "[scenario][sweep]") {
  const auto axis = ParseSweepAxis("seed=0,1,2,3,4,5,6");
  REQUIRE(axis.ok());
  const std::vector<SweepRun> runs = CrossProduct({*axis});
  const fs::path dir = SweepFolder(runs);

  const SweepCollection collection = CollectSweep(dir.string(), runs);
  CHECK(collection.ExitCode() == 2);
  REQUIRE(collection.results.size() == 4);
  CHECK(collection.results[0].run.folder == "seed=0");
  CHECK(collection.results[1].exit_code == 1);
  CHECK(collection.results[2].exit_code == 2);
  CHECK_FALSE(collection.results[2].summary.is_object());
  CHECK(collection.results[3].run.folder == "seed=5");
  CHECK(collection.results[3].exit_code == 2);  // as the local sweep lists unreadable outputs

  REQUIRE(collection.failed.size() == 2);
  CHECK(collection.failed[0].folder == "seed=2");
  CHECK(collection.failed[0].log_tail == "line 1\nscenario.yaml: scene: missing\n");
  CHECK_THAT(collection.failed[1].reason, Catch::Contains("summary.json"));
  REQUIRE(collection.missing.size() == 3);
  CHECK(collection.missing[0].folder == "seed=3");
  CHECK_FALSE(collection.missing[0].exit_code.has_value());
  CHECK_THAT(collection.missing[0].reason, Catch::Contains("still running, or killed"));
  CHECK(collection.missing[1].exit_code == 137);
  CHECK(collection.missing[1].reason == "killed by signal 9");
  CHECK(collection.missing[2].reason == "not started");

  const SweepPlan plan{"/s.yaml", "office", "/bin/vireloc", "", {}, {*axis}};
  REQUIRE(WriteSweepOutputs(dir.string(), plan, collection).ok());
  const std::string csv = ReadText(dir / "sweep.csv");
  CHECK(csv == SweepCsv({*axis}, collection.results));
  CHECK_THAT(
      csv, Catch::Contains("\nseed=0,0,0,2,0.5000,0.5000,0.9000,0.0500,0.5000,1.0000,1.0000,1\n"));
  CHECK_THAT(csv, Catch::Contains("\nseed=2,2,2,,,,,,,,,\n"));
  CHECK(csv.find("seed=3") == std::string::npos);
  CHECK(csv.find("seed=4") == std::string::npos);
  CHECK(ReadText(dir / "sweep.html") == SweepHtml("office", {*axis}, collection.results));

  const std::string report = CollectionReport(collection, runs.size(), dir.string());
  CHECK(report.rfind("2 of 7 runs collected, 2 failed, 3 missing\n", 0) == 0);
  CHECK_THAT(report, Catch::Contains(
                         "missing seed=4 (jobs.txt line 5, exit code 137): killed by signal 9"));
  CHECK_THAT(report, Catch::Contains("    | mapping 9/10\n"));
  CHECK_THAT(report, Catch::Contains("sbatch --array=2,3,4,5,6 "));
  CHECK_THAT(report, Catch::Contains("sed -n '3p;4p;5p;6p;7p;'"));
}

TEST_CASE("collect again once the missing runs have finished", "[scenario][sweep]") {
  const auto axis = ParseSweepAxis("seed=0,1");
  REQUIRE(axis.ok());
  const std::vector<SweepRun> runs = CrossProduct({*axis});
  const fs::path dir = FreshDir("vireloc_sweep_collect_", "again");
  for (const SweepRun& run : runs) fs::create_directories(dir / run.folder);
  WriteRunOutputs(dir / runs[0].folder, 1.0);
  REQUIRE(WriteExitCode((dir / runs[0].folder).string(), 0).ok());
  WriteRunOutputs(dir / runs[1].folder, 1.0);  // complete outputs, yet no exit code yet
  CHECK(CollectSweep(dir.string(), runs).missing.size() == 1);
  REQUIRE(WriteExitCode((dir / runs[1].folder).string(), 0).ok());
  const SweepCollection collection = CollectSweep(dir.string(), runs);
  CHECK(collection.missing.empty());
  CHECK(collection.results.size() == 2);
  CHECK(collection.ExitCode() == 0);
  CHECK(CollectionReport(collection, 2, dir.string()) ==
        "2 of 2 runs collected, 0 failed, 0 missing\n");
}

TEST_CASE("an exit_code file holding anything but one code", "[scenario][sweep]") {
  const fs::path dir = FreshDir("vireloc_sweep_collect_", "bad marker");
  std::ofstream(dir / "exit_code") << "0 1\n";
  CHECK_FALSE(ReadExitCode(dir.string()).ok());
  std::ofstream(dir / "exit_code") << "";
  CHECK_FALSE(ReadExitCode(dir.string()).ok());
  std::ofstream(dir / "exit_code") << "300\n";
  CHECK_FALSE(ReadExitCode(dir.string()).ok());
}

}  // namespace
}  // namespace vireloc::sim
