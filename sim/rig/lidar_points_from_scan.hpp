// Turns a simulated scan (renderers' LidarScan, every ray) into what a robot's
// driver hands its localizer (SDK LidarPoints, returns only). The one place the
// harness crosses from renderer types to SDK types for LiDAR data.
#pragma once

#include "renderers/embree/lidar_model.hpp"
#include "vireloc/primary_localizer.hpp"

namespace vireloc::sim {

// Keeps the rays with a return; X_BL is the LiDAR's mounting on the base.
LidarPoints ToLidarPoints(const render::LidarScan& scan, const Pose& X_BL, double timestamp_s);

}  // namespace vireloc::sim
