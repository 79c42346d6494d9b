// `vireloc relocalize --map MAP --image IMG [--camera CAM.yaml] [--top K] [--vocab FILE]`:
// prints the ranked pose guesses for one image as JSON. Exit 0 when a guess was
// found, 1 when none qualified (the JSON says why), 2 on bad input.
#include <nlohmann/json.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "sim/cli/commands.hpp"
#include "sim/rig/camera_calibration.hpp"
#include "vireloc/point_relocalizer.hpp"

namespace vireloc::cli {

namespace {

void PrintRelocalizeUsage() {
  std::fprintf(stderr,
               "usage: vireloc relocalize --map MAP --image IMG [--camera CAM.yaml] [--top K]\n"
               "  [--vocab FILE]   the vocabulary the map was built with (default: the build's)\n");
}

int Bad(const std::string& message) {
  std::fprintf(stderr, "vireloc relocalize: %s\n", message.c_str());
  PrintRelocalizeUsage();
  return 2;
}

}  // namespace

int RunRelocalizeCommand(const Args& args) {
  std::string map_path, image_path, camera_path, vocab_path;
  int top_k = 5;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      PrintRelocalizeUsage();
      return 0;
    }
    if (i + 1 >= args.size()) return Bad(a + " needs a value");
    const std::string& value = args[++i];
    if (a == "--map") map_path = value;
    else if (a == "--image") image_path = value;
    else if (a == "--camera") camera_path = value;
    else if (a == "--vocab") vocab_path = value;
    else if (a == "--top") {
      char* end = nullptr;
      top_k = static_cast<int>(std::strtol(value.c_str(), &end, 10));
      if (value.empty() || *end != '\0' || top_k < 1) return Bad("--top = " + value + ": must be an integer >= 1");
    } else return Bad("unknown option " + a);
  }
  if (map_path.empty() || image_path.empty()) return Bad("--map and --image are required");
  auto vocabulary = LoadCliVocabulary(vocab_path);
  if (!vocabulary.ok()) return Bad(vocabulary.message());
  auto map = VisualMap::Load(map_path, *vocabulary);
  if (!map.ok()) return Bad(map.message());
  std::error_code error;
  if (!std::filesystem::is_regular_file(image_path, error)) return Bad(image_path + ": no such image file");
  const cv::Mat gray = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) return Bad(image_path + ": cannot read image");
  if (!camera_path.empty()) {
    auto camera = sim::LoadCameraCalibration(camera_path);
    if (!camera.ok()) return Bad(camera.message());
    if (gray.cols != camera->width_px || gray.rows != camera->height_px) {
      return Bad(image_path + ": size " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                 " differs from " + camera_path + " image_width x image_height");
    }
  }
  PointRelocalizerOptions options;
  options.top_k = top_k;
  auto relocalizer = PointRelocalizer::Create(std::make_shared<const VisualMap>(std::move(map).value()), options);
  if (!relocalizer.ok()) return Bad(relocalizer.message());
  auto result = relocalizer->Relocalize({gray.cols, gray.rows, gray.step[0], PixelFormat::kGray8, gray.data});
  if (!result.ok()) return Bad(result.message());

  nlohmann::json out;
  out["status"] = ToString(result->status);
  out["reason"] = result->reason;
  out["query_features"] = result->query_features;
  out["candidates"] = nlohmann::json::array();
  for (const PointGuess& guess : result->guesses) {
    const Eigen::Quaterniond q(guess.X_WB.linear());
    const Eigen::Vector3d t = guess.X_WB.translation();
    out["candidates"].push_back({{"keyframe", guess.keyframe_id},
                                 {"timestamp", guess.timestamp_s},
                                 {"camera", guess.camera_id},
                                 {"pose", {{"x", t.x()}, {"y", t.y()}, {"z", t.z()}, {"qx", q.x()},
                                           {"qy", q.y()}, {"qz", q.z()}, {"qw", q.w()}}},
                                 {"matches", guess.matches},
                                 {"all_matches", guess.all_matches},
                                 {"score", guess.bow_score}});
  }
  std::printf("%s\n", out.dump().c_str());
  return result->status == PointRelocalizationStatus::kFound ? 0 : 1;
}

}  // namespace vireloc::cli
