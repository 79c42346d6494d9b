// SimulatedDetector on hand-made camera frames: lighting (dark, bright, glare)
// changes misses and confidence, occlusion and tiny objects are handled, and the
// output is a pure function of the seed.
#include "sim/rig/simulated_detector.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "renderers/common/scene_geometry.hpp"
#include "sim/rig/sensor_seeds.hpp"

namespace vireloc::sim {
namespace {

constexpr int kW = 640, kH = 480;

// Eight 60 x 80 px textured objects (ids 1..8, 0.4 x 0.4 x 0.55 m at 3 m: about their
// full image area) on a background. `gain` scales all light (1 = bright office);
// `glare` blows the objects out.
render::CameraFrame MakeFrame(double gain, bool glare = false) {
  render::CameraFrame f;
  f.width_px = kW;
  f.height_px = kH;
  f.rgb.resize(3 * kW * kH);
  f.instance_ids.assign(kW * kH, render::kNoInstance);
  f.depth_m.assign(kW * kH, 6.0f);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kW + x;
      double luma = 95 + 10 * std::sin(0.05 * x) * std::cos(0.07 * y);  // wall
      for (int k = 0; k < 8; ++k) {
        const int x0 = 40 + 150 * (k % 4), y0 = 80 + 200 * (k / 4);
        if (x >= x0 && x < x0 + 60 && y >= y0 && y < y0 + 80) {
          f.instance_ids[i] = k + 1;
          f.depth_m[i] = 3.0f;
          luma = glare ? 255.0 : 170 + 25 * std::sin(0.6 * x + 0.4 * y);
        }
      }
      const double v = std::clamp(glare && f.instance_ids[i] != 0 ? luma : luma * gain, 0.0, 255.0);
      f.rgb[3 * i] = f.rgb[3 * i + 1] = f.rgb[3 * i + 2] = static_cast<std::uint8_t>(std::lround(v));
    }
  }
  return f;
}

render::PinholeModel Camera() {
  render::PinholeModel c;
  c.fx_px = c.fy_px = 500;
  return c;
}

SimulatedDetector MakeDetector(double false_positives = 0.0, double confusion_scale = 1.0) {
  std::map<std::uint32_t, DetectableObject> objects;
  for (std::uint32_t id = 1; id <= 8; ++id) {
    objects[id] = DetectableObject{id % 2 ? "chair" : "plant", Eigen::Vector3d(0.4, 0.4, 0.55)};
  }
  SimulatedDetectorOptions o;
  o.false_positive_rate = false_positives;
  o.confusion_scale = confusion_scale;
  auto d = SimulatedDetector::Create(o, objects);
  REQUIRE(d.ok());
  return *d;
}

struct Tally {
  int detections = 0;
  double confidence_sum = 0;
  double mean_confidence() const { return detections ? confidence_sum / detections : 0.0; }
};

Tally Run(const SimulatedDetector& detector, const render::CameraFrame& frame) {
  Tally t;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    for (const Detection& d : detector.Detect(frame, Camera(), 0, 0.0, seed)) {
      ++t.detections;
      t.confidence_sum += d.confidence;
    }
  }
  return t;
}

TEST_CASE("a dark frame gives more misses and lower confidence than a bright one", "[detector]") {
  const SimulatedDetector detector = MakeDetector();
  const Tally bright = Run(detector, MakeFrame(1.0));
  const Tally dim = Run(detector, MakeFrame(0.25));
  const Tally dark = Run(detector, MakeFrame(0.07));
  const Tally glare = Run(detector, MakeFrame(1.0, true));
  INFO("bright " << bright.detections << " / " << bright.mean_confidence() << ", dim "
                 << dim.detections << " / " << dim.mean_confidence() << ", dark " << dark.detections
                 << " / " << dark.mean_confidence() << ", glare " << glare.detections);
  CHECK(bright.detections > 0.9 * 8 * 40);
  CHECK(dark.detections < 0.5 * bright.detections);
  CHECK(dim.detections <= bright.detections);
  CHECK(dark.detections < dim.detections);
  CHECK(dark.mean_confidence() < bright.mean_confidence() - 0.1);
  CHECK(glare.detections < 0.7 * bright.detections);
}

// Flat objects on a flat background of the same luma: only their colour differs.
render::CameraFrame IsoluminantFrame(const std::array<std::uint8_t, 3>& object_rgb, double gain) {
  render::CameraFrame f = MakeFrame(1.0);
  const std::array<std::uint8_t, 3> grey = {120, 120, 120};
  for (std::size_t i = 0; i < f.instance_ids.size(); ++i) {
    const auto& c = f.instance_ids[i] != render::kNoInstance ? object_rgb : grey;
    for (int ch = 0; ch < 3; ++ch)
      f.rgb[3 * i + ch] = static_cast<std::uint8_t>(std::lround(c[ch] * gain));
  }
  return f;
}

