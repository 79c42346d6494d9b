// A recorder of the run as the robot's own logger would see it: per instant the
// cameras' images (with intrinsics, mounting and the detector's boxes), the LiDAR's
// scan and, while mapping, the SLAM's pose; beside it the ground truth, which a
// recording keeps on its own channel for the evaluation. `vireloc run --record-bag`
// writes one as a ROS bag (ros/record/bag_session_recorder.hpp); the sessions only
// call it.
#pragma once

#include <optional>
#include <vector>

#include "sim/rig/rig_config.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct RecordedInstant {
  // The run's clock: mapping frames from 0; attempts numbered from 0 on their own
  // clock (RecordedInstant::attempt), which the recorder lays after the mapping.
  double time_s = 0;
  int attempt = -1;                   // -1: a mapping frame; else the attempt's index
  std::optional<Pose> X_MB_slam;      // mapping: the SLAM's estimate; lost: none
  Pose X_WB_true = Pose::Identity();  // ground truth in the world W
  Pose X_MB_true = Pose::Identity();  // the same in the SLAM's map frame M (a correct answer)
  const std::vector<CameraImage>* cameras = nullptr;  // what the SDK is given
  const std::vector<LidarCapture>* lidars = nullptr;  // the rig's scans
};

class SessionRecorder {
 public:
  virtual ~SessionRecorder() = default;
  // Once, before the first instant.
  virtual Status Begin(const RigConfig& rig) = 0;
  virtual Status Record(const RecordedInstant& instant) = 0;
  // Once, after the last; commits the recording.
  virtual Status Finish() = 0;
};

}  // namespace vireloc::sim
