// `vireloc map --poses POSES.tum --out MAP --camera CAM.yaml --images DIR [--detections DIR]
//   [--X_BC x,y,z,qx,qy,qz,qw] [--camera CAM2.yaml --images DIR2 ...] [--vocab FILE]
//   [--max-dt S] [--append]`: builds a visual map from recorded frames with the SDK's
// vireloc::Mapper, as a robot would while its SLAM maps. Each --camera starts another
// camera; the --images, --detections, --X_BC and --camera-id after it belong to it.
// Images are named by their timestamp in seconds (e.g. 1718.250000.png); each takes the
// TUM pose with the nearest timestamp (within --max-dt seconds). With --X_BC the poses
// are the robot base's X_WB; a single camera without it takes them as its own X_WC.
// Detections (optional, a detector's output per image) are DIR/<image stem>.json in the
// layout of vireloc/detections_json.hpp; with them the map also gets object landmarks. --append
// grows the map in --out (Mapper::Open). `vireloc map --bag ...` reads a ROS bag instead
// (map_bag_command.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/cli/cli_app.hpp"
#include "sim/cli/cli_inputs.hpp"
#include "sim/scenario/report/tum_trajectory.hpp"
#include "vireloc/detections_json.hpp"
#include "vireloc/file_io.hpp"
#include "vireloc/mapper.hpp"
#include "vireloc/sensor_files.hpp"

namespace vireloc::cli {
namespace {

struct CameraArgs {
  std::string camera_file, images_dir, detections_dir;
  std::optional<Pose> X_BC;
  int camera_id = -1;
};

struct TimedImage {
  double time_s;
  std::string path;
  int camera;  // index into the cameras
};

Result<std::vector<TimedImage>> ListTimedImages(const std::string& folder, int camera) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    return Status::Error(folder + ": --images must be a folder");
  std::vector<TimedImage> images;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") continue;
    const std::string stem = entry.path().stem().string();
    char* end = nullptr;
    const double t = std::strtod(stem.c_str(), &end);
    if (stem.empty() || end != stem.c_str() + stem.size() || !std::isfinite(t)) {
      return Status::Error(entry.path().string() +
                           ": image file name must be its timestamp in seconds (e.g. 12.5.png)");
    }
    images.push_back({t, entry.path().string(), camera});
  }
  if (images.empty()) return Status::Error(folder + ": no .png/.jpg images");
  return images;
}

// The cameras from their option groups (each --camera starts one).
Result<std::vector<CameraArgs>> CamerasFrom(const CLI::App& app) {
  auto groups = GroupByCamera(
      app, "--camera", {"--camera", "--images", "--detections", "--X_BC", "--camera-id"}, false);
  if (!groups.ok()) return groups.status();
  std::vector<CameraArgs> cameras;
  for (CameraGroup& group : *groups) {
    CameraArgs camera{group.values["--camera"], group.values["--images"],
                      group.values["--detections"], std::nullopt, -1};
    if (camera.images_dir.empty())
      return Status::Error("--camera " + camera.camera_file + ": no --images");
    if (!group.values["--X_BC"].empty()) {
      auto pose = ParseMountingPose(group.values["--X_BC"]);
      if (!pose.ok()) return pose.status();
      camera.X_BC = *pose;
    }
    if (const std::string& id = group.values["--camera-id"]; !id.empty()) {
      char* end = nullptr;
      const long parsed = std::strtol(id.c_str(), &end, 10);
      if (*end != '\0' || parsed < 0 || parsed > 65535) {
        return Status::Error("--camera-id = " + id + ": must be an integer in [0, 65535]");
      }
      camera.camera_id = static_cast<int>(parsed);
    }
    if (groups->size() > 1 && !camera.X_BC)
      return Status::Error("with several cameras each needs its --X_BC");
    cameras.push_back(camera);
  }
  return cameras;
}

}  // namespace

Result<std::shared_ptr<const Vocabulary>> LoadCliVocabulary(const std::string& path) {
  auto file = path.empty() ? DefaultVocabularyFile() : path;
  if (!file.ok()) return file.status();
  auto vocabulary = Vocabulary::Load(*file);
  if (!vocabulary.ok()) return vocabulary.status();
  return std::make_shared<const Vocabulary>(std::move(vocabulary).value());
}

int RunMapBagCommand(const Args& args);  // map_bag_command.cpp

