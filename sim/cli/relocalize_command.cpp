// `vireloc relocalize --map MAP [--camera CAM.yaml] --image IMG [--detections D.json]
//   [--X_BC x,y,z,qx,qy,qz,qw] [--camera ...] [--top K] [--vocab FILE]`: prints exactly
// what vireloc::Relocalizer returns for one query (vireloc::ToJson): the merged
// guesses and each pipeline's. Each --camera starts another camera of the query; the
// --image, --detections and --X_BC after it belong to it. Exit 0 when a guess was
// found, 1 when none qualified (the JSON says why), 2 on bad input.
// The detections file is cli_inputs.hpp's.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/cli/cli_inputs.hpp"
#include "sim/cli/commands.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/sensor_files.hpp"

namespace vireloc::cli {
namespace {

constexpr const char* kUsage =
    "usage: vireloc relocalize --map MAP [--camera CAM.yaml] --image IMG [--detections D.json]\n"
    "         [--X_BC x,y,z,qx,qy,qz,qw] [--camera CAM2.yaml --image IMG2 ...] [--top K] [--vocab FILE]\n"
    "  --camera      ROS camera_info YAML; starts another camera of the query (id = its order)\n"
    "  --image       that camera's image (PNG/JPEG)\n"
    "  --detections  that image's detections, JSON [{\"label\", \"box\": [x0,y0,x1,y1], \"confidence\"}]\n"
    "  --X_BC        that camera's mounting on the robot base; without it the camera is the base\n"
    "                (X_BC = identity, as in `vireloc map` without --X_BC): the guesses are camera\n"
    "                poses X_WC, and the camera counts as upward (its z axis), heading_known false\n"
    "  --top K       guesses in the merged list (default 5)\n"
    "  --vocab FILE  the vocabulary the map was built with (default: the installed one)\n";

int Bad(const std::string& message) {
  std::fprintf(stderr, "vireloc relocalize: %s\n%s", message.c_str(), kUsage);
  return 2;
}

struct CameraArgs {
  std::string camera_file, image_file, detections_file;
  Pose X_BC = Pose::Identity();
};

}  // namespace

int RunRelocalizeCommand(const Args& args) {
  if (WantsHelp(args)) {
    std::printf("%s", kUsage);
    return 0;
  }
  std::string map_path, vocab_path;
  std::vector<CameraArgs> cameras;
  int top_k = 5;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (i + 1 >= args.size()) return Bad(a + " needs a value");
    const std::string& value = args[++i];
    if (a == "--camera") {
      cameras.push_back({value, "", "", Pose::Identity()});
      continue;
    }
    if ((a == "--image" || a == "--detections" || a == "--X_BC") && cameras.empty()) cameras.emplace_back();
    if (a == "--map") map_path = value;
    else if (a == "--vocab") vocab_path = value;
    else if (a == "--image") cameras.back().image_file = value;
    else if (a == "--detections") cameras.back().detections_file = value;
    else if (a == "--X_BC") {
      auto pose = ParseMountingPose(value);
      if (!pose.ok()) return Bad(pose.message());
      cameras.back().X_BC = *pose;
    } else if (a == "--top") {
      char* end = nullptr;
      const long parsed = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || parsed < 1 || parsed > 1000) return Bad("--top = " + value + ": must be an integer in [1, 1000]");
      top_k = static_cast<int>(parsed);
    } else return Bad("unknown option " + a);
  }
  if (map_path.empty() || cameras.empty()) return Bad("--map and at least one --image are required");
  bool any_detections = false;
  std::vector<Image> images(cameras.size());
  RelocalizationQuery query;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    const CameraArgs& camera = cameras[c];
    if (camera.image_file.empty()) return Bad("camera " + std::to_string(c) + ": no --image");
    CameraImage view;
    if (!camera.camera_file.empty()) {
      auto info = LoadCameraInfoFile(camera.camera_file, static_cast<int>(c));
      if (!info.ok()) return Bad(info.message());
      view.camera = *info;
    }
    view.camera.camera_id = static_cast<int>(c);
    view.camera.X_BC = camera.X_BC;
    auto image = LoadGrayImageFile(camera.image_file);
    if (!image.ok()) return Bad(image.message());
    images[c] = std::move(*image);
    view.image = images[c].view();
    if (!camera.detections_file.empty()) {
      if (camera.camera_file.empty()) return Bad(camera.detections_file + ": detections need the camera's --camera intrinsics");
      auto detections = LoadDetectionsJson(camera.detections_file, static_cast<int>(c));
      if (!detections.ok()) return Bad(detections.message());
      view.detections = std::move(*detections);
      any_detections = true;
    }
    query.cameras.push_back(std::move(view));
  }
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());
  RelocalizerOptions options;
  options.top_k = top_k;
  options.points.top_k = top_k;
  options.use_objects = any_detections;  // without a detector, points alone
  auto relocalizer = Relocalizer::Load(options, map_path, *vocabulary);
  if (!relocalizer.ok()) return Bad(relocalizer.message());
  auto result = relocalizer->Relocalize(query);
  if (!result.ok()) return Bad(result.message());
  std::printf("%s\n", ToJson(*result).c_str());
  return result->status == RelocalizationStatus::kFound ? 0 : 1;
}

}  // namespace vireloc::cli
