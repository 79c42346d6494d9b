// Issue 18: scenarios with later mapping sessions. The loader reads `sessions:` and names
// what is wrong; a run maps again on the saved map, keeps the first session's map beside
// the final one, and reports each session and relocalization against both maps.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scratch_files.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::kSource;
using testing::ReadText;

const char* kBase = R"(
name: test
scene: scene.yaml
rig: rig.yaml
features: both
mapping: {path: [[0, 0], [10, 0]], lighting: day}
relocalization: {offset_m: 0.5}
)";

Result<ScenarioSpec> ParseWith(const std::string& sessions) {
  static testing::LoaderScratchDir dir("vireloc_sessions_loader_");
  return ParseScenario(std::string(kBase) + sessions, dir.file("test.yaml"), {});
}

std::shared_ptr<const Vocabulary> DefaultVocabulary() {
  auto vocabulary = LoadDefaultVocabulary();
  REQUIRE(vocabulary.ok());
  return std::make_shared<const Vocabulary>(std::move(*vocabulary));
}

}  // namespace

TEST_CASE("sessions: the loader reads each and names what is wrong", "[scenario][sessions]") {
  auto spec = ParseWith(
      "sessions:\n"
      "  - {name: evening, lighting: evening}\n"
      "  - scene_changes: [{label: chair, fraction: 0.3, action: move, move_m: [0.7, 0]}]\n");
  REQUIRE(spec.ok());
  REQUIRE(spec->sessions.size() == 2);
  CHECK(spec->sessions[0].name == "evening");
  REQUIRE(spec->sessions[0].lighting.has_value());
  CHECK(spec->sessions[0].lighting->preset == LightingPreset::kEvening);
  CHECK(spec->sessions[1].name == "session 3");
  CHECK_FALSE(spec->sessions[1].lighting.has_value());
  REQUIRE(spec->sessions[1].scene_changes.size() == 1);
  CHECK(spec->sessions[1].scene_changes[0].move_m.x() == 0.7);
  CHECK(ParseWith("")->sessions.empty());

  CHECK_THAT(ParseWith("sessions: []\n").message(), Catch::Contains("must be a non-empty list"));
  CHECK_THAT(ParseWith("sessions: {name: x}\n").message(),
             Catch::Contains("must be a non-empty list"));
  CHECK_THAT(ParseWith("sessions: [{nmae: x}]\n").message(), Catch::Contains("sessions[0].nmae"));
  CHECK_THAT(ParseWith("sessions: [{lighting: noon}]\n").message(),
             Catch::Contains("sessions[0].lighting = noon"));
  CHECK_THAT(ParseWith("sessions: [{scene_changes: [{label: chair, fraction: 2}]}]\n").message(),
             Catch::Contains("sessions[0].scene_changes[0].fraction"));
}

TEST_CASE("a run with sessions maps again on the saved map and compares both maps",
          "[scenario][sessions]") {
  auto spec = LoadScenario(kSource + "/scenarios/fast/office_sessions_fast.yaml");
  REQUIRE(spec.ok());
  const fs::path out = FreshDir("vireloc_sessions_", "run");
  auto run = RunScenario(*spec, {out.string(), "", nullptr, Deadline{}});
  REQUIRE(run.ok());
  const nlohmann::json summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  const int first_keyframes = summary["mapping"]["keyframes"];
  REQUIRE(first_keyframes > 10);
  REQUIRE(summary["sessions"].size() == 2);
  const nlohmann::json& revisit = summary["sessions"][0];
  const nlohmann::json& moved = summary["sessions"][1];
  CHECK(revisit["name"] == "revisit_unchanged");
  INFO("revisit: " << revisit.dump());
  INFO("moved: " << moved.dump());
  // The same path, nothing changed: the map holds nearly every view already.
  CHECK(revisit["keyframes_added"].get<int>() < 0.05 * first_keyframes);
  CHECK(revisit["skipped_known_view"].get<int>() > 0.8 * first_keyframes);
  CHECK(revisit["objects_retired"] == 0);
  CHECK(moved["keyframes"].get<int>() ==
        revisit["keyframes"].get<int>() + moved["keyframes_added"].get<int>());
  CHECK(moved["moved_at_new_place"].get<int>() <= moved["moved_objects"].get<int>());

  // Both maps are on disk; the final one records three sessions, its keyframes by session.
  auto vocabulary = DefaultVocabulary();
  auto first_map = VisualMap::Load((out / kFirstSessionMapFile).string(), vocabulary);
  REQUIRE(first_map.ok());
  CHECK(first_map->session_count() == 1);
  CHECK(static_cast<int>(first_map->keyframe_count()) == first_keyframes);
  auto final_map = VisualMap::Load((out / kVisualMapFile).string(), vocabulary);
  REQUIRE(final_map.ok());
  CHECK(final_map->session_count() == 3);
  CHECK(static_cast<int>(final_map->keyframe_count()) == moved["keyframes"].get<int>());
  if (final_map->keyframe_count() > std::size_t(first_keyframes)) {
    CHECK(final_map->keyframe(first_keyframes)->session >= 1);
  }

  // Relocalization against the first session's map, beside the final map's numbers.
  REQUIRE(summary.contains("first_session_map"));
  CHECK(summary["first_session_map"]["success_rate"].is_number());
  CHECK(summary["first_session_map"]["shares"]["within_5m"].is_number());
  CHECK(summary["first_session_map"]["objects"]["shares"]["within_5m"].is_number());
  const std::string report = ReadText(out / "report.html");
  CHECK(report.find("<h2>Mapping sessions</h2>") != std::string::npos);
  CHECK(report.find("the first session's map") != std::string::npos);
}

TEST_CASE("a session's scene change that matches nothing is an error naming it",
          "[scenario][sessions]") {
  auto spec = LoadScenario(kSource + "/scenarios/fast/office_sessions_fast.yaml");
  REQUIRE(spec.ok());
  spec->sessions[1].scene_changes[0].label = "unicorn";
  const fs::path out = FreshDir("vireloc_sessions_", "bad_label");
  auto run = RunScenario(*spec, {out.string(), "", nullptr, Deadline{}});
  REQUIRE_FALSE(run.ok());
  CHECK_THAT(run.message(), Catch::Contains("sessions[1].scene_changes[0].label = unicorn"));
}

}  // namespace vireloc::sim
