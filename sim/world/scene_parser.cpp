#include "sim/world/scene_parser.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/common/strict_yaml.hpp"

namespace vireloc::sim {
namespace {

// Every x and y in a scene (points, polygons, centres, positions) lies within 5 km of
// the origin: far beyond any building or park, and small enough that transforms and
// float geometry stay finite and precise (a 1e308 coordinate became inf on the way to
// the renderers, and the error then blamed another file).
constexpr double kMaxCoordinate_m = 5000.0;
constexpr double kMaxIntensity = 1000.0;

std::string Indexed(const std::string& list, std::size_t i) {
  return list + "[" + std::to_string(i) + "]";
}

Eigen::Vector3f Color(StrictYaml& in, const std::string& key, const Eigen::Vector3f& fallback) {
  return in.Vector3Or(key, fallback.cast<double>(), 0.0, 1.0).cast<float>();
}

bool IsPlainName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  }
  return true;
}

SurfaceMaterial ParseMaterial(StrictYaml& in, const std::string& name) {
  SurfaceMaterial material;
  material.name = name;
  if (in.Has("photo") && in.Has("procedural")) in.Fail("photo", "a material has photo or procedural, not both");
  material.color_rgb = Color(in, "color_rgb", material.color_rgb);
  if (in.Has("photo")) {
    material.kind = SurfaceKind::kPhoto;
    material.photo = in.Text("photo");
    if (!IsPlainName(material.photo)) in.Fail("photo", "must be a wallpaper name such as Autumn (letters, digits, _ or -)");
  }
  if (in.Has("procedural")) {
    static const std::map<std::string, ProceduralPattern> kPatterns = {
        {"noise", ProceduralPattern::kNoise},       {"tiles", ProceduralPattern::kTiles},
        {"carpet", ProceduralPattern::kCarpet},     {"concrete", ProceduralPattern::kConcrete},
        {"asphalt", ProceduralPattern::kAsphalt},   {"bricks", ProceduralPattern::kBricks},
        {"planks", ProceduralPattern::kPlanks},     {"grass", ProceduralPattern::kGrass},
        {"stripes", ProceduralPattern::kStripes}};
    std::vector<std::string> names;
    for (const auto& [key, value] : kPatterns) names.push_back(key);
    material.kind = SurfaceKind::kProcedural;
    material.pattern = kPatterns.at(in.Choice("procedural", "", names));
  }
  material.seed = static_cast<std::uint32_t>(in.IntegerOr("seed", 1, 0, 1 << 30));
  material.tile_m = in.NumberOr("tile_m", material.tile_m, 0.01, 1000.0);
  material.specular = static_cast<float>(in.NumberOr("specular", material.specular, 0.0, 1.0));
  material.emissive_rgb = Color(in, "emissive_rgb", material.emissive_rgb);
  in.Finish();
  return material;
}

WallOpening ParseOpening(StrictYaml& in, double wall_length_m, double wall_height_m) {
  WallOpening opening;
  opening.width_m = in.NumberOr("width_m", opening.width_m, 0.3, 50.0);
  opening.along_m = in.Number("along_m", opening.width_m / 2, wall_length_m - opening.width_m / 2);
  opening.height_m =
      in.NumberOr("height_m", std::min(opening.height_m, wall_height_m), 0.5, wall_height_m);
  in.Finish();
  return opening;
}

