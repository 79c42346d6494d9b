// End-to-end runs of small scenarios (scenarios/fast/): exit codes and messages of
// `vireloc run` on bad input, determinism, a corrupted map file, an interrupted run.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scratch_files.hpp"
#include "sim/scenario/evaluation/guesses_csv.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

using testing::CliResult;
using testing::kCli;
using testing::kSource;
using testing::ReadText;
using testing::RunCli;

fs::path ScratchDir(const std::string& name) { return testing::FreshDir("vireloc_scenario_run_", name); }

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// A copy of a fast scenario in `dir` with one line replaced; scene and rig paths are
// made absolute so the copy lives outside the source tree.
fs::path VariantOf(const std::string& scenario, const std::string& from, const std::string& to, const fs::path& path) {
  std::string text = ReadText(kSource + "/scenarios/fast/" + scenario);
  text = Replaced(text, "scene: ../../scenes/", "scene: " + kSource + "/scenes/");
  text = Replaced(text, "rig: ../rigs/", "rig: " + kSource + "/scenarios/rigs/");
  std::ofstream(path) << Replaced(text, from, to);
  return path;
}

TEST_CASE("vireloc run: bad input exits 2 naming file, key and value", "[scenario][run]") {
  REQUIRE(fs::exists(kCli));
  const fs::path dir = ScratchDir("bad_input");
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"top_k: 3", "top_k: 3\ntop_kk: 4", "top_kk = 4: unknown key"},
      {"speed_mps: 1.0", "speed_mps: quick", "mapping.speed_mps = quick: must be a number"},
      {"/scenes/office.yaml", "/scenes/nowhere.yaml", "/scenes/nowhere.yaml: file not found"},
      // The office is 20 m deep: a 15 m offset from the aisle leaves it.
      {"offset_m: 0.5", "offset_m: 15", "relocalization.offset_m = 15: the offset path leaves the map"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path scenario =
        VariantOf("office_points_fast.yaml", cases[i].from, cases[i].to, dir / (std::to_string(i) + ".yaml"));
    const CliResult result = RunCli({"run", scenario.string(), "--out", (dir / std::to_string(i)).string()}, dir / "log");
    INFO(result.output);
    CHECK(result.exit_code == 2);
    CHECK_THAT(result.output, Catch::Contains(scenario.string()));
    CHECK_THAT(result.output, Catch::Contains(cases[i].expect));
  }
  const CliResult bad_set = RunCli({"run", kSource + "/scenarios/fast/office_points_fast.yaml", "--out",
                                    (dir / "set").string(), "--set", "relocalization.offset=1"},
                                   dir / "log");
  CHECK(bad_set.exit_code == 2);
  CHECK_THAT(bad_set.output, Catch::Contains("relocalization.offset = 1: unknown key"));
  CHECK(RunCli({"run"}, dir / "log").exit_code == 2);
}

TEST_CASE("vireloc run --max-minutes stops a run at its budget with exit 2", "[scenario][run]") {
  const fs::path dir = ScratchDir("max_minutes");
  const std::string scenario = kSource + "/scenarios/fast/office_points_fast.yaml";
  // A budget of 6 ms is over before the first mapping frame is rendered.
  const CliResult stopped = RunCli(
      {"run", scenario, "--out", (dir / "run").string(), "--max-minutes", "0.0001"}, dir / "log");
  INFO(stopped.output);
  CHECK(stopped.exit_code == 2);
  CHECK_THAT(stopped.output, Catch::Contains("--max-minutes 0.0001"));
  CHECK_THAT(stopped.output, Catch::Contains("mapping frame 1 of"));
  CHECK_FALSE(fs::exists(dir / "run" / "summary.json"));
  for (const char* bad : {"0", "-1", "nan", "inf", "soon"}) {
    INFO(bad);
    const CliResult refused = RunCli(
        {"run", scenario, "--out", (dir / "bad").string(), "--max-minutes", bad}, dir / "log");
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.output, Catch::Contains("--max-minutes"));
  }
}

// Wall-clock times differ from run to run: the timing block and the per-attempt medians.
nlohmann::json WithoutTiming(nlohmann::json summary) {
  summary.erase(kTimingKey);
  summary.erase("time_ms_p50");
  if (summary.contains("baseline_global")) summary["baseline_global"].erase("time_ms_p50");
  return summary;
}

