// `vireloc map --bag FILE.bag --camera-topic /cam/image_raw[,/cam2/image_raw]
//   [--camera-info-topic T[,T2]] [--detections-topic T[,T2]]
//   [--pose-source tf:map>base_link | --pose-topic /odom] [--max-pose-gap S]
//   [--upright-objects] [--grid MAP.yaml] --out MAP [--vocab FILE] [--append]`: builds a visual map
//   from a mapping robot's
// ROS 1 bag with vireloc::Mapper (ros/bag/bag_reader.hpp): each camera's images
// with their CameraInfo and the mounting from tf, the SLAM pose at each image's time.
// Lists are comma-separated, one entry per camera in --camera-topic's order (an empty
// entry: the default). --grid gives the robot's 2D LiDAR map (map_server YAML) for the
// objects' wall prior, as a mapping robot has it. Exit 0, or 2 with a message naming the bag,
// topic, frame or time.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/cli/bag_inputs.hpp"
#include "sim/cli/bag_options.hpp"
#include "sim/cli/cli_app.hpp"
#include "sim/cli/commands.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/mapper.hpp"
#ifdef VIRELOC_WITH_ROS
#include "ros/bag/bag_reader.hpp"
#endif

namespace vireloc::cli {
namespace {

#ifdef VIRELOC_WITH_ROS
// "tf:PARENT>CHILD" into the options' frames.
Status ParsePoseSource(const std::string& text, ros1::BagMappingOptions* options) {
  const std::string prefix = "tf:";
  const std::size_t arrow = text.find('>');
  if (text.rfind(prefix, 0) != 0 || arrow == std::string::npos || arrow == prefix.size() ||
      arrow + 1 == text.size()) {
    return Status::Error("--pose-source = " + text +
                         ": must be tf:PARENT>CHILD, e.g. tf:map>base_link");
  }
  options->map_frame = text.substr(prefix.size(), arrow - prefix.size());
  options->base_frame = text.substr(arrow + 1);
  return Status::Ok();
}

#endif

}  // namespace

int RunMapBagCommand(const Args& args) {
  std::string bag_path, pose_source, pose_topic;
  BagTopicArgs topic_args;
  std::string out_path, vocab_path, grid_path;
  double max_pose_gap_s = 0.5;
  bool append = false, upright = false;
  CLI::App app("Build a visual map from a mapping robot's ROS 1 bag with vireloc::Mapper.",
               "vireloc map --bag");
  app.option_defaults()->always_capture_default();
  app.add_option("--bag", bag_path, "the ROS 1 bag")->required();
  AddBagTopicOptions(app, &topic_args);
  app.add_option("--pose-source", pose_source,
                 "tf:PARENT>CHILD: the SLAM pose from tf (default tf:map>base_link)");
  app.add_option("--pose-topic", pose_topic,
                 "the SLAM pose from a nav_msgs/Odometry or geometry_msgs/PoseStamped topic")
      ->excludes("--pose-source");
  app.add_option("--max-pose-gap", max_pose_gap_s,
                 "seconds between pose samples around an image, at most")
      ->check(NumberAbove(0, false));
  app.add_flag("--upright-objects", upright,
               "objects stand upright on the floor: yaw-only ellipsoids on it, aligned with the "
               "--grid's walls (what the scenarios assume)");
  app.add_option("--grid", grid_path,
                 "the robot's 2D LiDAR map (map_server YAML), for the objects' wall prior");
  app.add_option("--out", out_path, "the map file to write")->required();
  app.add_option("--vocab", vocab_path, "the vocabulary (default: the installed one)");
  app.add_flag("--append", append, "grow the map in --out instead of starting anew");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
#ifndef VIRELOC_WITH_ROS
  return BadInput(app, std::string("--bag: ") + kBuiltWithoutRos);
#else
  const auto Bad = [&app](const std::string& message) { return BadInput(app, message); };
  ros1::BagMappingOptions options;
  options.pose_topic = pose_topic;
  options.max_pose_gap_s = max_pose_gap_s;
  if (!pose_source.empty()) {
    if (Status s = ParsePoseSource(pose_source, &options); !s.ok()) return Bad(s.message());
  }
  auto topics = ParseBagCameraTopics(topic_args.images, topic_args.infos, topic_args.detections);
  if (!topics.ok()) return Bad(topics.message());
  options.cameras = *topics;
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());
  MapperOptions mapper_options;
  mapper_options.map_objects = AnyDetections(*topics);
  mapper_options.objects.upright_objects = mapper_options.objects.objects_on_floor = upright;
  auto mapper = append ? Mapper::Open(out_path, mapper_options, *vocabulary)
                       : Mapper::Create(mapper_options, *vocabulary);
  if (!mapper.ok()) return Bad(mapper.message());
  if (!grid_path.empty()) {
    auto grid = LoadGridMap(grid_path);
    if (!grid.ok()) return Bad(grid.message());
    if (Status walls = mapper->SetWallGrid(*grid); !walls.ok()) return Bad(walls.message());
  }

  std::vector<CameraInfo> cameras;
  const auto TakeCameras = [&](const std::vector<ros1::BagCamera>& described) {
    cameras = SdkCameras(described, *topics);
    return Status::Ok();
  };
  const auto AddFrame = [&](const ros1::BagFrame& bag_frame) -> Status {
    auto views = SdkImages(bag_frame, cameras, *topics);
    if (!views.ok()) return Status::Error(bag_path + ": " + views.message());
    MappingFrame frame;
    frame.timestamp_s = bag_frame.time_s;
    frame.X_WB = bag_frame.X_WB;
    frame.cameras = std::move(*views);
    auto added = mapper->AddFrame(frame);
    if (!added.ok()) {
      return Status::Error(bag_path + ": frame at " + std::to_string(bag_frame.time_s) +
                           " s: " + added.message());
    }
    return Status::Ok();
  };
  auto read = ros1::ReadMappingBag(bag_path, options, TakeCameras, AddFrame);
  if (!read.ok()) return Bad(read.message());
  if (read->frames == 0) {
    return Bad(bag_path + ": no image lies within the pose source's time span (" +
               std::to_string(read->first_pose_s) + " .. " + std::to_string(read->last_pose_s) +
               " s): no map written");
  }
  if (Status saved = mapper->Save(out_path); !saved.ok()) return Bad(saved.message());
  const MapperSummary summary = mapper->Summary();
  const nlohmann::json out = {{"out", out_path},
                              {"images", read->images},
                              {"frames", read->frames},
                              {"keyframes_added", summary.keyframes_added},
                              {"keyframes_total", summary.keyframes},
                              {"skipped_too_close", summary.skipped_too_close},
                              {"skipped_too_few_features", summary.skipped_too_few_features},
                              {"skipped_no_pose", read->images_without_pose},
                              {"objects", summary.objects},
                              {"notes", summary.notes}};
  std::printf("%s\n", out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  return 0;
#endif
}

}  // namespace vireloc::cli