TEST_CASE("the detector sees colour: a tan object on grey of equal brightness stands out",
          "[detector]") {
  const SimulatedDetector detector = MakeDetector();
  // Luma of (160, 112, 76) is 0.299 * 160 + 0.587 * 112 + 0.114 * 76 = 120: the grey's.
  const std::array<std::uint8_t, 3> tan = {160, 112, 76}, grey = {120, 120, 120};
  std::vector<SimulatedDetectionTrace> tan_trace, grey_trace, dark_trace;
  detector.Detect(IsoluminantFrame(tan, 1.0), Camera(), 0, 0.0, 1, &tan_trace);
  detector.Detect(IsoluminantFrame(grey, 1.0), Camera(), 0, 0.0, 1, &grey_trace);
  detector.Detect(IsoluminantFrame(tan, 0.1), Camera(), 0, 0.0, 1, &dark_trace);
  REQUIRE(tan_trace.size() == 8u);
  REQUIRE(grey_trace.size() == 8u);
  REQUIRE(dark_trace.size() == 8u);
  INFO("quality tan " << tan_trace[0].quality << ", grey on grey " << grey_trace[0].quality
                      << ", tan at a tenth of the light " << dark_trace[0].quality);
  CHECK(tan_trace[0].quality > 0.9);                          // chroma alone is full contrast
  CHECK(grey_trace[0].quality < 0.3);                         // nothing to see
  CHECK(dark_trace[0].quality < 0.5 * tan_trace[0].quality);  // darkness shrinks colour too
}

// `frame` with zero-mean Gaussian pixel noise of `sigma_levels`, seeded.
render::CameraFrame WithNoise(render::CameraFrame f, double sigma_levels, std::uint64_t seed) {
  SeededRandom rng(seed);
  for (std::uint8_t& v : f.rgb) {
    v = static_cast<std::uint8_t>(
        std::clamp(std::lround(v + sigma_levels * rng.Normal()), 0L, 255L));
  }
  return f;
}

TEST_CASE("pixel noise is estimated from the object's pixels and costs detections", "[detector]") {
  const SimulatedDetector detector = MakeDetector();
  std::vector<SimulatedDetectionTrace> trace;
  detector.Detect(MakeFrame(1.0), Camera(), 0, 0.0, 1, &trace);
  REQUIRE(trace.size() == 8u);
  // The textured objects alone read as (almost) noise-free.
  for (const SimulatedDetectionTrace& t : trace) CHECK(t.noise_levels < 2.0);
  const double clean_quality = trace[0].quality;

  for (double sigma : {10.0, 35.0}) {
    detector.Detect(WithNoise(MakeFrame(1.0), sigma, 5), Camera(), 0, 0.0, 1, &trace);
    REQUIRE(trace.size() == 8u);
    INFO("sigma " << sigma << ": estimated " << trace[0].noise_levels << ", quality "
                  << trace[0].quality << " (clean " << clean_quality << ")");
    CHECK(trace[0].noise_levels == Approx(sigma).epsilon(0.2));
    // Quality halves at noise_half_quality (35 levels), slightly less at 10.
    CHECK(trace[0].quality < clean_quality);
    if (sigma > 30) CHECK(trace[0].quality == Approx(0.5 * clean_quality).epsilon(0.2));
  }
  Tally clean = Run(detector, MakeFrame(1.0));
  Tally noisy = Run(detector, WithNoise(MakeFrame(1.0), 60.0, 9));
  INFO("detections clean " << clean.detections << ", sigma 60 " << noisy.detections);
  CHECK(noisy.detections < 0.6 * clean.detections);
}

