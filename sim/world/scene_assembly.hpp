// Turns a checked SceneDescription into what the World serves: one SceneGeometry
// (generated floor plan + loaded models, all in W), the ground truth of every
// instance id, the obstacle boxes for the free-space query and the asset credits.
// Instance ids are handed out in a fixed order (floors, ceilings, walls, pillars,
// buildings, posters, lanes, lamp fixtures, objects), so a scene file always gets
// the same ids.
#pragma once

#include <string>
#include <vector>

#include "sim/world/oriented_box.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {

struct AssembledScene {
  render::SceneGeometry geometry;
  std::vector<SceneObject> objects;  // objects[i].instance_id == i + 1
  std::vector<OrientedBox> obstacles;
  std::vector<AssetCredit> credits;
};

Result<AssembledScene> AssembleScene(const SceneDescription& scene, const std::string& source,
                                     const WorldOptions& options);

}  // namespace vireloc::sim
