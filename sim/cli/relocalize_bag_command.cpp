// `vireloc relocalize --bag FILE.bag --map MAP --camera-topic T[,T2]
//   [--camera-info-topic T[,T2]] [--detections-topic T[,T2]] [--at-topic /vireloc/lost]
//   [--max-image-dt S] [--upright-objects] [--top K] [--vocab FILE]`: relocalizes at
// every message of the --at-topic (the moments the robot asked where it is; a bag from
// `vireloc run --record-bag` has one per attempt on /vireloc/lost) with each camera's
// nearest image (ros/bag/bag_reader.hpp), and prints one JSON line per moment:
//   {"time_s": T, "index": I, "result": <what `vireloc relocalize` prints>}
// Exit 0 when every moment got a guess, 1 when some did not, 2 on bad input.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/cli/bag_options.hpp"
#include "sim/cli/cli_app.hpp"
#include "sim/cli/commands.hpp"
#include "vireloc/relocalizer.hpp"
#ifdef VIRELOC_WITH_ROS
#include "sim/cli/bag_inputs.hpp"
#endif

namespace vireloc::cli {

int RunRelocalizeBagCommand(const Args& args) {
  std::string bag_path, map_path, vocab_path;
  BagTopicArgs topic_args;
  std::string at_topic = "/vireloc/lost";
  double max_image_dt_s = 0.1;
  bool upright = false;
  int top_k = 5;
  CLI::App app("Relocalize at the moments a bag marks, against a visual map (JSON lines).",
               "vireloc relocalize --bag");
  app.option_defaults()->always_capture_default();
  app.add_option("--bag", bag_path, "the ROS 1 bag")->required();
  app.add_option("--map", map_path, "the visual map")->required();
  AddBagTopicOptions(app, &topic_args);
  app.add_option("--at-topic", at_topic, "relocalize at each message of this topic");
  app.add_option("--max-image-dt", max_image_dt_s,
                 "each camera's image at most this many seconds from the moment")
      ->check(NumberAbove(0, true));
  app.add_flag("--upright-objects", upright,
               "objects stand upright on the floor (as `map --bag --upright-objects`)");
  app.add_option("--top", top_k, "guesses in the merged list")->check(CLI::Range(1, 1000));
  app.add_option("--vocab", vocab_path, "the vocabulary (default: the installed one)");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
#ifndef VIRELOC_WITH_ROS
  return BadInput(app, std::string("--bag: ") + kBuiltWithoutRos);
#else
  const auto Bad = [&app](const std::string& message) { return BadInput(app, message); };
  auto topics = ParseBagCameraTopics(topic_args.images, topic_args.infos, topic_args.detections);
  if (!topics.ok()) return Bad(topics.message());
  ros1::BagQueryOptions options;
  options.cameras = *topics;
  options.trigger_topic = at_topic;
  options.max_image_dt_s = max_image_dt_s;
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());
  RelocalizerOptions relocalizer_options;
  relocalizer_options.top_k = relocalizer_options.points.top_k = top_k;
  relocalizer_options.use_objects = AnyDetections(*topics);
  relocalizer_options.objects.objects_on_floor = relocalizer_options.objects.planar_base = upright;
  auto relocalizer = Relocalizer::Load(relocalizer_options, map_path, *vocabulary);
  if (!relocalizer.ok()) return Bad(relocalizer.message());

  std::vector<CameraInfo> cameras;
  int index = 0, found = 0;
  const auto TakeCameras = [&](const std::vector<ros1::BagCamera>& described) {
    cameras = SdkCameras(described, *topics);
    return Status::Ok();
  };
  const auto Relocalize = [&](const ros1::BagFrame& moment) -> Status {
    auto views = SdkImages(moment, cameras, *topics);
    if (!views.ok()) return Status::Error(bag_path + ": " + views.message());
    RelocalizationQuery query;
    query.timestamp_s = moment.time_s;
    query.cameras = std::move(*views);
    auto result = relocalizer->Relocalize(query);
    if (!result.ok()) {
      return Status::Error(bag_path + ": at " + std::to_string(moment.time_s) +
                           " s: " + result.message());
    }
    found += result->status == RelocalizationStatus::kFound;
    const nlohmann::json line = {{"time_s", moment.time_s},
                                 {"index", index++},
                                 {"result", nlohmann::json::parse(ToJson(*result))}};
    std::printf("%s\n",
                line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return Status::Ok();
  };
  auto read = ros1::ReadQueryBag(bag_path, options, TakeCameras, Relocalize);
  if (!read.ok()) return Bad(read.message());
  if (read->triggers_without_images > 0) {
    std::fprintf(stderr, "%d moments on %s had no image of every camera within %g s\n",
                 read->triggers_without_images, at_topic.c_str(), max_image_dt_s);
  }
  if (read->frames == 0) return Bad(bag_path + ": no moment on " + at_topic + " to relocalize at");
  return found == read->frames ? 0 : 1;
#endif
}

}  // namespace vireloc::cli
