// `vireloc map --images DIR --poses POSES.tum --camera CAM.yaml [--vocab FILE] --out MAP`:
// builds a visual map from recorded frames. Images are named by their timestamp in
// seconds (e.g. 1718.250000.png); each takes the pose with the nearest timestamp
// (within --max-dt seconds). Without --X_BC the TUM poses are the camera's X_WC;
// with it they are the robot's X_WB. --append grows an existing map.
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "sim/cli/commands.hpp"
#include "sim/rig/camera_calibration.hpp"
#include "sim/scenario/tum_trajectory.hpp"
#include "vireloc/file_io.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::cli {
namespace {

void PrintMapUsage() {
  std::fprintf(stderr,
               "usage: vireloc map --images DIR --poses POSES.tum --camera CAM.yaml --out MAP\n"
               "  [--vocab FILE]           vocabulary (default: the build's default vocabulary)\n"
               "  [--X_BC x,y,z,qx,qy,qz,qw]  camera mounting; then the poses are X_WB\n"
               "  [--camera-id N]          id recorded in the keyframes (default 0)\n"
               "  [--max-dt S]             image-to-pose time tolerance (default 0.02 s)\n"
               "  [--append]               add to the map in --out instead of starting anew\n");
}

int Bad(const std::string& message) {
  std::fprintf(stderr, "vireloc map: %s\n", message.c_str());
  PrintMapUsage();
  return 2;
}

bool ParseDoubles(const std::string& text, std::vector<double>* out) {
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v)) return false;
    out->push_back(v);
  }
  return true;
}

struct TimedImage {
  double time_s;
  std::string path;
};

Result<std::vector<TimedImage>> ListTimedImages(const std::string& folder) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return Status::Error(folder + ": --images must be a folder");
  }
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
    images.push_back({t, entry.path().string()});
  }
  std::sort(images.begin(), images.end(),
            [](const TimedImage& a, const TimedImage& b) { return a.time_s < b.time_s; });
  if (images.empty()) return Status::Error(folder + ": no .png/.jpg images");
  return images;
}

}  // namespace

Result<std::shared_ptr<const Vocabulary>> LoadCliVocabulary(const std::string& path) {
  auto file = path.empty() ? DefaultVocabularyFile() : path;
  if (!file.ok()) return file.status();
  auto vocabulary = Vocabulary::Load(*file);
  if (!vocabulary.ok()) return vocabulary.status();
  return std::make_shared<const Vocabulary>(std::move(vocabulary).value());
}

int RunMapCommand(const Args& args) {
  std::string images_dir, poses_path, camera_path, vocab_path, out_path;
  std::vector<double> X_BC_values;
  double max_dt_s = 0.02;
  int camera_id = 0;
  bool append = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      PrintMapUsage();
      return 0;
    }
    if (a == "--append") {
      append = true;
      continue;
    }
    if (i + 1 >= args.size()) return Bad(a + " needs a value");
    const std::string& value = args[++i];
    if (a == "--images") images_dir = value;
    else if (a == "--poses") poses_path = value;
    else if (a == "--camera") camera_path = value;
    else if (a == "--vocab") vocab_path = value;
    else if (a == "--out") out_path = value;
    else if (a == "--X_BC") {
      if (!ParseDoubles(value, &X_BC_values) || X_BC_values.size() != 7) {
        return Bad("--X_BC = " + value + ": must be x,y,z,qx,qy,qz,qw");
      }
    } else if (a == "--camera-id") {
      char* end = nullptr;
      const long id = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || id < 0 || id > 65535) return Bad("--camera-id = " + value + ": must be an integer in [0, 65535]");
      camera_id = static_cast<int>(id);
    }
    else if (a == "--max-dt") {
      std::vector<double> v;
      if (!ParseDoubles(value, &v) || v.size() != 1 || v[0] < 0) return Bad("--max-dt = " + value + ": must be a number >= 0");
      max_dt_s = v[0];
    } else return Bad("unknown option " + a);
  }
  if (images_dir.empty() || poses_path.empty() || camera_path.empty() || out_path.empty()) {
    return Bad("--images, --poses, --camera and --out are required");
  }
  auto camera = sim::LoadCameraCalibration(camera_path);
  if (!camera.ok()) return Bad(camera.message());
  auto poses_text = ReadWholeFile(poses_path);
  if (!poses_text.ok()) return Bad(poses_text.message());
  auto poses = sim::ParseTum(std::string(poses_text->begin(), poses_text->end()), poses_path);
  if (!poses.ok()) return Bad(poses.message());
  if (poses->empty()) return Bad(poses_path + ": no poses");
  auto images = ListTimedImages(images_dir);
  if (!images.ok()) return Bad(images.message());
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());

  Pose X_BC = Pose::Identity();
  if (!X_BC_values.empty()) {
    const Eigen::Quaterniond q(X_BC_values[6], X_BC_values[3], X_BC_values[4], X_BC_values[5]);
    if (std::abs(q.norm() - 1.0) > 1e-3) return Bad("--X_BC: quaternion must have unit norm");
    X_BC.linear() = q.normalized().toRotationMatrix();
    X_BC.translation() = Eigen::Vector3d(X_BC_values[0], X_BC_values[1], X_BC_values[2]);
  }
  auto map = append ? VisualMap::Load(out_path, *vocabulary) : VisualMap::Create(*vocabulary);
  if (!map.ok()) return Bad(map.message());

  int added = 0, too_close = 0, too_few = 0, unposed = 0;
  for (const TimedImage& image : *images) {
    auto nearest = std::min_element(poses->begin(), poses->end(), [&](const auto& a, const auto& b) {
      return std::abs(a.time_s - image.time_s) < std::abs(b.time_s - image.time_s);
    });
    if (std::abs(nearest->time_s - image.time_s) > max_dt_s) {
      ++unposed;
      continue;
    }
    const cv::Mat gray = cv::imread(image.path, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) return Bad(image.path + ": cannot read image");
    if (gray.cols != camera->width_px || gray.rows != camera->height_px) {
      return Bad(image.path + ": size " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                 " differs from " + camera_path + " image_width x image_height " +
                 std::to_string(camera->width_px) + "x" + std::to_string(camera->height_px));
    }
    CameraFrame frame;
    frame.image = {gray.cols, gray.rows, gray.step[0], PixelFormat::kGray8, gray.data};
    frame.timestamp_s = image.time_s;
    frame.camera_id = camera_id;
    // Without a mounting the poses are the camera's own: X_WB := X_WC, X_BC = I.
    frame.X_WB = nearest->X_WB;
    frame.X_BC = X_BC;
    auto result = map->AddFrame(frame);
    if (!result.ok()) return Bad(image.path + ": " + result.message());
    switch (result->decision) {
      case FrameDecision::kKeyframeAdded: ++added; break;
      case FrameDecision::kSkippedTooClose: ++too_close; break;
      case FrameDecision::kSkippedTooFewFeatures: ++too_few; break;
    }
  }
  if (Status s = map->Save(out_path); !s.ok()) {
    std::fprintf(stderr, "vireloc map: %s\n", s.message().c_str());
    return 2;
  }
  nlohmann::json summary = {{"out", out_path},
                            {"images", images->size()},
                            {"keyframes_added", added},
                            {"keyframes_total", map->keyframe_count()},
                            {"skipped_too_close", too_close},
                            {"skipped_too_few_features", too_few},
                            {"skipped_no_pose", unposed}};
  std::printf("%s\n", summary.dump().c_str());
  return 0;
}

}  // namespace vireloc::cli
