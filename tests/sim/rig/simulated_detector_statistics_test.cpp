// SimulatedDetector's error model, measured: over thousands of seeds on hand-made
// id frames the true-positive boxes, the label confusions and the false positives
// must show the configured statistics (within binomial or sampling intervals), the
// published IoU range, and the trends a real detector shows (box error grows with
// size, occlusion and truncation; false positives sit on structure; confidence
// follows box quality).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "sim/rig/simulated_detector.hpp"

namespace vireloc::sim {
namespace {

constexpr int kW = 640, kH = 480;
// Several checks share one family error rate of 1 % (Bonferroni): each at 99.8 %.
constexpr double kZ = 3.09;           // two-sided normal quantile at 99.8 %
constexpr double kTailShare = 0.001;  // each tail of a 99.8 % binomial interval

struct Rect {
  std::uint32_t id;
  int x0, y0, w, h;
  float depth_m;
};

// An ids-and-depth frame (no RGB: image quality is exactly 1): `rects` drawn in order
// over sky (id 0, no depth).
render::CameraFrame IdsFrame(const std::vector<Rect>& rects) {
  render::CameraFrame f;
  f.width_px = kW;
  f.height_px = kH;
  f.instance_ids.assign(kW * kH, render::kNoInstance);
  f.depth_m.assign(kW * kH, 0.0f);
  for (const Rect& r : rects) {
    for (int y = std::max(0, r.y0); y < std::min(kH, r.y0 + r.h); ++y) {
      for (int x = std::max(0, r.x0); x < std::min(kW, r.x0 + r.w); ++x) {
        f.instance_ids[static_cast<std::size_t>(y) * kW + x] = r.id;
        f.depth_m[static_cast<std::size_t>(y) * kW + x] = r.depth_m;
      }
    }
  }
  return f;
}

render::PinholeModel Camera() {
  render::PinholeModel c;
  c.fx_px = c.fy_px = 500;
  return c;
}

// The box of the pixels of `r` inside the image (edges at pixel borders).
BoxPx VisibleBox(int x0, int y0, int w, int h) {
  const int x1 = std::min(kW, x0 + w), y1 = std::min(kH, y0 + h);
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  return BoxPx{x0 - 0.5, y0 - 0.5, x1 - 0.5, y1 - 0.5};
}

struct Moments {
  double n = 0, sum = 0, sum_sq = 0;
  void Add(double v) {
    ++n;
    sum += v;
    sum_sq += v * v;
  }
  double mean() const { return sum / n; }
  double sd() const { return std::sqrt(std::max(0.0, sum_sq / n - mean() * mean())); }
  double se() const { return sd() / std::sqrt(n); }
};

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

// The central interval of Binomial(n, p) holding all but kTailShare on each side.
std::pair<int, int> BinomialInterval(int n, double p) {
  if (p <= 0) return {0, 0};
  const double log_p = std::log(p), log_q = std::log1p(-p);
  double cdf = 0;
  int low = -1, high = n;
  for (int k = 0; k <= n; ++k) {
    const double log_pmf = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                           k * log_p + (n - k) * log_q;
    cdf += std::exp(log_pmf);
    if (low < 0 && cdf >= kTailShare) low = k;
    if (cdf >= 1 - kTailShare) {
      high = k;
      break;
    }
  }
  return {low, high};
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  Moments ma, mb;
  double cross = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma.Add(a[i]);
    mb.Add(b[i]);
    cross += a[i] * b[i];
  }
  return (cross / ma.n - ma.mean() * mb.mean()) / (ma.sd() * mb.sd());
}

// The IoU of a box whose four edges each move by N(0, sigma), by plain Monte Carlo.
std::vector<double> ModelIoUs(double w, double h, double sigma_x, double sigma_y, int samples) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const BoxPx truth{0, 0, w, h};
  std::vector<double> ious;
  for (int i = 0; i < samples; ++i) {
    const BoxPx b{sigma_x * normal(rng), sigma_y * normal(rng), w + sigma_x * normal(rng),
                  h + sigma_y * normal(rng)};
    ious.push_back(IoU(b, truth));
  }
  return ious;
}