TEST_CASE("same seed, same summary, and the saved map is checked on load", "[scenario][run]") {
  auto spec = LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml");
  REQUIRE(spec.ok());
  const fs::path first = ScratchDir("determinism_1"), second = ScratchDir("determinism_2");
  auto run_a = RunScenario(*spec, {first.string(), "", nullptr, Deadline{}});
  REQUIRE(run_a.ok());
  auto run_b = RunScenario(*spec, {second.string(), "", nullptr, Deadline{}});
  REQUIRE(run_b.ok());
  const auto summary_a = nlohmann::json::parse(ReadText(first / "summary.json"));
  const auto summary_b = nlohmann::json::parse(ReadText(second / "summary.json"));
  CHECK(WithoutTiming(summary_a).dump() == WithoutTiming(summary_b).dump());
  CHECK(summary_a.contains(kTimingKey));
  CHECK(ReadText(first / "groundtruth.tum") == ReadText(second / "groundtruth.tum"));
  CHECK(ReadText(first / "estimate.tum") == ReadText(second / "estimate.tum"));
  // The kidnap run carries the no-add-on baseline and its attempts.
  CHECK(summary_a["attempts"] == 4);
  CHECK(summary_a.contains("baseline"));
  // Wrong accepts are counted, for the add-on and for the baseline (share of attempts).
  CHECK(summary_a["wrong_accept_rate"].get<double>() >= 0.0);
  CHECK(summary_a["wrong_accept_rate"].get<double>() <= 1.0);
  CHECK(summary_a["baseline"].contains("wrong_accept_rate"));
  // ... and the LiDAR-only global search beside them, with its time per attempt.
  REQUIRE(summary_a.contains("baseline_global"));
  CHECK(summary_a["baseline_global"]["success_rate"].get<double>() >= 0.0);
  CHECK(summary_a["baseline_global"]["time_ms_p50"].get<double>() > 0.0);
  CHECK(ReadText(first / "attempts.csv")
            .find(",wrong_accept,baseline_wrong_accept,global_search_final_error_m,") !=
        std::string::npos);
  CHECK(summary_a["mapping"]["keyframes"].get<int>() > 0);
  CHECK(summary_a["mapping"]["map_points"].get<int>() > 0);  // triangulated (metric guesses)
  CHECK(ReadText(first / "attempts.csv").find(",top_point_guess_inliers,") != std::string::npos);
  // The visual check ran on the LiDAR stage's accepts: the add-on without it beside.
  REQUIRE(summary_a.contains("visual_check"));
  CHECK(summary_a["visual_check"]["unchecked_wrong_accept_rate"].get<double>() >= 0.0);
  CHECK(summary_a["visual_check"]["refusals"].get<int>() >= 0);
  CHECK(ReadText(first / "attempts.csv")
            .find(",check_verdict,check_matched_of_predicted,global_search_refused,") !=
        std::string::npos);
  CHECK(spec->relocalizer.visual_check.enabled);
  CHECK_FALSE(spec->relocalizer.visual_check.refuse_unverified);
  // What the guesses rest on: with objects on, every attempt is evaluated for the
  // mapped objects truly in view; this short route maps no object (too few sightings),
  // so no detection has a map label to be usable and none of them is in the map.
  REQUIRE(summary_a["mapping"]["objects"] == 0);
  for (const AttemptRecord& attempt : run_a->attempts) {
    CHECK(attempt.map_objects_in_view == 0);
    CHECK(attempt.usable_detections == 0);
    CHECK(attempt.top_point_guess_matches != 0);
  }
  // Every ranked guess with its credibility and its outcome: summary, guesses.csv, report.
  REQUIRE(summary_a.contains("credibility"));
  int ranked = 0;
  for (const AttemptRecord& attempt : run_a->attempts)
    ranked += static_cast<int>(attempt.ranked.size());
  CHECK(summary_a["credibility"]["all"]["guesses"] == ranked);
  CHECK(summary_a["credibility"]["top"]["guesses"].get<int>() <= 4);
  auto samples = ReadGuessesCsv((first / "guesses.csv").string());
  REQUIRE(samples.ok());
  CHECK(static_cast<int>(samples->size()) == ranked);
  CHECK_THAT(ReadText(first / "report.html"),
             Catch::Contains("Credibility: predicted vs observed"));
  // `vireloc credibility check` scores a model file on the run's guesses; the scenario
  // key `credibility` loads the same file and can leave the order to the merge rule.
  CredibilityModel model;
  model.weights[0] = -1.0;
  const std::string model_file = (first / "model.json").string();
  REQUIRE(SaveCredibilityModel(model_file, model).ok());
  const CliResult checked =
      RunCli({"credibility", "check", model_file, (first / "guesses.csv").string()},
             first / "credibility.json");
  REQUIRE(checked.exit_code == 0);
  CHECK(nlohmann::json::parse(checked.output)["calibration"]["samples"] == ranked);
  auto with_model = LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml",
                                 {{"credibility", "{order: false, model: " + model_file + "}"}});
  REQUIRE(with_model.ok());
  CHECK_FALSE(with_model->relocalizer.credibility.order_guesses);
  CHECK(with_model->relocalizer.credibility.model.weights[0] == -1.0);
  CHECK(spec->relocalizer.credibility.order_guesses);
  const auto broken_model =
      LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml",
                   {{"credibility", "{model: " + (first / "attempts.csv").string() + "}"}});
  REQUIRE_FALSE(broken_model.ok());
  CHECK_THAT(broken_model.message(), Catch::Contains("credibility.model"));
  for (const char* file : {"summary.json", "attempts.csv", "guesses.csv", "groundtruth.tum",
                           "estimate.tum", "report.html", kVisualMapFile, kGridMapFile}) {
    INFO(file);
    CHECK(fs::exists(first / file));
  }
  // A different seed changes the kidnap spots.
  auto other = LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml", {{"seed", "8"}});
  REQUIRE(other.ok());
  CHECK(other->seed == 8);
  // Metric point guesses are on unless the scenario says otherwise, for both halves.
  CHECK(spec->mapper.triangulation.enabled);
  CHECK(spec->relocalizer.metric_points.enabled);
  CHECK_FALSE(spec->relocalizer.metric_points.resection);
  auto plain = LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml",
                            {{"metric_point_guesses", "false"}, {"metric_resection", "true"}});
  REQUIRE(plain.ok());
  CHECK_FALSE(plain->mapper.triangulation.enabled);
  CHECK_FALSE(plain->relocalizer.metric_points.enabled);
  CHECK(plain->relocalizer.metric_points.resection);
  auto strict = LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml",
                             {{"visual_check", "strict"}});
  REQUIRE(strict.ok());
  CHECK(strict->relocalizer.visual_check.refuse_unverified);
  auto unchecked =
      LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml", {{"visual_check", "off"}});
  REQUIRE(unchecked.ok());
  CHECK_FALSE(unchecked->relocalizer.visual_check.enabled);
  CHECK_FALSE(
      LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml", {{"visual_check", "maybe"}})
          .ok());
  // One view unless the scenario asks for more (the robot turning in place between them).
  CHECK(spec->relocalization.view_count == 1);
  auto looking_around = LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml",
                                     {{"relocalization.views", "{count: 4, turn_deg: 90}"}});
  REQUIRE(looking_around.ok());
  CHECK(looking_around->relocalization.view_count == 4);
  CHECK(looking_around->relocalization.view_turn_deg == Approx(90));
  CHECK_FALSE(LoadScenario(kSource + "/scenarios/fast/office_kidnap_fast.yaml",
                           {{"relocalization.views", "{count: 0}"}})
                  .ok());

  // `vireloc inspect` reads the saved map back: the same keyframes the summary counts.
  const CliResult inspected = RunCli({"inspect", (first / kVisualMapFile).string()}, first / "inspect.json");
  REQUIRE(inspected.exit_code == 0);
  const auto contents = nlohmann::json::parse(inspected.output);
  CHECK(contents["keyframes"]["count"] == summary_a["mapping"]["keyframes"]);
  CHECK(contents["objects"].size() == summary_a["mapping"]["objects"].get<std::size_t>());
  const CliResult missing = RunCli({"inspect", (first / "no_such.vmap").string()}, first / "inspect.log");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.output, Catch::Contains("no_such.vmap"));

  SECTION("a corrupted or truncated map file is an error naming the file") {
    auto vocabulary = LoadDefaultVocabulary();
    REQUIRE(vocabulary.ok());
    auto shared = std::make_shared<const Vocabulary>(std::move(*vocabulary));
    REQUIRE(Relocalizer::Load({}, (first / kVisualMapFile).string(), shared).ok());
    const fs::path map_file = first / kVisualMapFile;
    std::string bytes = ReadText(map_file);
    REQUIRE(bytes.size() > 1000);
    bytes[bytes.size() / 2] ^= 0x5a;
    std::ofstream(map_file, std::ios::binary | std::ios::trunc) << bytes;
    auto corrupted = Relocalizer::Load({}, (first / kVisualMapFile).string(), shared);
    REQUIRE_FALSE(corrupted.ok());
    CHECK_THAT(corrupted.message(), Catch::Contains(map_file.string()));
    std::ofstream(map_file, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 3);
    auto truncated = Relocalizer::Load({}, (first / kVisualMapFile).string(), shared);
    REQUIRE_FALSE(truncated.ok());
    CHECK_THAT(truncated.message(), Catch::Contains(map_file.string()));
  }
}

