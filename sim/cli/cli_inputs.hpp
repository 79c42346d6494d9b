// Inputs the robot-facing commands (map, relocalize) share: a camera mounting given on
// the command line. (A detector's output as JSON: vireloc/detections_json.hpp.)
#pragma once

#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::cli {

// "a,b,c": exactly `count` finite numbers, or an error "<flag> = <text>: <rule>". (A
// list is one argument, so "-3,0,0" is never taken for an option.)
Result<std::vector<double>> ParseNumberList(const std::string& flag, const std::string& text,
                                            std::size_t count, const std::string& rule);

// "x,y,z,qx,qy,qz,qw" (metres, unit quaternion) as X_BC; errors name --X_BC.
Result<Pose> ParseMountingPose(const std::string& text);

}  // namespace vireloc::cli