TEST_CASE("true-positive boxes show the configured edge noise and a COCO-like IoU",
          "[detector][statistics]") {
  // Eight clear 100 x 80 px objects well inside the image.
  std::vector<Rect> rects;
  std::map<std::uint32_t, DetectableObject> objects;
  for (std::uint32_t k = 0; k < 8; ++k) {
    rects.push_back(Rect{k + 1, 30 + 150 * static_cast<int>(k % 4),
                         60 + 220 * static_cast<int>(k / 4), 100, 80, 3.0f});
    objects[k + 1] = DetectableObject{"chair", Eigen::Vector3d::Zero()};
  }
  const SimulatedDetectorOptions options;
  auto detector = SimulatedDetector::Create(options, objects);
  REQUIRE(detector.ok());
  const render::CameraFrame frame = IdsFrame(rects);

  Moments edge_x, edge_y, iou;
  std::vector<double> ious, confidences;
  std::vector<SimulatedDetectionTrace> trace;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    detector->Detect(frame, Camera(), 0, 0.0, seed, &trace);
    for (const SimulatedDetectionTrace& t : trace) {
      if (!t.detected) continue;
      const Rect& r = rects[t.instance_id - 1];
      const BoxPx truth = VisibleBox(r.x0, r.y0, r.w, r.h);
      edge_x.Add(t.box.x_min_px - truth.x_min_px);
      edge_x.Add(t.box.x_max_px - truth.x_max_px);
      edge_y.Add(t.box.y_min_px - truth.y_min_px);
      edge_y.Add(t.box.y_max_px - truth.y_max_px);
      ious.push_back(IoU(t.box, truth));
      iou.Add(ious.back());
      confidences.push_back(t.confidence);
    }
  }
  // The configured per-edge sigma: box_noise_px + box_noise_fraction x side.
  const double sigma_x = options.box_noise_px + options.box_noise_fraction * 100;
  const double sigma_y = options.box_noise_px + options.box_noise_fraction * 80;
  INFO("edges x: mean " << edge_x.mean() << " sd " << edge_x.sd() << " (model " << sigma_x
                        << "), y: mean " << edge_y.mean() << " sd " << edge_y.sd() << " (model "
                        << sigma_y << "), n " << edge_x.n);
  CHECK(std::abs(edge_x.mean()) < kZ * sigma_x / std::sqrt(edge_x.n));
  CHECK(std::abs(edge_y.mean()) < kZ * sigma_y / std::sqrt(edge_y.n));
  // The sample sd of n normal draws has sd sigma / sqrt(2 n).
  CHECK(std::abs(edge_x.sd() / sigma_x - 1) < kZ / std::sqrt(2 * edge_x.n));
  CHECK(std::abs(edge_y.sd() / sigma_y - 1) < kZ / std::sqrt(2 * edge_y.n));

  const std::vector<double> model = ModelIoUs(100, 80, sigma_x, sigma_y, 200000);
  Moments model_iou;
  for (double v : model) model_iou.Add(v);
  const double q10 = Quantile(ious, 0.1), model_q10 = Quantile(model, 0.1);
  const double share_75 =
      std::count_if(ious.begin(), ious.end(), [](double v) { return v >= 0.75; }) /
      static_cast<double>(ious.size());
  INFO("IoU mean " << iou.mean() << " (model " << model_iou.mean() << "), 10 % quantile " << q10
                   << " (model " << model_q10 << "), share >= 0.75 " << share_75 << ", n "
                   << ious.size());
  CHECK(std::abs(iou.mean() - model_iou.mean()) < kZ * std::hypot(iou.se(), model_iou.se()));
  CHECK(std::abs(q10 - model_q10) < 0.01);
  // Published range for COCO-trained detectors' true positives of medium objects.
  CHECK(iou.mean() > 0.7);
  CHECK(iou.mean() < 0.85);
  CHECK(Quantile(ious, 0.01) > 0.5);  // nearly all still match at IoU 0.5
  // Confidence follows the box: a threshold on it keeps the better boxes.
  const double r = Pearson(ious, confidences);
  INFO("Pearson r(IoU, confidence) " << r);
  CHECK(r > 0.2);
}