int RunMapCommand(const Args& args) {
  // From a ROS bag: another set of options (map_bag_command.cpp).
  if (HasOption(args, "--bag")) return RunMapBagCommand(args);
  std::string poses_path, vocab_path, out_path;
  std::vector<std::string> camera_files, image_dirs, detection_dirs, mountings, camera_ids;
  double max_dt_s = 0.02;
  bool append = false;
  CLI::App app("Build a visual map from timestamped images and TUM poses with vireloc::Mapper.",
               "vireloc map");
  app.option_defaults()->always_capture_default();
  app.add_option("--poses", poses_path,
                 "TUM poses (t x y z qx qy qz qw) of the base, or of a single camera")
      ->required();
  app.add_option("--out", out_path, "the map file to write")->required();
  app.add_option("--camera", camera_files, "ROS camera_info YAML; starts another camera")
      ->required()
      ->expected(1);
  app.add_option("--images", image_dirs,
                 "that camera's images, named by timestamp in seconds (12.5.png)")
      ->required()
      ->expected(1);
  app.add_option("--detections", detection_dirs,
                 "that camera's detections, DIR/<image stem>.json (see relocalize)")
      ->expected(1);
  app.add_option("--X_BC", mountings,
                 "that camera's mounting x,y,z,qx,qy,qz,qw; then the poses are the base's")
      ->expected(1);
  app.add_option("--camera-id", camera_ids,
                 "the id recorded in that camera's keyframes (default: its order)")
      ->expected(1);
  app.add_option("--vocab", vocab_path, "the vocabulary (default: the installed one)");
  app.add_option("--max-dt", max_dt_s, "image-to-pose time tolerance, seconds")
      ->check(NumberAbove(0, true));
  app.add_flag("--append", append, "grow the map in --out instead of starting anew");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  const auto Bad = [&app](const std::string& message) { return BadInput(app, message); };
  auto parsed_cameras = CamerasFrom(app);
  if (!parsed_cameras.ok()) return Bad(parsed_cameras.message());
  const std::vector<CameraArgs>& camera_args = *parsed_cameras;
  std::vector<CameraInfo> cameras;
  std::vector<TimedImage> images;
  bool any_detections = false;
  for (std::size_t c = 0; c < camera_args.size(); ++c) {
    const CameraArgs& given = camera_args[c];
    auto camera = LoadCameraInfoFile(given.camera_file,
                                     given.camera_id >= 0 ? given.camera_id : static_cast<int>(c));
    if (!camera.ok()) return Bad(camera.message());
    // Without a mounting the poses are the camera's own: X_WB := X_WC, X_BC = I.
    camera->X_BC = given.X_BC.value_or(Pose::Identity());
    cameras.push_back(*camera);
    auto listed = ListTimedImages(given.images_dir, static_cast<int>(c));
    if (!listed.ok()) return Bad(listed.message());
    images.insert(images.end(), listed->begin(), listed->end());
    any_detections |= !given.detections_dir.empty();
  }
  std::stable_sort(images.begin(), images.end(),
                   [](const TimedImage& a, const TimedImage& b) { return a.time_s < b.time_s; });
  auto poses_text = ReadWholeFile(poses_path);
  if (!poses_text.ok()) return Bad(poses_text.message());
  auto poses = sim::ParseTum(std::string(poses_text->begin(), poses_text->end()), poses_path);
  if (!poses.ok()) return Bad(poses.message());
  if (poses->empty()) return Bad(poses_path + ": no poses");
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());

  MapperOptions options;
  options.map_objects = any_detections;
  auto mapper =
      append ? Mapper::Open(out_path, options, *vocabulary) : Mapper::Create(options, *vocabulary);
  if (!mapper.ok()) return Bad(mapper.message());
  int unposed = 0;
  for (const TimedImage& image : images) {
    auto nearest = std::min_element(poses->begin(), poses->end(), [&](const auto& a, const auto& b) {
      return std::abs(a.time_s - image.time_s) < std::abs(b.time_s - image.time_s);
    });
    if (std::abs(nearest->time_s - image.time_s) > max_dt_s) {
      ++unposed;
      continue;
    }
    auto gray = LoadGrayImageFile(image.path);
    if (!gray.ok()) return Bad(gray.message());
    CameraImage view{cameras[image.camera], gray->view(), std::nullopt};
    const std::string& detections_dir = camera_args[image.camera].detections_dir;
    const std::filesystem::path detections_file =
        std::filesystem::path(detections_dir) /
        (std::filesystem::path(image.path).stem().string() + ".json");
    if (!detections_dir.empty() && std::filesystem::exists(detections_file)) {
      auto detections =
          LoadDetectionsFile(detections_file.string(), cameras[image.camera].camera_id);
      if (!detections.ok()) return Bad(detections.message());
      view.detections = std::move(*detections);
    }
    MappingFrame frame;
    frame.timestamp_s = image.time_s;
    frame.X_WB = nearest->X_WB;
    frame.cameras.push_back(view);
    auto added = mapper->AddFrame(frame);
    if (!added.ok()) return Bad(image.path + ": " + added.message());
  }
  if (Status saved = mapper->Save(out_path); !saved.ok()) return Bad(saved.message());
  const MapperSummary summary = mapper->Summary();
  const nlohmann::json out = {{"out", out_path},
                              {"images", images.size()},
                              {"keyframes_added", summary.keyframes_added},
                              {"keyframes_total", summary.keyframes},
                              {"skipped_too_close", summary.skipped_too_close},
                              {"skipped_too_few_features", summary.skipped_too_few_features},
                              {"skipped_no_pose", unposed},
                              {"objects", summary.objects},
                              {"notes", summary.notes}};
  std::printf("%s\n", out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  return 0;
}

}  // namespace vireloc::cli
