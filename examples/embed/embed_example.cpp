// The smallest robot integration of vireloc: map from recorded, SLAM-posed images,
// save the map, load it as a rebooted robot would, and ask where one image was taken.
//
//   vireloc_embed_example --images DIR --poses POSES.tum --camera CAM.yaml
//       [--X_BC x,y,z,qx,qy,qz,qw] --query IMG [--map OUT.vmap]
//
// Images are named by their timestamp in seconds (12.5.png); each takes the TUM pose
// (t x y z qx qy qz qw) nearest in time, within 0.02 s. Without --X_BC the poses are the
// camera's own (X_WC); with it they are the robot base's (X_WB). Prints what the
// Relocalizer returns as JSON (vireloc::ToJson, as `vireloc relocalize` does).
// Exit 0 found, 1 not found, 2 bad input.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "vireloc/mapper.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/sensor_files.hpp"

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "vireloc_embed_example: %s\n", message.c_str());
  return 2;
}

// TUM lines "t x y z qx qy qz qw", by time.
std::map<double, vireloc::Pose> ReadTum(const std::string& path) {
  std::map<double, vireloc::Pose> poses;
  std::ifstream file(path);
  for (std::string line; std::getline(file, line);) {
    std::istringstream fields(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (line.empty() || line[0] == '#' || !(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw))
      continue;
    vireloc::Pose X = vireloc::Pose::Identity();
    X.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(x, y, z);
    poses.emplace(t, X);
  }
  return poses;
}

vireloc::Pose ParsePose(const std::string& text) {  // x,y,z,qx,qy,qz,qw
  double v[7] = {0, 0, 0, 0, 0, 0, 1};
  std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
              &v[6]);
  vireloc::Pose X = vireloc::Pose::Identity();
  X.linear() = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  for (const char* required : {"--images", "--poses", "--camera", "--query"}) {
    if (!args.count(required))
      return Fail(std::string("missing ") + required + " (see the header of embed_example.cpp)");
  }
  auto vocabulary = vireloc::LoadDefaultVocabulary();
  if (!vocabulary.ok()) return Fail(vocabulary.message());
  auto shared_vocabulary = std::make_shared<const vireloc::Vocabulary>(std::move(*vocabulary));
  auto camera = vireloc::LoadCameraInfoFile(args["--camera"]);
  if (!camera.ok()) return Fail(camera.message());
  const bool mounted = args.count("--X_BC") > 0;
  if (mounted) camera->X_BC = ParsePose(args["--X_BC"]);
  const std::map<double, vireloc::Pose> poses = ReadTum(args["--poses"]);
  if (poses.empty()) return Fail(args["--poses"] + ": no TUM poses");

  // 1. While the SLAM maps: one frame per image, with the SLAM pose at its time.
  vireloc::MapperOptions mapper_options;
  mapper_options.map_objects = false;  // no detector in this example
  auto mapper = vireloc::Mapper::Create(mapper_options, shared_vocabulary);
  if (!mapper.ok()) return Fail(mapper.message());
  // Frames in time order, as the robot took them.
  std::map<double, std::string> images;
  for (const auto& entry : std::filesystem::directory_iterator(args["--images"])) {
    char* end = nullptr;
    const std::string stem = entry.path().stem().string();
    const double t = std::strtod(stem.c_str(), &end);
    if (end != stem.c_str()) images.emplace(t, entry.path().string());
  }
  for (const auto& [t, path] : images) {
    auto nearest = poses.lower_bound(t - 0.02);
    if (nearest == poses.end() || nearest->first > t + 0.02) continue;
    auto image = vireloc::LoadGrayImageFile(path);
    if (!image.ok()) return Fail(image.message());
    vireloc::MappingFrame frame;
    frame.timestamp_s = t;
    frame.X_WB = mounted ? nearest->second : nearest->second * camera->X_BC.inverse();
    frame.cameras.push_back({*camera, image->view(), std::nullopt});
    if (auto added = mapper->AddFrame(frame); !added.ok()) return Fail(added.message());
  }
  const std::string map_path = args.count("--map") ? args["--map"] : "embed_example.vmap";
  if (auto saved = mapper->Save(map_path); !saved.ok()) return Fail(saved.message());

  // 2. At boot: load the map. 3. When lost: relocalize from the current image.
  vireloc::RelocalizerOptions relocalizer_options;
  relocalizer_options.use_objects = false;
  auto relocalizer = vireloc::Relocalizer::Load(relocalizer_options, map_path, shared_vocabulary);
  if (!relocalizer.ok()) return Fail(relocalizer.message());
  auto query_image = vireloc::LoadGrayImageFile(args["--query"]);
  if (!query_image.ok()) return Fail(query_image.message());
  vireloc::RelocalizationQuery query;
  query.cameras.push_back({*camera, query_image->view(), std::nullopt});
  auto found = relocalizer->Relocalize(query);
  if (!found.ok()) return Fail(found.message());

  // 4. Hand found->guesses, best first, to the LiDAR localizer (Relocalizer::TryGuesses
  // with the robot's PrimaryLocalizer); here they are printed as `vireloc relocalize` does.
  std::printf("%s\n", vireloc::ToJson(*found).c_str());
  return found->status == vireloc::RelocalizationStatus::kFound ? 0 : 1;
}