TEST_CASE("box error grows with size and with occlusion and truncation", "[detector][statistics]") {
  // Depth 3 m, fx 500 px: a 1.2 x 1.2 x 0.96 m object would cover 0.7 x 200 x 160 px;
  // the occluded one and the truncated one show 80 x 160 px of it (occlusion ~0.43).
  const Eigen::Vector3d hidden_size(1.2, 1.2, 0.96);
  const std::vector<Rect> rects = {
      {1, 40, 40, 30, 30, 3.0f},       // small, clear
      {2, 120, 20, 200, 160, 3.0f},    // big, clear
      {3, 400, 20, 80, 160, 3.0f},     // the reference: as visible as the two below, clear
      {4, 200, 260, 200, 160, 3.0f},   // occluded: its left 120 px behind a pillar ...
      {90, 200, 240, 120, 240, 2.0f},  // ... a metre nearer
      {5, -120, 260, 200, 160, 3.0f},  // truncated: its left 120 px beyond the border
  };
  std::map<std::uint32_t, DetectableObject> objects = {{1, {"chair", Eigen::Vector3d::Zero()}},
                                                       {2, {"chair", Eigen::Vector3d::Zero()}},
                                                       {3, {"chair", Eigen::Vector3d::Zero()}},
                                                       {4, {"chair", hidden_size}},
                                                       {5, {"chair", hidden_size}}};
  SimulatedDetectorOptions options;
  options.miss_rate = 0.0;
  options.occlusion_miss_gain = 0.0;  // every object found: the boxes are the subject
  auto detector = SimulatedDetector::Create(options, objects, {{90, "pillar"}});
  REQUIRE(detector.ok());
  const render::CameraFrame frame = IdsFrame(rects);
  const std::map<std::uint32_t, BoxPx> truth = {{1, VisibleBox(40, 40, 30, 30)},
                                                {2, VisibleBox(120, 20, 200, 160)},
                                                {3, VisibleBox(400, 20, 80, 160)},
                                                {4, VisibleBox(320, 260, 80, 160)},
                                                {5, VisibleBox(0, 260, 80, 160)}};

  std::map<std::uint32_t, Moments> abs_error, relative_error, inner_abs_error, iou, confidence;
  Moments occluded_edge, truncated_edge;
  double truncated_edge_min = 1e9;
  std::vector<SimulatedDetectionTrace> trace;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    detector->Detect(frame, Camera(), 0, 0.0, seed, &trace);
    REQUIRE(trace.size() == 5);
    for (const SimulatedDetectionTrace& t : trace) {
      if (!t.detected) continue;
      const BoxPx& v = truth.at(t.instance_id);
      const double error[4] = {t.box.x_min_px - v.x_min_px, t.box.y_min_px - v.y_min_px,
                               t.box.x_max_px - v.x_max_px, t.box.y_max_px - v.y_max_px};
      for (int e = 0; e < 4; ++e) {
        abs_error[t.instance_id].Add(std::abs(error[e]));
        relative_error[t.instance_id].Add(std::abs(error[e]) /
                                          (e % 2 == 0 ? v.width_px() : v.height_px()));
        if (e != 0) inner_abs_error[t.instance_id].Add(std::abs(error[e]));
      }
      iou[t.instance_id].Add(IoU(t.box, v));
      confidence[t.instance_id].Add(t.confidence);
      if (t.instance_id == 4) occluded_edge.Add(error[0]);
      if (t.instance_id == 5) {
        truncated_edge.Add(error[0]);
        truncated_edge_min = std::min(truncated_edge_min, error[0]);
      }
    }
  }
  // The geometry reads as built.
  for (const SimulatedDetectionTrace& t : trace) {
    INFO("object " << t.instance_id << ": occlusion " << t.occlusion << ", occluded edges "
                   << t.occluded_edges << ", truncated " << t.truncated);
    CHECK(t.occluded_edges == (t.instance_id == 4 ? 1 : 0));
    CHECK(t.truncated == (t.instance_id == 5));
    if (t.instance_id >= 4) CHECK(t.occlusion == Approx(0.43).margin(0.02));
  }
  // A difference of means is real when it exceeds kZ standard errors.
  const auto larger = [&](const Moments& a, const Moments& b) {
    return a.mean() - b.mean() > kZ * std::hypot(a.se(), b.se());
  };
  INFO("mean |edge error| px: small " << abs_error[1].mean() << ", big " << abs_error[2].mean()
                                      << ", reference " << abs_error[3].mean() << ", occluded "
                                      << abs_error[4].mean() << ", truncated (inner edges) "
                                      << inner_abs_error[5].mean() << " vs reference "
                                      << inner_abs_error[3].mean());
  INFO("mean IoU: small " << iou[1].mean() << ", big " << iou[2].mean() << ", reference "
                          << iou[3].mean() << ", occluded " << iou[4].mean() << ", truncated "
                          << iou[5].mean());
  INFO("occluded edge mean " << occluded_edge.mean() << " px (outward < 0), truncated edge mean "
                             << truncated_edge.mean() << " min " << truncated_edge_min);
  CHECK(larger(abs_error[2], abs_error[1]));            // absolute error grows with size
  CHECK(larger(relative_error[1], relative_error[2]));  // ... slower than size: small is worse
  CHECK(larger(iou[2], iou[1]));
  CHECK(larger(abs_error[4], abs_error[3]));               // occlusion
  CHECK(larger(inner_abs_error[5], inner_abs_error[3]));   // truncation, on the edges it keeps
  CHECK(occluded_edge.mean() < -kZ * occluded_edge.se());  // reaches into the hidden part
  CHECK(truncated_edge_min >= 0);                          // the border edge can only move inward
  CHECK(truncated_edge.mean() > kZ * truncated_edge.se());
  // Confidence: small and occluded objects are trusted less.
  CHECK(larger(confidence[2], confidence[1]));
  CHECK(larger(confidence[3], confidence[4]));
}

