// vireloc_fuzz_seeds DIR: writes the seeds that cannot be copied from shipped files,
// one folder per fuzz target (DIR/map, DIR/vocabulary, ...), built with the SDK's own
// writers so each is valid for the loader its target feeds, and DIR/files/ with the
// plain files (tiny.vvoc, grid.pgm ...) the CLI tests pass beside fuzzed ones.
// ci/fuzz.sh adds the shipped scenes, scenarios, cameras and key points.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "points/point_landmarks.hpp"
#include "sim/localizer/ndt_point_cloud_3d.hpp"
#include "tiny_fixtures.hpp"
#include "vireloc/credibility.hpp"

namespace fs = std::filesystem;

namespace {

void Write(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// The binary targets' inputs: mode byte (1: repair checksums, 0: as is), then the file.
void WriteBothModes(const fs::path& dir, const std::string& name,
                    const std::vector<std::uint8_t>& file) {
  for (std::uint8_t mode : {0, 1}) {
    std::vector<std::uint8_t> input{mode};
    input.insert(input.end(), file.begin(), file.end());
    Write(dir / (name + (mode ? ".repaired" : ".raw")), input);
  }
}

// Two keyframes' points and their camera (an LMKS payload).
std::vector<std::uint8_t> TinyMapPoints() {
  vireloc::internal::PointLandmarks points;
  vireloc::CameraIntrinsics k;
  k.width_px = 64;
  k.height_px = 48;
  k.fx_px = k.fy_px = 50;
  k.cx_px = 31.5;
  k.cy_px = 23.5;
  points.SetCamera(0, k);
  points.Add(0, 3, {1.0, 2.0, 0.5}, 0.05);
  points.Add(0, 7, {4.0, -1.0, 1.5}, 0.2);
  points.Add(1, 2, {1.0, 2.0, 0.5}, 0.04);
  return points.Serialize();
}

std::vector<std::uint8_t> Encoded(const std::string& extension) {
  cv::Mat picture(48, 64, CV_8UC1);
  cv::randu(picture, 0, 255);
  std::vector<std::uint8_t> bytes;
  cv::imencode(extension, picture, bytes);
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vireloc_fuzz_seeds DIR\n");
    return 2;
  }
  using namespace vireloc::fuzz;
  const fs::path dir = argv[1];
  const std::vector<std::uint8_t> vocabulary = TinyVocabulary()->ToBytes();
  const std::vector<std::uint8_t> map = TinyMapBytes();
  WriteBothModes(dir / "vocabulary", "tiny", vocabulary);
  WriteBothModes(dir / "map", "tiny", map);
  WriteBothModes(dir / "objects", "tiny", TinyObjectMap().Serialize());
  Write(dir / "map_points" / "tiny.lmks", TinyMapPoints());
  Write(dir / "grid_yaml" / "tiny.yaml", TinyGridYaml("grid.pgm"));
  Write(dir / "grid_pgm" / "tiny.pgm", TinyGridPgm());
  Write(dir / "image" / "tiny.png", Encoded(".png"));
  Write(dir / "image" / "tiny.jpg", Encoded(".jpg"));
  const fs::path model = dir / "credibility_model" / "default.json";
  fs::create_directories(model.parent_path());
  if (!vireloc::SaveCredibilityModel(model.string(), vireloc::DefaultCredibilityModel()).ok()) {
    std::fprintf(stderr, "vireloc_fuzz_seeds: cannot write %s\n", model.c_str());
    return 1;
  }
  const fs::path cloud = dir / "pcd" / "tiny.pcd";
  fs::create_directories(cloud.parent_path());
  if (!vireloc::sim::SavePointCloudPcd(cloud.string(), {{0, 0, 0}, {1, 2, 3}, {-1.5, 0.25, 2}})
           .ok()) {
    std::fprintf(stderr, "vireloc_fuzz_seeds: cannot write %s\n", cloud.c_str());
    return 1;
  }
  Write(dir / "files" / "tiny.vvoc", vocabulary);
  Write(dir / "files" / "tiny.vmap", map);
  Write(dir / "files" / "grid.pgm", TinyGridPgm());
  Write(dir / "files" / "grid.yaml", TinyGridYaml("grid.pgm"));
  Write(dir / "files" / "image.png", Encoded(".png"));
  std::printf("vireloc_fuzz_seeds: wrote %s\n", dir.c_str());
  return 0;
}
