// vireloc_node: `rosrun`-free, started as `vireloc_node _map:=MAP _camera_topics:=...`
// or from ros/launch/vireloc.launch. A bad parameter or map ends it with exit 2 and the
// reason on stderr.
#include <ros/ros.h>

#include <cstdio>

#include "ros/node/relocalization_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "vireloc_node");
  ros::NodeHandle node, private_node("~");
  auto parameters = vireloc::ros1::ReadNodeParameters(private_node);
  if (!parameters.ok()) {
    std::fprintf(stderr, "vireloc_node: %s\n", parameters.message().c_str());
    return 2;
  }
  auto relocalization = vireloc::ros1::RelocalizationNode::Create(node, private_node, *parameters);
  if (!relocalization.ok()) {
    std::fprintf(stderr, "vireloc_node: %s\n", relocalization.message().c_str());
    return 2;
  }
  ROS_INFO("vireloc_node: map %s, %zu cameras, relocalizing on %s and ~relocalize",
           parameters->map_path.c_str(), parameters->camera_topics.size(),
           parameters->lost_topic.c_str());
  ros::spin();
  return 0;
}
