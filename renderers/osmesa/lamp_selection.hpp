// Which lamps light a frame: on, positive intensity and range, and with a range
// sphere that reaches the view frustum. Pure geometry (no GL), so it is testable and
// so the shader loops over only the lamps that can matter.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"

namespace vireloc::render {

// Indices into `lamps` of at most `max_lamps` lamps, nearest to the camera first
// when more than `max_lamps` qualify; otherwise in their original order.
std::vector<int> SelectVisibleLamps(const std::vector<Lamp>& lamps, const PinholeModel& pinhole,
                                    const Eigen::Isometry3d& X_WC, int max_lamps);

}  // namespace vireloc::render