TEST_CASE("label confusion happens at the configured rate per pair and grows for small objects",
          "[detector][statistics]") {
  SimulatedDetectorOptions options;
  options.confusion = {{{"desk", "table"}, 0.08}, {{"chair", "sofa", "armchair"}, 0.12}};
  const char* labels[8] = {"desk", "desk", "table", "table", "chair", "chair", "plant", "plant"};
  for (int side : {100, 40}) {
    // Large objects (sqrt(area) >= small_object_side_px) are at reference conditions.
    std::vector<Rect> rects;
    std::map<std::uint32_t, DetectableObject> objects;
    for (std::uint32_t k = 0; k < 8; ++k) {
      rects.push_back(Rect{k + 1, 20 + 150 * static_cast<int>(k % 4),
                           40 + 220 * static_cast<int>(k / 4), side, side, 3.0f});
      objects[k + 1] = DetectableObject{labels[k], Eigen::Vector3d::Zero()};
    }
    auto detector = SimulatedDetector::Create(options, objects);
    REQUIRE(detector.ok());
    const render::CameraFrame frame = IdsFrame(rects);
    const double smallness = std::max(0.0, 1.0 - side / options.small_object_side_px);
    const double multiplier = 1.0 + options.confusion_small_gain * smallness;

    std::map<std::string, std::map<std::string, int>> reported;  // true label -> reported -> n
    std::map<std::string, int> found;
    std::vector<SimulatedDetectionTrace> trace;
    for (std::uint64_t seed = 1; seed <= 2500; ++seed) {
      detector->Detect(frame, Camera(), 0, 0.0, seed, &trace);
      for (const SimulatedDetectionTrace& t : trace) {
        if (!t.detected) continue;
        ++found[t.label];
        ++reported[t.label][t.reported_label];
        const double rate = t.label == "plant" ? 0.0 : t.label == "chair" ? 0.12 : 0.08;
        CHECK(t.confusion_probability == Approx(rate * multiplier));
      }
    }
    const auto check_pair = [&](const std::string& from, const std::string& to, double rate) {
      const auto [low, high] = BinomialInterval(found[from], rate * multiplier);
      const int n = reported[from][to];
      INFO("side " << side << " px: " << from << " -> " << to << ": " << n << " of " << found[from]
                   << " (" << static_cast<double>(n) / found[from] << "), interval [" << low << ", "
                   << high << "] for rate " << rate * multiplier);
      CHECK(n >= low);
      CHECK(n <= high);
    };
    check_pair("desk", "table", 0.08);
    check_pair("table", "desk", 0.08);
    check_pair("chair", "sofa", 0.06);  // a group of three shares its rate among the others
    check_pair("chair", "armchair", 0.06);
    CHECK(reported["plant"]["plant"] == found["plant"]);  // no group: never confused
    CHECK(reported["desk"].size() == 2);                  // only within the group
  }
}

