#include "ros/node/node_parameters.hpp"

#include <cmath>

#include "ros/bag/bag_reader.hpp"

namespace vireloc::ros1 {
namespace {

Status CheckList(const std::string& name, const std::vector<std::string>& list,
                 std::size_t cameras) {
  if (list.empty() || list.size() == cameras) return Status::Ok();
  return Status::Error("~" + name + ": " + std::to_string(list.size()) + " topics for " +
                       std::to_string(cameras) + " cameras");
}

Status CheckSeconds(const std::string& name, double value, bool zero_allowed) {
  if (std::isfinite(value) && (value > 0 || (zero_allowed && value == 0))) return Status::Ok();
  return Status::Error("~" + name + " = " + std::to_string(value) +
                       ": must be a number of seconds " + (zero_allowed ? ">= 0" : "> 0"));
}

}  // namespace

Result<NodeParameters> ReadNodeParameters(const ros::NodeHandle& node) {
  NodeParameters p;
  std::string cameras, infos, detections;
  if (!node.getParam("map", p.map_path) || p.map_path.empty())
    return Status::Error("~map: the visual map file must be given");
  if (!node.getParam("camera_topics", cameras) || cameras.empty())
    return Status::Error("~camera_topics: at least one image topic must be given");
  node.getParam("vocabulary", p.vocabulary_path);
  node.getParam("camera_info_topics", infos);
  node.getParam("detections_topics", detections);
  node.getParam("base_frame", p.base_frame);
  node.getParam("map_frame", p.map_frame);
  node.getParam("lost_topic", p.lost_topic);
  node.getParam("top_k", p.top_k);
  node.getParam("upright_objects", p.upright_objects);
  node.getParam("max_image_dt", p.max_image_dt_s);
  node.getParam("lost_timeout", p.lost_timeout_s);
  node.getParam("min_credibility", p.min_credibility);
  p.camera_topics = SplitTopicList(cameras);
  p.camera_info_topics = SplitTopicList(infos);
  p.detections_topics = SplitTopicList(detections);
  for (const std::string& topic : p.camera_topics) {
    if (topic.empty()) return Status::Error("~camera_topics = " + cameras + ": an empty topic");
  }
  if (Status s = CheckList("camera_info_topics", p.camera_info_topics, p.camera_topics.size());
      !s.ok())
    return s;
  if (Status s = CheckList("detections_topics", p.detections_topics, p.camera_topics.size());
      !s.ok())
    return s;
  if (p.top_k < 1 || p.top_k > 100)
    return Status::Error("~top_k = " + std::to_string(p.top_k) + ": must be in [1, 100]");
  if (Status s = CheckSeconds("max_image_dt", p.max_image_dt_s, true); !s.ok()) return s;
  if (Status s = CheckSeconds("lost_timeout", p.lost_timeout_s, false); !s.ok()) return s;
  if (!(p.min_credibility >= 0 && p.min_credibility <= 1)) {
    return Status::Error("~min_credibility = " + std::to_string(p.min_credibility) +
                         ": must be in [0, 1]");
  }
  if (p.base_frame.empty() || p.map_frame.empty() || p.lost_topic.empty())
    return Status::Error("~base_frame, ~map_frame, ~lost_topic: must not be empty");
  return p;
}

}  // namespace vireloc::ros1
