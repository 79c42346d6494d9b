// A ground robot's pose from two objects (the minimal case once the base stands
// upright on the floor: three unknowns x, y, yaw against two bearings of two
// values each). For every heading the two horizontal bearings are two rays through
// two known points, which fixes where the camera stands; the bearings' elevations
// (the objects' heights against the camera's) then pick the headings at which the
// ranges agree. P3P needs a third object that a narrow view or an offset path often
// does not have.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"

namespace vireloc::internal {

struct PlanarPairOptions {
  int heading_steps = 720;          // the search over headings, 0.5 deg apart
  double max_height_miss_m = 0.15;  // the two objects' heights vs the bearings, RMS
  double min_range_m = 0.3;         // objects at least this far in front, horizontally
  // At least one bearing this far above or below the horizon: level bearings carry no
  // range, and the heading is then left open.
  double min_elevation_deg = 1.0;
};

// Base poses X_WB (on the floor z = 0, upright) under which the camera at X_BC sees
// the object centres `centers_W` along the rays through `pixels` (undistorted), best
// fitting first; at most one per local minimum of the height miss over headings.
// Empty when no heading fits, e.g. both centres at the camera's height, where the
// elevations carry no range.
std::vector<Pose> PlanarPosesFromPair(const std::array<Eigen::Vector3d, 2>& centers_W,
                                      const std::array<Eigen::Vector2d, 2>& pixels,
                                      const CameraIntrinsics& intrinsics, const Pose& X_BC,
                                      const PlanarPairOptions& options = {});

}  // namespace vireloc::internal
