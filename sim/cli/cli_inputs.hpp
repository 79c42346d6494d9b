// Inputs the robot-facing commands (map, relocalize) share: a camera mounting given on
// the command line, and a detector's output for one image as JSON:
//   [{"label": "chair", "box": [x_min, y_min, x_max, y_max], "confidence": 0.9}, ...]
// boxes in pixels of that image, pixel (0, 0) the centre of the top-left pixel;
// confidence in [0, 1], 1 when left out.
#pragma once

#include <string>
#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::cli {

// "a,b,c": exactly `count` finite numbers, or an error "<flag> = <text>: <rule>". (A
// list is one argument, so "-3,0,0" is never taken for an option.)
Result<std::vector<double>> ParseNumberList(const std::string& flag, const std::string& text,
                                            std::size_t count, const std::string& rule);

// "x,y,z,qx,qy,qz,qw" (metres, unit quaternion) as X_BC; errors name --X_BC.
Result<Pose> ParseMountingPose(const std::string& text);

// Errors name the file and the entry.
Result<std::vector<Detection>> LoadDetectionsJson(const std::string& path, int camera_id);
// The same from text; errors start with `where` (a file, or a bag's topic and time).
Result<std::vector<Detection>> ParseDetectionsJson(const std::string& text,
                                                   const std::string& where, int camera_id);

}  // namespace vireloc::cli