TEST_CASE("vireloc run --seeds pools every seed's attempts into one summary",
          "[scenario][run][seeds]") {
  REQUIRE(fs::exists(kCli));
  const fs::path dir = ScratchDir("seeds");
  const CliResult run = RunCli({"run", kSource + "/scenarios/fast/office_points_fast.yaml", "--out",
                                (dir / "out").string(), "--seeds", "3,4"},
                               dir / "log");
  INFO(run.output);
  REQUIRE(run.exit_code == 0);
  const auto pooled = nlohmann::json::parse(ReadText(dir / "out" / "summary.json"));
  const auto first = nlohmann::json::parse(ReadText(dir / "out" / "seed_3" / "summary.json"));
  const auto second = nlohmann::json::parse(ReadText(dir / "out" / "seed_4" / "summary.json"));
  CHECK(pooled["seeds"] == nlohmann::json::array({3, 4}));
  CHECK(pooled["attempts"].get<int>() ==
        first["attempts"].get<int>() + second["attempts"].get<int>());
  const double expected_rate =
      (first["success_rate"].get<double>() * first["attempts"].get<int>() +
       second["success_rate"].get<double>() * second["attempts"].get<int>()) /
      pooled["attempts"].get<int>();
  CHECK(pooled["success_rate"].get<double>() == Approx(expected_rate));
  CHECK(pooled["intervals_95"]["success_rate"]["trials"] == pooled["attempts"]);
  CHECK(pooled["per_seed"].size() == 2);
  CHECK(RunCli({"run", kSource + "/scenarios/fast/office_points_fast.yaml", "--out",
                (dir / "bad").string(), "--seeds", "3,x"},
               dir / "log")
            .exit_code == 2);
}

