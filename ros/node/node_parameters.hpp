// vireloc_node's parameters (private namespace, `rosparam` or `_name:=value`), read and
// checked once at start; a bad one stops the node with a message naming it.
//
//   ~map                 the visual map file (required)
//   ~vocabulary          the ORB vocabulary (default: the installed one)
//   ~camera_topics       comma-separated sensor_msgs/Image topics, one per camera (required)
//   ~camera_info_topics  their CameraInfo topics (default: each image topic's camera_info)
//   ~detections_topics   their detections, std_msgs/String with the JSON of
//                        vireloc/detections_json.hpp, one per image right after it
//                        (default: none, points only)
//   ~base_frame          the robot base (default base_link); the cameras' mountings are
//                        looked up from it in tf
//   ~map_frame           the frame of /initialpose (default map)
//   ~lost_topic          a message of any type here means "the robot is lost":
//                        relocalize with the next images (default /vireloc/lost)
//   ~top_k               guesses kept (default 5)
//   ~upright_objects     objects stand upright on the floor, as the map was built (false)
//   ~max_image_dt        seconds an image may lie from the moment of a request (0.1)
//   ~lost_timeout        seconds to wait for images after a lost message (2)
//   ~min_credibility     /initialpose only when the best guess's credibility is at least
//                        this (0: always); the guesses are published in any case
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc::ros1 {

struct NodeParameters {
  std::string map_path, vocabulary_path;
  std::vector<std::string> camera_topics, camera_info_topics, detections_topics;
  std::string base_frame = "base_link";
  std::string map_frame = "map";
  std::string lost_topic = "/vireloc/lost";
  int top_k = 5;
  bool upright_objects = false;
  double max_image_dt_s = 0.1;
  double lost_timeout_s = 2.0;
  double min_credibility = 0.0;
};

// Errors name the parameter, e.g. "~top_k = 0: must be in [1, 100]".
Result<NodeParameters> ReadNodeParameters(const ros::NodeHandle& private_node);

}  // namespace vireloc::ros1
