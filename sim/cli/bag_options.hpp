// The options the ROS-bag commands (map --bag, relocalize --bag) share, declared in every
// build so --help reads the same; the work behind them needs the ROS adapter
// (bag_inputs.hpp). Without it the commands answer with kBuiltWithoutRos.
#pragma once

#include <string>

#include "sim/cli/cli_app.hpp"

namespace vireloc::cli {

// Comma-separated, one entry per camera (bag_inputs.hpp's ParseBagCameraTopics).
struct BagTopicArgs {
  std::string images, infos, detections;
};

inline void AddBagTopicOptions(CLI::App& app, BagTopicArgs* args) {
  app.add_option("--camera-topic", args->images,
                 "T[,T2]: each camera's sensor_msgs/Image or CompressedImage topic")
      ->required();
  app.add_option("--camera-info-topic", args->infos,
                 "T[,T2]: each camera's CameraInfo (default: the image topic's camera_info)");
  app.add_option("--detections-topic", args->detections,
                 "T[,T2]: each camera's detections, std_msgs/String with the JSON of "
                 "vireloc/detections_json.hpp at the image's stamp (default: none, points only)");
}

inline constexpr const char* kBuiltWithoutRos =
    "this vireloc was built without ROS (Debian's ROS 1 packages were not found when it was "
    "configured; ci/bootstrap.sh installs them)";

}  // namespace vireloc::cli
