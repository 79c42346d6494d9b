// `vireloc inspect MAP [--vocab FILE]`: prints what a visual map holds as JSON — its
// keyframes per camera, its sections and every object landmark (label, centre,
// semi-axes, observations) — so a map can be checked without writing code.
// Exit 0, or 2 when the map cannot be read (the message says why).
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/cli/commands.hpp"
#include "vireloc/object_map_section.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::cli {

namespace {

void PrintInspectUsage() {
  std::fprintf(stderr,
               "usage: vireloc inspect MAP [--vocab FILE]\n"
               "  [--vocab FILE]   the vocabulary the map was built with (default: the build's)\n");
}

int Bad(const std::string& message) {
  std::fprintf(stderr, "vireloc inspect: %s\n", message.c_str());
  PrintInspectUsage();
  return 2;
}

nlohmann::json Vector3Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json KeyframesJson(const VisualMap& map) {
  std::map<int, int> per_camera;
  for (std::uint32_t id = 0; id < map.keyframe_count(); ++id) {
    const Result<KeyframeInfo> info = map.keyframe(id);
    if (info.ok()) ++per_camera[info->camera_id];
  }
  nlohmann::json cameras = nlohmann::json::object();
  for (const auto& [camera_id, count] : per_camera) cameras[std::to_string(camera_id)] = count;
  return {{"count", map.keyframe_count()}, {"per_camera_id", cameras}};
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
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      PrintInspectUsage();
      return 0;
    }
    if (a == "--vocab") {
      if (i + 1 >= args.size()) return Bad("--vocab needs a value");
      vocab_path = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return Bad("unknown option " + a);
    } else if (map_path.empty()) {
      map_path = a;
    } else {
      return Bad("one map only (got " + map_path + " and " + a + ")");
    }
  }
  if (map_path.empty()) return Bad("MAP is required");
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());
  auto map = VisualMap::Load(map_path, *vocabulary);
  if (!map.ok()) return Bad(map.message());
  auto objects = LoadObjectMap(*map);
  if (!objects.ok()) return Bad(objects.message());
  const nlohmann::json report = {{"map", map_path},
                                 {"format_version", VisualMap::kFormatVersion},
                                 {"keyframes", KeyframesJson(*map)},
                                 {"sections", map->SectionTags()},
                                 {"objects", ObjectsJson(*objects)}};
  std::printf("%s\n", report.dump(2).c_str());
  return 0;
}

}  // namespace vireloc::cli