TEST_CASE("an interrupted run leaves no half-written map", "[scenario][run]") {
  REQUIRE(fs::exists(kCli));
  const fs::path dir = ScratchDir("interrupted");
  const fs::path log = dir / "run.log";
  const std::string scenario = kSource + "/scenarios/fast/office_points_fast.yaml";
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    dup2(fd, STDOUT_FILENO);
    execl(kCli.c_str(), "vireloc", "run", scenario.c_str(), "--out", (dir / "out").c_str(), nullptr);
    _exit(127);
  }
  // Kill it the moment it announces the map save: the write is then in flight or done.
  bool killed = false;
  for (int i = 0; i < 6000 && !killed; ++i) {
    if (ReadText(log).find("[saving maps]") != std::string::npos) {
      kill(child, SIGKILL);
      killed = true;
    } else {
      usleep(10'000);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(killed);
  CHECK(WIFSIGNALED(status));
  // Either the map is not there yet, or it is whole: never a truncated target file.
  const fs::path map_file = dir / "out" / kVisualMapFile;
  if (fs::exists(map_file)) {
    auto vocabulary = LoadDefaultVocabulary();
    REQUIRE(vocabulary.ok());
    auto loaded = Relocalizer::Load({}, map_file.string(),
                                    std::make_shared<const Vocabulary>(std::move(*vocabulary)));
    CHECK(loaded.ok());
  }
  CHECK_FALSE(fs::exists(dir / "out" / "summary.json"));
}

}  // namespace
}  // namespace vireloc::sim
