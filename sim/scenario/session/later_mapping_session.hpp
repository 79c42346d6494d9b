// A later mapping session of a scenario (`sessions:`): days or weeks after the first,
// the robot drives the first session's path again, in that session's light and scene
// (moved or removed objects), localized in the LiDAR map the first session built. The
// SDK's Mapper continues the saved visual map (Mapper::Open): keyframes where the place
// looks different, earlier objects re-estimated or retired, new ones added; the map is
// saved again, atomically. The LiDAR map is left as the first session built it.
//
// The pose the SDK is told is the robot's localization in that map: the true pose in
// the map frame M (slam_map_frame.hpp) with the SLAM's per-frame jitter, and no new
// drift (scan matching against a fixed map does not drift).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario/session/mapping_session.hpp"
#include "sim/scenario/session/scene_changes.hpp"

namespace vireloc::sim {

struct LaterSessionOutput {
  std::string name;
  int frames = 0;
  MapperSummary summary;                            // the Mapper's, after the session
  std::vector<EarlierObjectUpdate> object_updates;  // what it did to earlier objects
  ObjectMap object_map;                             // the map's objects after it
  ChangedScene scene;  // the scene it mapped: which objects were moved or removed
  std::map<std::uint32_t, ObjectSightings> sightings;  // detector truth: evaluation only
  double capture_ms = 0, points_ms = 0, objects_ms = 0;
};

struct LaterSessionContext {
  const ScenarioSpec* spec = nullptr;
  const World* world = nullptr;
  const RigConfig* rig_config = nullptr;
  const MappingOutput* first = nullptr;  // its path, states, map frame and LiDAR grid
  std::shared_ptr<const Vocabulary> vocabulary;
  std::string map_path;  // the visual map it opens and saves again
  int index = 0;         // into spec->sessions
  ProgressCallback progress;
  Deadline deadline;
};

// Errors: a scene change matching no object, an unreadable map, a renderer failure.
Result<LaterSessionOutput> RunLaterMappingSession(const LaterSessionContext& context);

}  // namespace vireloc::sim
