// The simulated world of one scene file: the triangle geometry both sensor backends
// draw (meshes in W with materials, textures and instance ids), the ground truth of
// every instance (label, pose, size: for sensors and evaluation only, never for the
// SDK), the lighting for a preset, the free-space query and the lanes.
//
// Map frame W: x along the scene's main axis, z up, origin at a free spot near the
// centre, so IsFree(0, 0, r) holds for a robot of ordinary size.
//
// A World is immutable after Load and cheap to copy (copies share the data); all
// const methods are safe to call from several threads.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "sim/world/free_space.hpp"
#include "sim/world/lighting_presets.hpp"
#include "sim/world/scene_description.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

// Ground truth of one instance id.
struct SceneObject {
  std::uint32_t instance_id = render::kNoInstance;  // >= 1, < 65536
  std::string name;   // the scene's object name, or "wall_3", "floor_0", "poster_2" ...
  std::string label;  // chair, plant, cabinet, desk, car, tree ... or the structural kinds
                      // wall, floor, ceiling, pillar, building, poster, lamp, road
  std::string asset;  // "<pack>#<key>" for placed models, empty for generated geometry
  bool detectable = false;  // placed objects marked detectable in the scene file
  // Object frame O: origin at the centre of its oriented bounding box, x forward
  // (the model's front), y left, z up. Generated geometry: identity rotation.
  Pose X_WO = Pose::Identity();
  Eigen::Vector3d size_O_m = Eigen::Vector3d::Zero();    // box extents along O's axes
  Eigen::Vector3d center_W_m = Eigen::Vector3d::Zero();  // centre of the axis-aligned box in W
  Eigen::Vector3d size_W_m = Eigen::Vector3d::Zero();    // axis-aligned extents in W
};

// One model used by the scene, for the credits (CC-BY packs need attribution).
struct AssetCredit {
  std::string reference;  // "<pack>#<key>"
  std::string name;
  std::string creator;
  std::string license;
  std::size_t triangles = 0;
  int instances = 0;
};

struct WorldOptions {
  std::string furniture_dir = "/usr/share/sweethome3d/furniture";
  std::string wallpaper_dir = "/usr/share/wallpapers";
  int max_photo_side_px = 640;  // posters and photo surfaces (a 1.2 m poster 2 m away is ~300 px)
  int max_asset_texture_side_px = 512;
  int procedural_side_px = 512;
};

class World {
 public:
  // Parses, validates and builds the scene. Errors name the file and the field, e.g.
  // "scenes/office.yaml: objects[4] 'chair_2': asset 'BlendSwap-CC-0#nope': pack ...".
  static Result<World> Load(const std::string& scene_path, const WorldOptions& options = {});
  // Builds from an already parsed description; `source` names it in errors.
  static Result<World> Build(SceneDescription description, const std::string& source,
                             const WorldOptions& options = {});

  const std::string& name() const;
  const std::string& source() const;  // the scene file path
  bool outdoor() const;
  const SceneDescription& description() const;

  const render::SceneGeometry& geometry() const;
  // Every instance id in the geometry, ordered by id (objects()[i].instance_id == i + 1).
  const std::vector<SceneObject>& objects() const;
  // nullptr for kNoInstance or an unknown id.
  const SceneObject* FindObject(std::uint32_t instance_id) const;

  // Lighting for a preset and overrides. Call CheckLighting first on user input:
  // unknown lamp groups are ignored here and out-of-range values clamped.
  render::Lighting Lighting(const LightingSpec& spec) const;
  Status CheckLighting(const LightingSpec& spec) const;
  std::vector<std::string> lamp_groups() const;

  // Free-space query in W (see free_space.hpp).
  bool IsFree(double x_m, double y_m, double radius_m) const;
  // Inside the walkable floor area (ignores obstacles).
  bool OnFloor(double x_m, double y_m) const;
  // The axis-aligned box around the floor areas, in W.
  const Bounds2d& bounds() const;
  // A uniformly random point p_W with IsFree(p, radius_m), drawn from the caller's
  // generator (kidnap spots, random starts); nullopt after max_tries misses.
  std::optional<Eigen::Vector2d> SampleFreePoint(std::mt19937_64& rng, double radius_m,
                                                 int max_tries = 10000) const;

  const std::vector<Lane>& lanes() const;
  const std::vector<AssetCredit>& credits() const;

 private:
  struct State;
  explicit World(std::shared_ptr<const State> state);
  std::shared_ptr<const State> state_;
};

}  // namespace vireloc::sim
