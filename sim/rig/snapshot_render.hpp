// One snapshot of every sensor of a rig in a scene from one robot pose, written to
// a folder: what `vireloc render` does, as a library call so it can be tested
// without a process. Input problems (scene file, rig file, lighting name, a pose
// that is not a free spot) come back as exit code 2 with a message naming the file
// and the field; failures to render or write as exit code 1.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vireloc::sim {

struct SnapshotRequest {
  std::string scene_path;
  double x_m = 0.0, y_m = 0.0, yaw_deg = 0.0;  // robot base B on the floor of W
  std::string rig_path;                        // empty: kDefaultRigPath
  std::string lighting = "day";                // preset name
  std::uint64_t seed = 0;
  std::string out_dir;
  double robot_radius_m = 0.25;  // footprint that must be free around (x_m, y_m)
};

struct SnapshotOutcome {
  int exit_code = 0;               // 0 ok, 1 render/write failure, 2 bad input
  std::string message;             // empty when ok
  std::vector<std::string> files;  // written, when ok
};

// Loads rig and scene, checks the pose, renders frame 0 with `seed`, writes the
// files (capture_files.hpp) plus <out_dir>/render.json (poses and intrinsics).
// `progress`, when set, receives one-line progress notes for long steps.
SnapshotOutcome RenderSnapshot(const SnapshotRequest& request,
                               const std::function<void(const std::string&)>& progress = {});

}  // namespace vireloc::sim
