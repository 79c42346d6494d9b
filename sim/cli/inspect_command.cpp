// `vireloc inspect MAP [--vocab FILE]`: prints what a visual map holds as JSON — its
// keyframes per camera and per mapping session, its sections and every object landmark (label,
// centre, semi-axes, observations) — so a map can be checked without writing code. Exit 0, or 2
// when the map cannot be read (the message says why).
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/cli/cli_app.hpp"
#include "vireloc/object_map_section.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::cli {

namespace {

nlohmann::json Vector3Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json KeyframesJson(const VisualMap& map) {
  std::map<int, int> per_camera;
  std::vector<int> per_session(map.session_count(), 0);
  for (std::uint32_t id = 0; id < map.keyframe_count(); ++id) {
    const Result<KeyframeInfo> info = map.keyframe(id);
    if (!info.ok()) continue;
    ++per_camera[info->camera_id];
    ++per_session.at(info->session);  // the map checked session < session_count on Load
  }
  nlohmann::json cameras = nlohmann::json::object();
  for (const auto& [camera_id, count] : per_camera) cameras[std::to_string(camera_id)] = count;
  return {{"count", map.keyframe_count()},
          {"per_camera_id", cameras},
          {"sessions", map.session_count()},
          {"per_session", per_session}};
}

nlohmann::json ObjectsJson(const ObjectMap& objects) {
  nlohmann::json list = nlohmann::json::array();
  for (const MapObject& object : objects.objects()) {
    list.push_back({{"id", object.id},
                    {"label", object.label},
                    {"center_W_m", Vector3Json(object.ellipsoid.center_W)},
                    {"semi_axes_m", Vector3Json(object.ellipsoid.semi_axes_m)},
                    {"observations", object.observation_count}});
  }
  return list;
}

}  // namespace

int RunInspectCommand(const Args& args) {
  std::string map_path, vocab_path;
  CLI::App app("Print what a visual map holds, as JSON.", "vireloc inspect");
  app.option_defaults()->always_capture_default();
  app.add_option("MAP", map_path, "the visual map file")->required();
  app.add_option("--vocab", vocab_path,
                 "the vocabulary the map was built with (default: the installed one)");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  const auto Bad = [&app](const std::string& message) { return BadInput(app, message); };
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());
  auto map = VisualMap::Load(map_path, *vocabulary);
  if (!map.ok()) return Bad(map.message());
  auto objects = LoadObjectMap(*map);
  if (!objects.ok()) return Bad(map_path + ": " + objects.message());
  const nlohmann::json report = {{"map", map_path},
                                 {"format_version", VisualMap::kFormatVersion},
                                 {"keyframes", KeyframesJson(*map)},
                                 {"sections", map->SectionTags()},
                                 {"objects", ObjectsJson(*objects)}};
  std::printf("%s\n", report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  return 0;
}

}  // namespace vireloc::cli
