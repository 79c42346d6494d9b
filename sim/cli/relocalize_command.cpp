// `vireloc relocalize --map MAP [--camera CAM.yaml] --image IMG [--detections D.json]
//   [--X_BC x,y,z,qx,qy,qz,qw] [--camera ...] [--top K] [--vocab FILE]`: prints exactly
// what vireloc::Relocalizer returns for one query (vireloc::ToJson): the merged
// guesses and each pipeline's. Each --camera starts another camera of the query; the
// --image, --detections and --X_BC after it belong to it. Exit 0 when a guess was
// found, 1 when none qualified (the JSON says why), 2 on bad input.
// The detections file: vireloc/detections_json.hpp. `vireloc relocalize --bag ...` relocalizes
// at the moments a ROS bag marks instead (relocalize_bag_command.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/cli/cli_app.hpp"
#include "sim/cli/cli_inputs.hpp"
#include "vireloc/detections_json.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/sensor_files.hpp"

namespace vireloc::cli {
namespace {

struct CameraArgs {
  std::string camera_file, image_file, detections_file;
  Pose X_BC = Pose::Identity();
};

}  // namespace

int RunRelocalizeBagCommand(const Args& args);  // relocalize_bag_command.cpp

int RunRelocalizeCommand(const Args& args) {
  // At the moments a ROS bag marks: another set of options (relocalize_bag_command.cpp).
  if (HasOption(args, "--bag")) return RunRelocalizeBagCommand(args);
  std::string map_path, vocab_path;
  std::vector<std::string> camera_files, image_files, detection_files, mountings;
  int top_k = 5;
  CLI::App app("Print what vireloc::Relocalizer returns for one query, as JSON.",
               "vireloc relocalize");
  app.option_defaults()->always_capture_default();
  app.add_option("--map", map_path, "the visual map")->required();
  app.add_option("--camera", camera_files,
                 "ROS camera_info YAML; starts another camera of the query")
      ->expected(1);
  app.add_option("--image", image_files, "that camera's image (PNG/JPEG)")->required()->expected(1);
  app.add_option(
         "--detections", detection_files,
         "that image's detections, JSON [{\"label\", \"box\": [x0,y0,x1,y1], \"confidence\"}]")
      ->expected(1);
  app.add_option(
         "--X_BC", mountings,
         "that camera's mounting x,y,z,qx,qy,qz,qw; without it the camera is the base (the guesses "
         "are camera poses X_WC, and the camera counts as upward, heading_known false)")
      ->expected(1);
  app.add_option("--top", top_k, "guesses in the merged list")->check(CLI::Range(1, 1000));
  app.add_option("--vocab", vocab_path,
                 "the vocabulary the map was built with (default: the installed one)");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  const auto Bad = [&app](const std::string& message) { return BadInput(app, message); };
  auto groups =
      GroupByCamera(app, "--camera", {"--camera", "--image", "--detections", "--X_BC"}, true);
  if (!groups.ok()) return Bad(groups.message());
  std::vector<CameraArgs> cameras;
  for (CameraGroup& group : *groups) {
    CameraArgs camera{group.values["--camera"], group.values["--image"],
                      group.values["--detections"], Pose::Identity()};
    if (!group.values["--X_BC"].empty()) {
      auto pose = ParseMountingPose(group.values["--X_BC"]);
      if (!pose.ok()) return Bad(pose.message());
      camera.X_BC = *pose;
    }
    cameras.push_back(camera);
  }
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
      if (camera.camera_file.empty())
        return Bad(camera.detections_file + ": detections need the camera's --camera intrinsics");
      auto detections = LoadDetectionsFile(camera.detections_file, static_cast<int>(c));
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