TEST_CASE("a badly lit object is confused more than a well lit one", "[detector][statistics]") {
  // The same large desk at two light levels: its confusion probability follows the
  // image quality, rate x (1 + confusion_quality_gain (1 - quality)).
  const SimulatedDetectorOptions options;
  auto detector = SimulatedDetector::Create(
      options, std::map<std::uint32_t, DetectableObject>{{1, {"desk", Eigen::Vector3d::Zero()}}});
  REQUIRE(detector.ok());
  std::vector<SimulatedDetectionTrace> bright, dark;
  for (const double gain : {1.0, 0.1}) {
    render::CameraFrame f = IdsFrame({{1, 200, 150, 120, 120, 3.0f}});
    f.rgb.resize(3 * kW * kH);
    for (std::size_t i = 0; i < f.instance_ids.size(); ++i) {
      const double luma = f.instance_ids[i] ? 180 + 30 * std::sin(0.5 * i) : 90;
      for (int c = 0; c < 3; ++c) f.rgb[3 * i + c] = static_cast<std::uint8_t>(luma * gain);
    }
    detector->Detect(f, Camera(), 0, 0.0, 1, gain > 0.5 ? &bright : &dark);
  }
  REQUIRE(bright.size() == 1);
  REQUIRE(dark.size() == 1);
  INFO("quality " << bright[0].quality << " -> " << dark[0].quality << ", confusion probability "
                  << bright[0].confusion_probability << " -> " << dark[0].confusion_probability);
  CHECK(dark[0].quality < bright[0].quality - 0.3);
  for (const SimulatedDetectionTrace& t : {bright[0], dark[0]}) {
    CHECK(t.confusion_probability ==
          Approx(0.08 * (1 + options.confusion_quality_gain * (1 - t.quality))));
  }
}