// A wall entry is one segment (from_m/to_m, may have openings) or a polyline
// (points_m, closed) expanded into segments.
std::vector<Wall> ParseWall(StrictYaml& in) {
  Wall base;
  base.height_m = in.NumberOr("height_m", base.height_m, 0.1, 100.0);
  base.thickness_m = in.NumberOr("thickness_m", base.thickness_m, 0.01, 5.0);
  base.material = in.Text("material");
  std::vector<Wall> walls;
  if (in.Has("points_m")) {
    if (in.Has("from_m") || in.Has("to_m")) in.Fail("points_m", "a wall has points_m or from_m/to_m, not both");
    const auto points = in.Points("points_m", 2, kMaxCoordinate_m);
    const bool closed = in.FlagOr("closed", false);
    for (std::size_t i = 0; i + 1 < points.size() + (closed ? 1 : 0); ++i) {
      Wall wall = base;
      wall.from_m = points[i];
      wall.to_m = points[(i + 1) % points.size()];
      walls.push_back(wall);
    }
  } else {
    Wall wall = base;
    wall.from_m = in.Vector2("from_m", -kMaxCoordinate_m, kMaxCoordinate_m);
    wall.to_m = in.Vector2("to_m", -kMaxCoordinate_m, kMaxCoordinate_m);
    const double length_m = (wall.to_m - wall.from_m).norm();
    if (length_m < 0.05) in.Fail("to_m", "a wall must be at least 0.05 m long");
    const auto openings = in.Sequence("openings");
    for (std::size_t i = 0; i < openings.size(); ++i) {
      StrictYaml entry(openings[i], in.file(), Indexed(in.KeyPath("openings"), i));
      wall.openings.push_back(ParseOpening(entry, length_m, wall.height_m));
    }
    walls.push_back(wall);
  }
  for (const Wall& wall : walls) {
    if ((wall.to_m - wall.from_m).norm() < 0.05) in.Fail("points_m", "consecutive points must be at least 0.05 m apart");
  }
  in.Finish();
  return walls;
}

FloorArea ParseArea(StrictYaml& in, double default_z_m) {
  FloorArea area;
  area.polygon_m = in.Points("polygon_m", 3, kMaxCoordinate_m);
  area.z_m = in.NumberOr("z_m", default_z_m, -100.0, 100.0);
  area.material = in.Text("material");
  in.Finish();
  return area;
}

Block ParseBlock(StrictYaml& in, const std::string& default_name) {
  Block block;
  block.name = in.TextOr("name", default_name);
  block.center_m = in.Vector2("center_m", -kMaxCoordinate_m, kMaxCoordinate_m);
  block.size_m = in.Vector3("size_m", 0.01, 1000.0);
  block.yaw_deg = in.NumberOr("yaw_deg", 0.0, -360.0, 360.0);
  block.material = in.Text("material");
  block.roof_material = in.TextOr("roof_material", block.material);
  in.Finish();
  return block;
}

Poster ParsePoster(StrictYaml& in, const std::string& default_name) {
  Poster poster;
  poster.name = in.TextOr("name", default_name);
  poster.center_m = in.Vector3("center_m", -kMaxCoordinate_m, kMaxCoordinate_m);
  poster.facing_deg = in.Number("facing_deg", -360.0, 360.0);
  poster.size_m = in.Vector2("size_m", 0.05, 100.0);
  poster.material = in.Text("material");
  in.Finish();
  return poster;
}

PlacedObject ParseObject(StrictYaml& in, const std::string& default_name) {
  PlacedObject object;
  object.name = in.TextOr("name", default_name);
  object.asset = in.Text("asset");
  const auto hash = object.asset.find('#');
  if (hash == std::string::npos || hash == 0 || hash + 1 == object.asset.size()) {
    in.Fail("asset", "must be '<pack>#<key>', e.g. 'BlendSwap-CC-0#armchair'");
  }
  object.label = in.Text("label");
  if (!IsPlainName(object.label)) in.Fail("label", "must be a class name such as chair (letters, digits, _ or -)");
  object.position_m = in.Vector2("position_m", -kMaxCoordinate_m, kMaxCoordinate_m);
  if (in.Has("elevation_m")) object.elevation_m = in.Number("elevation_m", -100.0, 100.0);
  object.yaw_deg = in.NumberOr("yaw_deg", 0.0, -360.0, 360.0);
  object.scale = in.NumberOr("scale", 1.0, 0.05, 20.0);
  object.detectable = in.FlagOr("detectable", true);
  object.obstacle = in.FlagOr("obstacle", true);
  in.Finish();
  return object;
}

