#include "tiny_fixtures.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "vireloc/object_map_section.hpp"
#include "vireloc/visual_map.hpp"

namespace vireloc::fuzz {
namespace {

// splitmix64: the same numbers with every compiler and standard library.
struct Numbers {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

OrbDescriptor RandomDescriptor(Numbers* numbers) {
  return {numbers->Next(), numbers->Next(), numbers->Next(), numbers->Next()};
}

OrbFeatures RandomFeatures(Numbers* numbers, int count) {
  OrbFeatures features;
  for (int i = 0; i < count; ++i) {
    Keypoint keypoint;
    keypoint.x_px = static_cast<float>(numbers->Next() % 640);
    keypoint.y_px = static_cast<float>(numbers->Next() % 480);
    keypoint.angle_deg = static_cast<float>(numbers->Next() % 360);
    keypoint.octave = static_cast<std::int32_t>(numbers->Next() % 8);
    features.keypoints.push_back(keypoint);
    features.descriptors.push_back(RandomDescriptor(numbers));
  }
  return features;
}

// A broken fixture is a bug in this file: stop loudly.
template <typename T>
T Must(Result<T> result) {
  if (!result.ok()) {
    std::fprintf(stderr, "vireloc fuzz fixture: %s\n", result.message().c_str());
    std::abort();
  }
  return std::move(*result);
}

}  // namespace

std::shared_ptr<const Vocabulary> TinyVocabulary() {
  static const std::shared_ptr<const Vocabulary> vocabulary = [] {
    Numbers numbers{20261224};
    std::vector<std::vector<OrbDescriptor>> images(3);
    for (auto& image : images) {
      for (int i = 0; i < 200; ++i) image.push_back(RandomDescriptor(&numbers));
    }
    return std::make_shared<const Vocabulary>(Must(Vocabulary::Train(images, {4, 3, 5}, 1)));
  }();
  return vocabulary;
}

ObjectMap TinyObjectMap() {
  ObjectMap objects;
  Ellipsoid chair;
  chair.center_W = {1.0, 2.0, 0.4};
  chair.semi_axes_m = {0.3, 0.2, 0.45};
  Ellipsoid plant;
  plant.center_W = {3.0, -1.0, 0.6};
  plant.semi_axes_m = {0.2, 0.2, 0.6};
  if (!objects.Add(MapObject{1, "chair", chair, 12}).ok()) std::abort();
  if (!objects.Add(MapObject{2, "plant", plant, 30}).ok()) std::abort();
  return objects;
}

std::vector<std::uint8_t> TinyMapBytes() {
  VisualMap map = Must(VisualMap::Create(TinyVocabulary()));
  Numbers numbers{7};
  for (int k = 0; k < 2; ++k) {
    Pose X_WB = Pose::Identity();
    X_WB.translation() = Eigen::Vector3d(1.5 * k, 0.5, 0.0);
    Must(map.AddKeyframe(0.5 * k, 0, X_WB, Pose::Identity(), RandomFeatures(&numbers, 120)));
  }
  if (!StoreObjectMap(map, TinyObjectMap()).ok()) std::abort();
  return map.ToBytes();
}

std::vector<std::uint8_t> TinyGridPgm() {
  const int width = 40, height = 30;
  const std::string header = "P5\n# vireloc fuzz seed\n40 30\n255\n";
  std::vector<std::uint8_t> pgm(header.begin(), header.end());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool wall = x == 0 || y == 0 || x == width - 1 || y == height - 1;
      const bool block = x >= 18 && x < 22 && y >= 12 && y < 18;
      pgm.push_back(wall || block ? 0 : 254);
    }
  }
  return pgm;
}

std::vector<std::uint8_t> TinyGridYaml(const std::string& image) {
  const std::string yaml = "image: " + image +
                           "\nresolution: 0.1\norigin: [-2.0, -1.5, 0.0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return std::vector<std::uint8_t>(yaml.begin(), yaml.end());
}

}  // namespace vireloc::fuzz