TEST_CASE("false positives land on object-like structure with plausible labels",
          "[detector][statistics]") {
  // The detector knows whiteboards, cabinets and chairs (none in view). In view: a
  // poster, a pillar, the floor and empty sky.
  const std::map<std::uint32_t, DetectableObject> objects = {
      {1, {"whiteboard", Eigen::Vector3d::Zero()}},
      {2, {"cabinet", Eigen::Vector3d::Zero()}},
      {3, {"chair", Eigen::Vector3d::Zero()}}};
  const std::map<std::uint32_t, std::string> structure = {
      {200, "poster"}, {201, "pillar"}, {202, "floor"}};
  const render::CameraFrame frame = IdsFrame(
      {{200, 60, 60, 120, 90, 4.0f}, {201, 400, 90, 60, 300, 4.0f}, {202, 0, 400, kW, 80, 3.0f}});
  const auto id_at = [&](const BoxPx& b) {
    const int x = std::clamp(static_cast<int>(std::lround(b.center_x_px())), 0, kW - 1);
    const int y = std::clamp(static_cast<int>(std::lround(b.center_y_px())), 0, kH - 1);
    return frame.instance_ids[static_cast<std::size_t>(y) * kW + x];
  };
  constexpr int kFrames = 1000;
  SimulatedDetectorOptions options;
  options.false_positive_rate = 3.0;

  SECTION("on structure only") {
    options.random_false_positive_share = 0.0;
    auto detector = SimulatedDetector::Create(options, objects, structure);
    REQUIRE(detector.ok());
    int total = 0, on_poster = 0;
    Moments confidence;
    for (std::uint64_t seed = 1; seed <= kFrames; ++seed) {
      for (const Detection& d : detector->Detect(frame, Camera(), 0, 0.0, seed)) {
        ++total;
        const std::uint32_t id = id_at(d.box);
        INFO("seed " << seed << ": " << d.label << " centred on id " << id);
        REQUIRE((id == 200 || id == 201));  // never on sky or floor
        CHECK(d.label == (id == 200 ? "whiteboard" : "cabinet"));
        on_poster += id == 200;
        confidence.Add(d.confidence);
        CHECK(d.confidence >= options.min_confidence);
        CHECK(d.confidence <= options.false_positive_max_confidence);
      }
    }
    // Poisson count per frame, and the poster's share by lure weight (3 vs 2).
    INFO("false positives per frame " << static_cast<double>(total) / kFrames << ", on the poster "
                                      << on_poster << " of " << total << ", mean confidence "
                                      << confidence.mean());
    CHECK(std::abs(total - 3.0 * kFrames) < kZ * std::sqrt(3.0 * kFrames));
    const auto [low, high] = BinomialInterval(total, 0.6);
    CHECK(on_poster >= low);
    CHECK(on_poster <= high);
    CHECK(confidence.mean() < 0.5);  // true detections of clear objects score ~0.8
  }
  SECTION("random rectangles as in the old model would fail the structure check") {
    options.random_false_positive_share = 1.0;
    auto detector = SimulatedDetector::Create(options, objects, structure);
    REQUIRE(detector.ok());
    int total = 0, on_structure = 0;
    for (std::uint64_t seed = 1; seed <= kFrames; ++seed) {
      for (const Detection& d : detector->Detect(frame, Camera(), 0, 0.0, seed)) {
        ++total;
        on_structure += id_at(d.box) == 200 || id_at(d.box) == 201;
      }
    }
    INFO(on_structure << " of " << total << " random rectangles centred on the poster or pillar");
    CHECK(on_structure < 0.3 * total);
  }
}

TEST_CASE("confusion groups and the new options are validated", "[detector]") {
  SimulatedDetectorOptions o;
  o.confusion = {{{"desk", "table"}, 0.7}};
  auto r = SimulatedDetector::Create(o, std::map<std::uint32_t, DetectableObject>{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("SimulatedDetectorOptions.confusion[0].rate = 0.7"));
  o.confusion = {{{"desk"}, 0.1}};
  r = SimulatedDetector::Create(o, std::map<std::uint32_t, DetectableObject>{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("confusion[0].labels"));
  o.confusion = {{{"desk", "table"}, 0.3}, {{"desk", "chair"}, 0.3}};
  r = SimulatedDetector::Create(o, std::map<std::uint32_t, DetectableObject>{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("label 'desk' sums to rate 0.6"));
  o = SimulatedDetectorOptions{};
  o.random_false_positive_share = 1.5;
  r = SimulatedDetector::Create(o, std::map<std::uint32_t, DetectableObject>{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("random_false_positive_share = 1.5"));
  CHECK(ValidateConfusionGroups(DefaultConfusionGroups()).ok());
}

}  // namespace
}  // namespace vireloc::sim