LampSpec ParseLamp(StrictYaml& in, const std::string& default_name) {
  LampSpec lamp;
  lamp.name = in.TextOr("name", default_name);
  lamp.kind = in.Choice("kind", "point", {"point", "spot"}) == "spot" ? LampKindSpec::kSpot
                                                                       : LampKindSpec::kPoint;
  lamp.position_m = in.Vector3("position_m", -kMaxCoordinate_m, kMaxCoordinate_m);
  lamp.direction = in.Vector3Or("direction", lamp.direction, -1.0, 1.0);
  if (lamp.direction.norm() < 1e-6) in.Fail("direction", "must not be the zero vector");
  lamp.direction.normalize();
  lamp.cone_half_angle_deg =
      in.NumberOr("cone_half_angle_deg", lamp.cone_half_angle_deg, 1.0, 89.0);
  lamp.color_rgb = Color(in, "color_rgb", lamp.color_rgb);
  lamp.intensity = in.NumberOr("intensity", lamp.intensity, 0.0, kMaxIntensity);
  lamp.range_m = in.NumberOr("range_m", lamp.range_m, 0.1, 1000.0);
  lamp.group = in.TextOr("group", lamp.group);
  if (!IsPlainName(lamp.group)) in.Fail("group", "must be a name (letters, digits, _ or -)");
  lamp.fixture = in.FlagOr("fixture", lamp.fixture);
  in.Finish();
  return lamp;
}

Lane ParseLane(StrictYaml& in, const std::string& default_name) {
  Lane lane;
  lane.name = in.TextOr("name", default_name);
  lane.points_m = in.Points("points_m", 2, kMaxCoordinate_m);
  lane.width_m = in.NumberOr("width_m", lane.width_m, 0.3, 100.0);
  lane.material = in.TextOr("material", "");
  in.Finish();
  return lane;
}

SunSpec ParseSun(StrictYaml& in) {
  SunSpec sun;
  sun.elevation_deg = in.NumberOr("elevation_deg", sun.elevation_deg, -90.0, 90.0);
  sun.azimuth_deg = in.NumberOr("azimuth_deg", sun.azimuth_deg, -360.0, 360.0);
  sun.color_rgb = Color(in, "color_rgb", sun.color_rgb);
  sun.intensity = in.NumberOr("intensity", sun.intensity, 0.0, 100.0);
  in.Finish();
  return sun;
}

// Runs `parse` on every element of the list `key`, with "key[i]" paths.
template <typename Parse>
void ForEach(StrictYaml& root, const std::string& key, Parse parse) {
  const auto elements = root.Sequence(key);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    StrictYaml entry(elements[i], root.file(), Indexed(key, i));
    parse(entry, Indexed(key, i), i);
  }
}

void CheckMaterial(const std::set<std::string>& defined, StrictYaml& root, const std::string& path,
                   const std::string& name) {
  if (!name.empty() && defined.count(name) == 0) {
    throw YamlError(root.file() + ": " + path + ".material = " + name +
                    ": no such material under materials");
  }
}

void CheckUniqueNames(const SceneDescription& scene, const std::string& file) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!names.insert(scene.objects[i].name).second) {
      throw YamlError(file + ": " + Indexed("objects", i) + ".name = " + scene.objects[i].name +
                      ": object names must be unique");
    }
  }
}

void CheckReferences(const SceneDescription& scene, StrictYaml& root) {
  std::set<std::string> defined;
  for (const SurfaceMaterial& m : scene.materials) defined.insert(m.name);
  for (std::size_t i = 0; i < scene.floors.size(); ++i) CheckMaterial(defined, root, Indexed("floors", i), scene.floors[i].material);
  for (std::size_t i = 0; i < scene.ceilings.size(); ++i) CheckMaterial(defined, root, Indexed("ceilings", i), scene.ceilings[i].material);
  for (std::size_t i = 0; i < scene.walls.size(); ++i) CheckMaterial(defined, root, "walls (segment " + std::to_string(i) + ")", scene.walls[i].material);
  for (std::size_t i = 0; i < scene.pillars.size(); ++i) CheckMaterial(defined, root, Indexed("pillars", i), scene.pillars[i].material);
  for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
    CheckMaterial(defined, root, Indexed("buildings", i), scene.buildings[i].material);
    CheckMaterial(defined, root, Indexed("buildings", i) + ".roof", scene.buildings[i].roof_material);
  }
  for (std::size_t i = 0; i < scene.posters.size(); ++i) CheckMaterial(defined, root, Indexed("posters", i), scene.posters[i].material);
  for (std::size_t i = 0; i < scene.lanes.size(); ++i) CheckMaterial(defined, root, Indexed("lanes", i), scene.lanes[i].material);
}

