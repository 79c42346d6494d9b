// What a scene file says, as plain values: the floor plan, surfaces, posters, placed
// objects, lights, lanes and buildings of one scene in the map frame W (x along the
// scene's main axis, z up, origin at a free spot). scene_parser.hpp fills it from
// YAML and checks it; floor_plan_mesh and the World turn it into geometry.
// All lengths are metres, angles degrees (the YAML keys say _deg), colours linear RGB
// in [0, 1].
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vireloc::sim {

enum class SurfaceKind { kColor, kPhoto, kProcedural };
enum class ProceduralPattern {
  kNoise, kTiles, kCarpet, kConcrete, kAsphalt, kBricks, kPlanks, kGrass, kStripes
};

// A named surface appearance. Photo textures come from real photographs
// (plasma-workspace-wallpapers); procedural ones are generated from `seed`.
struct SurfaceMaterial {
  std::string name;
  SurfaceKind kind = SurfaceKind::kColor;
  Eigen::Vector3f color_rgb{0.8f, 0.8f, 0.8f};  // multiplies the texture
  std::string photo;                            // wallpaper name, e.g. "Autumn"
  ProceduralPattern pattern = ProceduralPattern::kNoise;
  std::uint32_t seed = 1;
  double tile_m = 1.0;  // the texture repeats every tile_m metres on walls/floors
  float specular = 0.05f;
  Eigen::Vector3f emissive_rgb{0.0f, 0.0f, 0.0f};
};

// A straight wall standing on z = 0. Openings (doorways) cut it from the floor up.
struct WallOpening {
  double along_m = 0.0;  // centre of the opening, measured from `from_m`
  double width_m = 1.0;
  double height_m = 2.1;
};

struct Wall {
  Eigen::Vector2d from_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d to_m = Eigen::Vector2d::Zero();
  double height_m = 3.0;
  double thickness_m = 0.15;
  std::string material;
  std::vector<WallOpening> openings;
};

// A horizontal polygon: a floor at z_m facing up, or a ceiling at z_m facing down.
struct FloorArea {
  std::vector<Eigen::Vector2d> polygon_m;  // counter-clockwise or clockwise, no self-crossing
  double z_m = 0.0;
  std::string material;
};

// An upright box: pillars and buildings.
struct Block {
  std::string name;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  Eigen::Vector3d size_m{0.5, 0.5, 3.0};  // x, y (before yaw), height
  double yaw_deg = 0.0;
  std::string material;       // sides
  std::string roof_material;  // top; empty = same as sides
};

// A picture hung flat on a wall: a quad whose front faces `facing_deg` (the
// direction of its outward normal in the xy plane).
struct Poster {
  std::string name;
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  double facing_deg = 0.0;
  Eigen::Vector2d size_m{1.0, 0.7};  // width, height
  std::string material;
};

// A furniture/plant/vehicle model from the SweetHome3D packs, placed in W.
struct PlacedObject {
  std::string name;
  std::string asset;  // "<pack>#<key>"
  std::string label;  // semantic class: chair, plant, cabinet, desk, car, tree ...
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // footprint centre
  std::optional<double> elevation_m;                     // default: the catalog's elevation
  double yaw_deg = 0.0;                                  // heading of the model's front (+x of O)
  double scale = 1.0;                                    // uniform, on top of the catalog size
  bool detectable = true;  // the simulated detector may report it
  bool obstacle = true;    // blocks IsFree (false for wall-hung or ceiling items)
};

enum class LampKindSpec { kPoint, kSpot };

struct LampSpec {
  std::string name;
  LampKindSpec kind = LampKindSpec::kPoint;
  Eigen::Vector3d position_m{0.0, 0.0, 2.5};
  Eigen::Vector3d direction{0.0, 0.0, -1.0};  // spot axis
  double cone_half_angle_deg = 35.0;
  Eigen::Vector3f color_rgb{1.0f, 0.95f, 0.85f};
  double intensity = 1.0;
  double range_m = 10.0;
  std::string group = "main";  // switchable together
  bool fixture = true;         // draw a small emissive panel at the lamp
};

struct SunSpec {
  double elevation_deg = 45.0;  // above the horizon
  double azimuth_deg = 135.0;   // direction the sun is seen in, counter-clockwise from +x
  Eigen::Vector3f color_rgb{1.0f, 0.97f, 0.9f};
  double intensity = 0.8;
};

// A vehicle/robot lane (for the planner and the park's roads): a polyline centre line.
struct Lane {
  std::string name;
  std::vector<Eigen::Vector2d> points_m;
  double width_m = 3.5;
  std::string material;  // road surface; empty = not drawn
};

struct SceneDescription {
  std::string name;
  std::string description;
  bool outdoor = false;
  std::vector<SurfaceMaterial> materials;
  std::vector<FloorArea> floors;
  std::vector<FloorArea> ceilings;
  std::vector<Wall> walls;
  std::vector<Block> pillars;
  std::vector<Block> buildings;
  std::vector<Poster> posters;
  std::vector<PlacedObject> objects;
  std::vector<LampSpec> lamps;
  SunSpec sun;
  Eigen::Vector3f ambient_rgb{0.3f, 0.3f, 0.3f};  // the "day" ambient
  std::vector<Lane> lanes;
};

}  // namespace vireloc::sim
