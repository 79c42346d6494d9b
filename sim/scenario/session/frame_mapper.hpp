// One mapping frame of a session: render every camera (auto-exposure settled on the
// first), run the simulated detector, feed the SDK's Mapper with the pose the robot
// believes, and (first session) insert the LiDAR scan into the LiDAR map at that pose.
// Shared by the first mapping session and the later ones (later_mapping_session.hpp).
#pragma once

#include <vector>

#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "sim/localizer/occupancy_grid_builder_2d.hpp"
#include "sim/rig/simulated_detector.hpp"
#include "sim/scenario/session/mapping_session.hpp"

namespace vireloc::sim {

// Everything per mapping frame: render, the detector, the SDK's Mapper, the LiDAR.
// Writes into `out`: its mapper, timings, sightings and scan poses.
class FrameMapper {
 public:
  // At most one of grid_builder (2d) and cloud_builder (3d) is set; detector is null
  // when objects are not mapped.
  FrameMapper(const MappingContext& context, MappingOutput* out,
              OccupancyGridBuilder2D* grid_builder, VoxelCloudBuilder3D* cloud_builder,
              const SimulatedDetector* detector, int lidar)
      : context_(context),
        out_(out),
        grid_builder_(grid_builder),
        cloud_builder_(cloud_builder),
        detector_(detector),
        lidar_(lidar),
        cameras_(context.rig->config().CameraInfos()) {}

  // Either builder may be null (a later session adds nothing to the LiDAR map).
  // `frame_index` seeds the sensors' noise (state.frame_index in the first session).
  Status Map(const RobotState& state, const Pose& X_WB_slam, const render::Lighting& lighting,
             std::uint64_t frame_index);

 private:
  std::vector<Detection> Detect(const CameraCapture& camera, const RobotState& state,
                                std::uint64_t frame_index);
  // Evaluation only: which true object the detector reported, and from where.
  void RecordSighting(std::uint32_t instance_id, const Pose& X_WC);

  const MappingContext& context_;
  MappingOutput* out_;
  OccupancyGridBuilder2D* grid_builder_;
  VoxelCloudBuilder3D* cloud_builder_;
  const SimulatedDetector* detector_;
  int lidar_;
  std::vector<CameraInfo> cameras_;
  bool exposure_settled_ = false;
};

}  // namespace vireloc::sim