SceneDescription ParseRoot(StrictYaml& root) {
  SceneDescription scene;
  scene.name = root.Text("name");
  scene.description = root.TextOr("description", "");
  scene.outdoor = root.FlagOr("outdoor", false);
  scene.ambient_rgb = Color(root, "ambient_rgb", scene.ambient_rgb);
  if (root.Has("sun")) {
    StrictYaml sun = root.Child("sun");
    scene.sun = ParseSun(sun);
  }
  return scene;
}

}  // namespace

Result<SceneDescription> ParseSceneText(const std::string& yaml_text, const std::string& file) {
  try {
    StrictYaml root(ParseYamlDocument(yaml_text, file), file, "");
    SceneDescription scene = ParseRoot(root);
    if (const YAML::Node materials = root.Raw("materials"); materials.IsDefined()) {
      if (!materials.IsMap()) root.Fail("materials", "must be a mapping of material names to materials");
      for (const auto& entry : materials) {
        const std::string name = entry.first.as<std::string>();
        if (!IsPlainName(name)) throw YamlError(file + ": materials." + name + ": material names use letters, digits, _ or -");
        StrictYaml in(entry.second, file, "materials." + name);
        scene.materials.push_back(ParseMaterial(in, name));
      }
    }
    ForEach(root, "floors", [&](StrictYaml& in, const std::string&, std::size_t) {
      scene.floors.push_back(ParseArea(in, 0.0));
    });
    ForEach(root, "ceilings", [&](StrictYaml& in, const std::string&, std::size_t) {
      scene.ceilings.push_back(ParseArea(in, 3.0));
    });
    ForEach(root, "walls", [&](StrictYaml& in, const std::string&, std::size_t) {
      for (Wall& wall : ParseWall(in)) scene.walls.push_back(std::move(wall));
    });
    ForEach(root, "pillars", [&](StrictYaml& in, const std::string&, std::size_t i) {
      scene.pillars.push_back(ParseBlock(in, "pillar_" + std::to_string(i)));
    });
    ForEach(root, "buildings", [&](StrictYaml& in, const std::string&, std::size_t i) {
      scene.buildings.push_back(ParseBlock(in, "building_" + std::to_string(i)));
    });
    ForEach(root, "posters", [&](StrictYaml& in, const std::string&, std::size_t i) {
      scene.posters.push_back(ParsePoster(in, "poster_" + std::to_string(i)));
    });
    ForEach(root, "objects", [&](StrictYaml& in, const std::string&, std::size_t i) {
      scene.objects.push_back(ParseObject(in, "object_" + std::to_string(i)));
    });
    ForEach(root, "lamps", [&](StrictYaml& in, const std::string&, std::size_t i) {
      scene.lamps.push_back(ParseLamp(in, "lamp_" + std::to_string(i)));
    });
    ForEach(root, "lanes", [&](StrictYaml& in, const std::string&, std::size_t i) {
      scene.lanes.push_back(ParseLane(in, "lane_" + std::to_string(i)));
    });
    root.Finish();
    if (scene.floors.empty()) throw YamlError(file + ": floors: a scene needs at least one floor area (the walkable region)");
    CheckReferences(scene, root);
    CheckUniqueNames(scene, file);
    return scene;
  } catch (const YamlError& e) {
    return Status::Error(e.what());
  } catch (const YAML::Exception& e) {
    return Status::Error(file + ": " + e.what());
  }
}

Result<SceneDescription> ParseSceneFile(const std::string& path) {
  std::ifstream stream(path);
  if (!stream) return Status::Error(path + ": cannot read the scene file");
  std::stringstream text;
  text << stream.rdbuf();
  return ParseSceneText(text.str(), path);
}

}  // namespace vireloc::sim