TEST_CASE("bright detections box the objects within their noise and with labels", "[detector]") {
  const SimulatedDetector detector = MakeDetector(0.0, 0.0);  // no label confusion here
  std::vector<SimulatedDetectionTrace> trace;
  const auto detections = detector.Detect(MakeFrame(1.0), Camera(), 4, 2.5, 77, &trace);
  REQUIRE(trace.size() == 8);
  for (const auto& t : trace) {
    CHECK(t.visible_px == 60 * 80);
    CHECK(t.depth_m == Approx(3.0));
    CHECK(t.occlusion < 0.2);
    CHECK(t.quality > 0.8);
    CHECK(t.occluded_edges == 0);
    CHECK_FALSE(t.truncated);
    CHECK(t.reported_label == t.label);
  }
  // Per-edge sigma (1.5 px + 5 % of the side) x (1 + 2 (1 - quality)): a width or
  // height is off by more than 4 sigma x sqrt(2) about once in 16 000.
  const double scale = 1.0 + 2.0 * (1.0 - trace[0].quality);
  for (const Detection& d : detections) {
    CHECK(d.camera_id == 4);
    CHECK(d.timestamp_s == 2.5);
    CHECK(d.box.width_px() == Approx(60).margin(4 * std::sqrt(2.0) * scale * (1.5 + 0.05 * 60)));
    CHECK(d.box.height_px() == Approx(80).margin(4 * std::sqrt(2.0) * scale * (1.5 + 0.05 * 80)));
    const int k = static_cast<int>((d.box.center_x_px() - 40) / 150) + 4 * (d.box.center_y_px() > 240);
    CHECK(d.label == ((k + 1) % 2 ? "chair" : "plant"));
  }
}

TEST_CASE("the simulated detector is a pure function of its seed", "[detector]") {
  const SimulatedDetector detector = MakeDetector(2.0);
  const render::CameraFrame frame = MakeFrame(0.3);
  const auto a = detector.Detect(frame, Camera(), 0, 0.0, 123);
  const auto b = detector.Detect(frame, Camera(), 0, 0.0, 123);
  const auto c = detector.Detect(frame, Camera(), 0, 0.0, 124);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].label == b[i].label);
    CHECK(a[i].box.x_min_px == b[i].box.x_min_px);
    CHECK(a[i].confidence == b[i].confidence);
  }
  bool differs = a.size() != c.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) differs = a[i].box.x_min_px != c[i].box.x_min_px;
  CHECK(differs);
}

TEST_CASE("occluded and tiny objects are found less or never", "[detector]") {
  const SimulatedDetector detector = MakeDetector();
  render::CameraFrame frame = MakeFrame(1.0);
  // Object 1: its left half hidden behind an undetectable instance (id 50).
  for (int y = 80; y < 160; ++y) {
    for (int x = 40; x < 70; ++x) frame.instance_ids[static_cast<std::size_t>(y) * kW + x] = 50;
  }
  // Object 2: only a 6 x 6 px corner visible.
  for (int y = 80; y < 160; ++y) {
    for (int x = 190; x < 250; ++x) {
      if (x >= 196 || y >= 86) frame.instance_ids[static_cast<std::size_t>(y) * kW + x] = 50;
    }
  }
  std::vector<SimulatedDetectionTrace> trace;
  int half_found = 0, tiny_found = 0, clear_found = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    detector.Detect(frame, Camera(), 0, 0.0, seed, &trace);
    for (const auto& t : trace) {
      half_found += t.instance_id == 1 && t.detected;
      tiny_found += t.instance_id == 2 && t.detected;
      clear_found += t.instance_id == 3 && t.detected;
    }
  }
  const auto occluded = std::find_if(trace.begin(), trace.end(), [](const auto& t) { return t.instance_id == 1; });
  REQUIRE(occluded != trace.end());
  CHECK(occluded->occlusion == Approx(0.5).margin(0.15));
  CHECK(tiny_found == 0);
  CHECK(half_found < clear_found);
  CHECK(clear_found > 50);
}

TEST_CASE("a frame without RGB (ids and depth only) skips the image terms", "[detector]") {
  const SimulatedDetector detector = MakeDetector();
  render::CameraFrame ids_only = MakeFrame(0.07);  // dark, but the detector cannot see that
  ids_only.rgb.clear();
  std::vector<SimulatedDetectionTrace> trace;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    found += static_cast<int>(detector.Detect(ids_only, Camera(), 0, 0.0, seed, &trace).size());
  }
  REQUIRE(trace.size() == 8);
  CHECK(trace[0].quality == 1.0);
  CHECK(found > 0.9 * 80);
}

TEST_CASE("simulated detector options and ids are validated", "[detector]") {
  SimulatedDetectorOptions o;
  o.miss_rate = 1.5;
  auto r = SimulatedDetector::Create(o, std::map<std::uint32_t, DetectableObject>{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("miss_rate = 1.5"));
  r = SimulatedDetector::Create(SimulatedDetectorOptions{},
                                std::map<std::uint32_t, DetectableObject>{
                                    {0u, DetectableObject{"chair", Eigen::Vector3d::Zero()}}});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("instance id 0"));
  // A frame with mismatched buffers yields nothing rather than reading out of bounds.
  render::CameraFrame broken = MakeFrame(1.0);
  broken.instance_ids.resize(10);
  CHECK(MakeDetector().Detect(broken, Camera(), 0, 0.0, 1).empty());
}

}  // namespace
}  // namespace vireloc::sim
