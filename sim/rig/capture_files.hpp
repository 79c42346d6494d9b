// Writes one RigCapture to a folder as plain files other tools read directly:
//   <camera>.png        RGB8
//   <camera>_ids.png    16-bit instance ids (0 = nothing drawn)
//   <camera>_depth.png  16-bit z-depth in millimetres (0 = nothing within far_m;
//                       65535 = 65.535 m or farther: the format's ceiling)
//   <lidar>.csv         header x,y,z,range,object_id; one row per ray in scan order,
//                       point in the sensor frame L; a ray without return has
//                       x,y,z,range = nan and object_id 0
// Used by `vireloc render` and by anything that wants to dump frames.
#pragma once

#include <string>
#include <vector>

#include "sim/rig/sensor_rig.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

// Depth in metres to the PNG's millimetres, rounded, saturating at 65535.
std::uint16_t DepthToMillimetres(float depth_m);

// Creates `dir` if needed and writes every file; returns the paths written, or an
// error naming the file that could not be written.
Result<std::vector<std::string>> WriteCaptureFiles(const RigCapture& capture,
                                                   const std::string& dir);

}  // namespace vireloc::sim
