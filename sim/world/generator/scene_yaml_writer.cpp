#include "sim/world/generator/scene_yaml_writer.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>

namespace vireloc::sim {
namespace {

// A flow mapping built key by key: {a: 1, b: [2, 3]}.
class Flow {
 public:
  Flow& Add(const std::string& key, const std::string& value) {
    text_ += (text_.empty() ? "" : ", ") + key + ": " + value;
    return *this;
  }
  std::string str() const { return "{" + text_ + "}"; }

 private:
  std::string text_;
};

std::string Text(const std::string& value) {
  bool plain = !value.empty();
  for (const char c : value) {
    plain &=
        std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/';
  }
  for (const char* word : {"true", "false", "null", "yes", "no", "on", "off"})
    plain &= value != word;
  if (plain) return value;
  std::string quoted = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string Flag(bool value) { return value ? "true" : "false"; }

template <typename Vector>
std::string List(const Vector& values) {
  std::string text = "[";
  for (int i = 0; i < values.size(); ++i) {
    text += (i ? ", " : "") + FormatSceneNumber(static_cast<double>(values[i]));
  }
  return text + "]";
}

std::string Points(const std::vector<Eigen::Vector2d>& points) {
  std::string text = "[";
  for (std::size_t i = 0; i < points.size(); ++i) text += (i ? ", " : "") + List(points[i]);
  return text + "]";
}

const char* PatternName(ProceduralPattern pattern) {
  switch (pattern) {
    case ProceduralPattern::kNoise:
      return "noise";
    case ProceduralPattern::kTiles:
      return "tiles";
    case ProceduralPattern::kCarpet:
      return "carpet";
    case ProceduralPattern::kConcrete:
      return "concrete";
    case ProceduralPattern::kAsphalt:
      return "asphalt";
    case ProceduralPattern::kBricks:
      return "bricks";
    case ProceduralPattern::kPlanks:
      return "planks";
    case ProceduralPattern::kGrass:
      return "grass";
    case ProceduralPattern::kStripes:
      return "stripes";
  }
  return "noise";
}

std::string MaterialLine(const SurfaceMaterial& m) {
  const SurfaceMaterial defaults;
  Flow flow;
  if (m.kind == SurfaceKind::kPhoto) flow.Add("photo", Text(m.photo));
  if (m.kind == SurfaceKind::kProcedural) {
    flow.Add("procedural", PatternName(m.pattern)).Add("seed", std::to_string(m.seed));
    flow.Add("tile_m", FormatSceneNumber(m.tile_m));
  }
  flow.Add("color_rgb", List(m.color_rgb));
  if (m.specular != defaults.specular) flow.Add("specular", FormatSceneNumber(m.specular));
  if (m.emissive_rgb != defaults.emissive_rgb) flow.Add("emissive_rgb", List(m.emissive_rgb));
  return flow.str();
}

std::string AreaLine(const FloorArea& area, bool ceiling) {
  Flow flow;
  flow.Add("polygon_m", Points(area.polygon_m));
  if (ceiling || area.z_m != 0.0) flow.Add("z_m", FormatSceneNumber(area.z_m));
  return flow.Add("material", Text(area.material)).str();
}

std::string WallLine(const Wall& wall) {
  Flow flow;
  flow.Add("from_m", List(wall.from_m)).Add("to_m", List(wall.to_m));
  flow.Add("height_m", FormatSceneNumber(wall.height_m));
  flow.Add("thickness_m", FormatSceneNumber(wall.thickness_m)).Add("material", Text(wall.material));
  if (!wall.openings.empty()) {
    std::string openings = "[";
    for (std::size_t i = 0; i < wall.openings.size(); ++i) {
      const WallOpening& o = wall.openings[i];
      openings += (i ? ", " : "") + Flow()
                                        .Add("along_m", FormatSceneNumber(o.along_m))
                                        .Add("width_m", FormatSceneNumber(o.width_m))
                                        .Add("height_m", FormatSceneNumber(o.height_m))
                                        .str();
    }
    flow.Add("openings", openings + "]");
  }
  return flow.str();
}

std::string BlockLine(const Block& block) {
  Flow flow;
  flow.Add("name", Text(block.name)).Add("center_m", List(block.center_m));
  flow.Add("size_m", List(block.size_m));
  if (block.yaw_deg != 0.0) flow.Add("yaw_deg", FormatSceneNumber(block.yaw_deg));
  flow.Add("material", Text(block.material));
  if (block.roof_material != block.material) flow.Add("roof_material", Text(block.roof_material));
  return flow.str();
}

std::string PosterLine(const Poster& poster) {
  return Flow()
      .Add("name", Text(poster.name))
      .Add("center_m", List(poster.center_m))
      .Add("facing_deg", FormatSceneNumber(poster.facing_deg))
      .Add("size_m", List(poster.size_m))
      .Add("material", Text(poster.material))
      .str();
}

std::string ObjectLine(const PlacedObject& object) {
  Flow flow;
  flow.Add("name", Text(object.name)).Add("asset", Text(object.asset));
  flow.Add("label", Text(object.label)).Add("position_m", List(object.position_m));
  if (object.yaw_deg != 0.0) flow.Add("yaw_deg", FormatSceneNumber(object.yaw_deg));
  if (object.elevation_m) flow.Add("elevation_m", FormatSceneNumber(*object.elevation_m));
  if (object.scale != 1.0) flow.Add("scale", FormatSceneNumber(object.scale));
  if (!object.detectable) flow.Add("detectable", Flag(false));
  if (!object.obstacle) flow.Add("obstacle", Flag(false));
  return flow.str();
}

std::string LampLine(const LampSpec& lamp) {
  const LampSpec defaults;
  Flow flow;
  flow.Add("name", Text(lamp.name));
  if (lamp.kind == LampKindSpec::kSpot) {
    flow.Add("kind", "spot").Add("direction", List(lamp.direction));
    flow.Add("cone_half_angle_deg", FormatSceneNumber(lamp.cone_half_angle_deg));
  }
  flow.Add("position_m", List(lamp.position_m));
  if (lamp.color_rgb != defaults.color_rgb) flow.Add("color_rgb", List(lamp.color_rgb));
  flow.Add("intensity", FormatSceneNumber(lamp.intensity));
  flow.Add("range_m", FormatSceneNumber(lamp.range_m)).Add("group", Text(lamp.group));
  if (!lamp.fixture) flow.Add("fixture", Flag(false));
  return flow.str();
}

std::string LaneLine(const Lane& lane) {
  Flow flow;
  flow.Add("name", Text(lane.name)).Add("points_m", Points(lane.points_m));
  flow.Add("width_m", FormatSceneNumber(lane.width_m));
  if (!lane.material.empty()) flow.Add("material", Text(lane.material));
  return flow.str();
}

template <typename Item, typename Line>
void Section(std::ostringstream& out, const char* key, const std::vector<Item>& items, Line line) {
  if (items.empty()) return;
  out << key << ":\n";
  for (const Item& item : items) out << "  - " << line(item) << "\n";
}

}  // namespace

std::string FormatSceneNumber(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3f", value);
  std::string text = buffer;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text == "-0" ? "0" : text;
}

std::string SceneYaml(const SceneDescription& scene, const std::vector<std::string>& header_lines) {
  std::ostringstream out;
  for (const std::string& line : header_lines) out << "# " << line << "\n";
  out << "name: " << Text(scene.name) << "\n";
  out << "description: " << Text(scene.description) << "\n";
  out << "outdoor: " << Flag(scene.outdoor) << "\n";
  out << "ambient_rgb: " << List(scene.ambient_rgb) << "\n";
  out << "sun: "
      << Flow()
             .Add("elevation_deg", FormatSceneNumber(scene.sun.elevation_deg))
             .Add("azimuth_deg", FormatSceneNumber(scene.sun.azimuth_deg))
             .Add("color_rgb", List(scene.sun.color_rgb))
             .Add("intensity", FormatSceneNumber(scene.sun.intensity))
             .str()
      << "\n";
  out << "materials:\n";
  for (const SurfaceMaterial& material : scene.materials) {
    out << "  " << material.name << ": " << MaterialLine(material) << "\n";
  }
  Section(out, "floors", scene.floors, [](const FloorArea& a) { return AreaLine(a, false); });
  Section(out, "ceilings", scene.ceilings, [](const FloorArea& a) { return AreaLine(a, true); });
  Section(out, "walls", scene.walls, WallLine);
  Section(out, "pillars", scene.pillars, BlockLine);
  Section(out, "buildings", scene.buildings, BlockLine);
  Section(out, "posters", scene.posters, PosterLine);
  Section(out, "objects", scene.objects, ObjectLine);
  Section(out, "lamps", scene.lamps, LampLine);
  Section(out, "lanes", scene.lanes, LaneLine);
  return out.str();
}

}  // namespace vireloc::sim
