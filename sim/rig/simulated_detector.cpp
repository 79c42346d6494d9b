// SimulatedDetector: one pass over the id image gathers per-object pixel statistics,
// a second look at each object's box surroundings gives its contrast and its box
// edges' neighbours (occluders, the border); the noise model then turns visibility
// and image quality into detections, and structure into false positives.
#include "sim/rig/simulated_detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>

#include "sim/rig/luma.hpp"
#include "sim/rig/sensor_seeds.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {
namespace {

struct PixelStats {
  int count = 0;
  int x_min = 1 << 30, y_min = 1 << 30, x_max = -1, y_max = -1;
  double luma_sum = 0, luma_sq_sum = 0;
  Eigen::Vector3d rgb_sum = Eigen::Vector3d::Zero();
  int saturated = 0;
  double depth_sum_m = 0;
  int depth_count = 0;
  std::vector<float> noise_responses;  // |Laplacian-like response| at interior pixels
};

// Per-channel pixel noise sigma (levels) from the luma responses of the mask
// [1 -2 1; -2 4 -2; 1 -2 1], which cancels smooth shading (Immerkaer 1996): for
// white noise the response has sigma 6 x the pixel's, and the median keeps edges
// and texture from inflating it. Luma averages three independently noisy
// channels, so its noise is sqrt(0.299^2 + 0.587^2 + 0.114^2) = 0.668 of theirs.
constexpr double kLumaOfChannelNoise = 0.668;

double NoiseSigmaLevels(std::vector<float>& responses) {
  if (responses.size() < 16) return 0.0;
  const auto mid = responses.begin() + static_cast<std::ptrdiff_t>(responses.size() / 2);
  std::nth_element(responses.begin(), mid, responses.end());
  return *mid / (6.0 * 0.6745) / kLumaOfChannelNoise;
}

// The noise mask's response at (x, y) when its 3x3 neighbourhood is all of `id`
// (so no object edge is in it); negative when it is not, or at the image border.
float NoiseResponse(const render::CameraFrame& f, int x, int y, std::uint32_t id) {
  if (x < 1 || y < 1 || x >= f.width_px - 1 || y >= f.height_px - 1) return -1.0f;
  static constexpr int kMask[3][3] = {{1, -2, 1}, {-2, 4, -2}, {1, -2, 1}};
  double response = 0.0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const std::size_t j = static_cast<std::size_t>(y + dy) * f.width_px + (x + dx);
      if (f.instance_ids[j] != id) return -1.0f;
      response += kMask[dy + 1][dx + 1] * Luma(&f.rgb[3 * j]);
    }
  }
  return static_cast<float>(std::abs(response));
}

Status RangeError(const std::string& field, double value, const std::string& rule) {
  std::ostringstream m;
  m << "SimulatedDetectorOptions." << field << " = " << value << ": " << rule;
  return Status::Error(m.str());
}

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// Mean colour (RGB levels) of the ring around the box: pixels of other instances or
// background.
Eigen::Vector3d SurroundingColour(const render::CameraFrame& f, const PixelStats& s,
                                  std::uint32_t id) {
  const int margin = std::max(4, (s.x_max - s.x_min + s.y_max - s.y_min) / 12);
  const int x0 = std::max(0, s.x_min - margin), x1 = std::min(f.width_px - 1, s.x_max + margin);
  const int y0 = std::max(0, s.y_min - margin), y1 = std::min(f.height_px - 1, s.y_max + margin);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * f.width_px + x;
      if (f.instance_ids[i] == id) continue;
      sum += Eigen::Vector3d(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
      ++n;
    }
  }
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d(s.rgb_sum / s.count);
}

// How far apart two mean colours are, in levels: the luma difference and the two
// chroma differences (Rec. 601 YCbCr) together. Detectors see colour, so a tan desk
// on grey carpet stands out even at equal brightness; darkness shrinks all three.
double ColourContrast(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = a - b;
  const double luma = 0.299 * d.x() + 0.587 * d.y() + 0.114 * d.z();
  const double cb = -0.169 * d.x() - 0.331 * d.y() + 0.5 * d.z();
  const double cr = 0.5 * d.x() - 0.419 * d.y() - 0.081 * d.z();
  return std::sqrt(luma * luma + cb * cb + cr * cr);
}

// Which edges of an object's visible box are cut (left, top, right, bottom): by the
// image border, or by an occluder, a nearer instance beside at least 30 % of the
// object's pixels on that edge. Nearer means by more than 0.1 m or 3 %, so the floor
// a chair stands on, at the same depth as its feet, does not count. Without depth no
// edge counts as occluded.
struct EdgeCuts {
  std::array<bool, 4> border{};
  std::array<bool, 4> occluded{};
  bool cut(int e) const { return border[e] || occluded[e]; }
};

EdgeCuts FindCuts(const render::CameraFrame& f, const PixelStats& s, std::uint32_t id,
                  bool has_depth) {
  EdgeCuts c;
  c.border = {s.x_min == 0, s.y_min == 0, s.x_max == f.width_px - 1, s.y_max == f.height_px - 1};
  if (!has_depth) return c;
  const auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * f.width_px + x; };
  for (int e = 0; e < 4; ++e) {
    if (c.border[e]) continue;
    const bool vertical = e % 2 == 0;  // the left and right edges run down a column
    const int line = e == 0 ? s.x_min : e == 1 ? s.y_min : e == 2 ? s.x_max : s.y_max;
    const int outward = e < 2 ? -1 : 1;
    int on_edge = 0, occluded = 0;
    for (int t = vertical ? s.y_min : s.x_min; t <= (vertical ? s.y_max : s.x_max); ++t) {
      const std::size_t in = vertical ? at(line, t) : at(t, line);
      if (f.instance_ids[in] != id) continue;
      ++on_edge;
      const std::size_t out = vertical ? at(line + outward, t) : at(t, line + outward);
      const std::uint32_t other = f.instance_ids[out];
      const float depth = f.depth_m[in], beside = f.depth_m[out];
      occluded += other != render::kNoInstance && other != id && depth > 0 && beside > 0 &&
                  beside < depth - std::max(0.1f, 0.03f * depth);
    }
    c.occluded[e] = on_edge > 0 && occluded >= 0.3 * on_edge;
  }
  return c;
}

// The box a detector reports for `visible` (edges left, top, right, bottom): Gaussian
// edge noise of the std dev in SimulatedDetectorOptions (`scale` carries the quality
// and occlusion factors), and at an occluded edge a reach outward into the hidden
// part, as a detector fills in the extent it expects the object to have.
BoxPx NoisyBox(const BoxPx& visible, const EdgeCuts& cuts, double scale, double occlusion,
               const SimulatedDetectorOptions& o, const std::array<double, 4>& normal,
               const std::array<double, 4>& reach) {
  std::array<double, 4> edge = {visible.x_min_px, visible.y_min_px, visible.x_max_px,
                                visible.y_max_px};
  for (int e = 0; e < 4; ++e) {
    const double side = e % 2 == 0 ? visible.width_px() : visible.height_px();
    const double outward = e < 2 ? -1.0 : 1.0;
    const double sigma = scale * (o.box_noise_px + o.box_noise_fraction * side) *
                         (cuts.cut(e) ? o.hidden_edge_noise_gain : 1.0);
    edge[e] += sigma * normal[e];
    if (cuts.occluded[e]) {
      edge[e] += outward * o.hidden_extent_fraction * occlusion * side * std::abs(reach[e]);
    }
  }
  return BoxPx{edge[0], edge[1], edge[2], edge[3]};
}

int Poisson(double mean, SeededRandom& rng) {
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.Uniform(); p > limit && k < 1000; p *= rng.Uniform()) ++k;
  return k;
}

}  // namespace

Status Validate(const SimulatedDetectorOptions& o) {
  const auto in01 = [](double v) { return v >= 0 && v <= 1; };
  if (!(o.min_visible_px >= 1)) return RangeError("min_visible_px", o.min_visible_px, "must be >= 1");
  if (!in01(o.miss_rate)) return RangeError("miss_rate", o.miss_rate, "must be in [0, 1]");
  if (!in01(o.occlusion_miss_gain))
    return RangeError("occlusion_miss_gain", o.occlusion_miss_gain, "must be in [0, 1]");
  if (!(o.miss_start_distance_m >= 0))
    return RangeError("miss_start_distance_m", o.miss_start_distance_m, "must be >= 0");
  if (!(o.miss_per_m >= 0)) return RangeError("miss_per_m", o.miss_per_m, "must be >= 0");
  if (!(o.box_noise_px >= 0)) return RangeError("box_noise_px", o.box_noise_px, "must be >= 0");
  if (!(o.box_noise_fraction >= 0 && o.box_noise_fraction <= 0.5))
    return RangeError("box_noise_fraction", o.box_noise_fraction, "must be in [0, 0.5]");
  if (!(o.occluded_box_noise_gain >= 0))
    return RangeError("occluded_box_noise_gain", o.occluded_box_noise_gain, "must be >= 0");
  if (!(o.hidden_edge_noise_gain >= 1))
    return RangeError("hidden_edge_noise_gain", o.hidden_edge_noise_gain, "must be >= 1");
  if (!in01(o.hidden_extent_fraction))
    return RangeError("hidden_extent_fraction", o.hidden_extent_fraction, "must be in [0, 1]");
  if (!(o.small_object_side_px > 0))
    return RangeError("small_object_side_px", o.small_object_side_px, "must be > 0");
  if (Status s = ValidateConfusionGroups(o.confusion); !s)
    return Status::Error("SimulatedDetectorOptions." + s.message());
  if (!(o.confusion_scale >= 0 && o.confusion_scale <= 10))
    return RangeError("confusion_scale", o.confusion_scale, "must be in [0, 10]");
  if (!(o.confusion_quality_gain >= 0))
    return RangeError("confusion_quality_gain", o.confusion_quality_gain, "must be >= 0");
  if (!(o.confusion_occlusion_gain >= 0))
    return RangeError("confusion_occlusion_gain", o.confusion_occlusion_gain, "must be >= 0");
  if (!(o.confusion_small_gain >= 0))
    return RangeError("confusion_small_gain", o.confusion_small_gain, "must be >= 0");
  if (!in01(o.max_confusion_probability))
    return RangeError("max_confusion_probability", o.max_confusion_probability,
                      "must be in [0, 1]");
  if (!(o.false_positive_rate >= 0 && o.false_positive_rate <= 20))
    return RangeError("false_positive_rate", o.false_positive_rate, "must be in [0, 20]");
  if (!in01(o.random_false_positive_share))
    return RangeError("random_false_positive_share", o.random_false_positive_share,
                      "must be in [0, 1]");
  if (!(o.base_confidence > 0 && o.base_confidence <= 1))
    return RangeError("base_confidence", o.base_confidence, "must be in (0, 1]");
  if (!(o.confidence_noise >= 0)) return RangeError("confidence_noise", o.confidence_noise, "must be >= 0");
  if (!(o.min_confidence >= 0 && o.min_confidence < 1))
    return RangeError("min_confidence", o.min_confidence, "must be in [0, 1)");
  if (!(o.false_positive_max_confidence >= o.min_confidence &&
        o.false_positive_max_confidence <= 1))
    return RangeError("false_positive_max_confidence", o.false_positive_max_confidence,
                      "must be in [min_confidence, 1]");
  if (!in01(o.small_confidence_loss))
    return RangeError("small_confidence_loss", o.small_confidence_loss, "must be in [0, 1]");
  if (!in01(o.iou_confidence_weight))
    return RangeError("iou_confidence_weight", o.iou_confidence_weight, "must be in [0, 1]");
  if (!in01(o.confused_confidence_factor))
    return RangeError("confused_confidence_factor", o.confused_confidence_factor,
                      "must be in [0, 1]");
  if (!(o.black_luma >= 0 && o.black_luma < o.dark_luma && o.dark_luma <= 255))
    return RangeError("dark_luma", o.dark_luma, "must be in (black_luma, 255]");
  if (!(o.saturated_luma > 0 && o.saturated_luma <= 255))
    return RangeError("saturated_luma", o.saturated_luma, "must be in (0, 255]");
  if (!(o.good_contrast > 0)) return RangeError("good_contrast", o.good_contrast, "must be > 0");
  if (!(o.noise_half_quality > 0))
    return RangeError("noise_half_quality", o.noise_half_quality, "must be > 0");
  return Status::Ok();
}

SimulatedDetector::SimulatedDetector(SimulatedDetectorOptions options,
                                     std::map<std::uint32_t, DetectableObject> objects,
                                     std::map<std::uint32_t, std::string> structure)
    : options_(std::move(options)), objects_(std::move(objects)), confusion_(options_.confusion) {
  std::set<std::string> labels;
  for (const auto& [id, o] : objects_) labels.insert(o.label);
  slot_of_id_.assign(render::kInstanceIdCount, -1);
  for (const auto& [id, o] : objects_) {
    slot_of_id_[id] = static_cast<int>(ids_.size());
    ids_.push_back(id);
  }
  false_positives_ = StructureFalsePositives(
      std::move(structure), ids_, std::vector<std::string>(labels.begin(), labels.end()));
}

Result<SimulatedDetector> SimulatedDetector::Create(
    const SimulatedDetectorOptions& options, std::map<std::uint32_t, DetectableObject> objects,
    std::map<std::uint32_t, std::string> structure) {
  if (Status s = Validate(options); !s) return s;
  for (const auto& [id, o] : objects) {
    if (id == render::kNoInstance || id >= render::kInstanceIdCount) {
      return Status::Error("SimulatedDetector: instance id " + std::to_string(id) +
                           " must be in [1, 65535]");
    }
    if (o.label.empty()) {
      return Status::Error("SimulatedDetector: instance id " + std::to_string(id) + " has no label");
    }
  }
  return SimulatedDetector(options, std::move(objects), std::move(structure));
}

Result<SimulatedDetector> SimulatedDetector::Create(const SimulatedDetectorOptions& options,
                                                    const World& world) {
  std::map<std::uint32_t, DetectableObject> objects;
  std::map<std::uint32_t, std::string> structure;
  for (const SceneObject& o : world.objects()) {
    if (o.detectable) {
      objects[o.instance_id] = DetectableObject{o.label, o.size_O_m};
    } else {
      structure[o.instance_id] = o.label;
    }
  }
  return Create(options, std::move(objects), std::move(structure));
}

std::vector<Detection> SimulatedDetector::Detect(const render::CameraFrame& f,
                                                 const render::PinholeModel& camera,
                                                 int camera_id, double timestamp_s,
                                                 std::uint64_t seed,
                                                 std::vector<SimulatedDetectionTrace>* trace) const {
  std::vector<Detection> out;
  if (trace != nullptr) trace->clear();
  const std::size_t pixels = static_cast<std::size_t>(std::max(0, f.width_px)) * std::max(0, f.height_px);
  const bool has_rgb = f.rgb.size() == 3 * pixels;
  if (pixels == 0 || f.instance_ids.size() != pixels || (!has_rgb && !f.rgb.empty())) return out;
  const bool has_depth = f.depth_m.size() == pixels;
  const SimulatedDetectorOptions& o = options_;

  std::vector<PixelStats> stats(ids_.size());
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint32_t id = f.instance_ids[i];
    if (id >= render::kInstanceIdCount || slot_of_id_[id] < 0) continue;
    PixelStats& s = stats[slot_of_id_[id]];
    const int x = static_cast<int>(i % f.width_px), y = static_cast<int>(i / f.width_px);
    const double l = has_rgb ? Luma(&f.rgb[3 * i]) : 128.0;
    ++s.count;
    s.x_min = std::min(s.x_min, x);
    s.x_max = std::max(s.x_max, x);
    s.y_min = std::min(s.y_min, y);
    s.y_max = std::max(s.y_max, y);
    s.luma_sum += l;
    if (has_rgb) s.rgb_sum += Eigen::Vector3d(f.rgb[3 * i], f.rgb[3 * i + 1], f.rgb[3 * i + 2]);
    s.luma_sq_sum += l * l;
    s.saturated += l >= o.saturated_luma;
    if (has_rgb && ((x ^ y) & 1) == 0) {  // half the pixels are plenty for a median
      const float response = NoiseResponse(f, x, y, id);
      if (response >= 0.0f) s.noise_responses.push_back(response);
    }
    if (has_depth && f.depth_m[i] > 0) {
      s.depth_sum_m += f.depth_m[i];
      ++s.depth_count;
    }
  }

  for (std::size_t slot = 0; slot < ids_.size(); ++slot) {
    const std::uint32_t id = ids_[slot];
    PixelStats& s = stats[slot];
    if (s.count == 0) continue;
    const DetectableObject& object = objects_.at(id);
    SimulatedDetectionTrace t;
    t.instance_id = id;
    t.visible_px = s.count;
    t.depth_m = s.depth_count > 0 ? s.depth_sum_m / s.depth_count : 0.0;
    // Occlusion: visible pixels against the area the whole object would cover at this
    // depth (its horizontal and vertical extents, about 70% of their rectangle).
    if (object.size_m.minCoeff() > 0 && t.depth_m > 0) {
      const double width_m = 0.5 * (object.size_m.x() + object.size_m.y());
      const double expected_px = 0.7 * camera.fx_px * camera.fy_px * width_m * object.size_m.z() /
                                 (t.depth_m * t.depth_m);
      t.occlusion = Clamp01(1.0 - s.count / std::max(expected_px, 1.0));
    }
    // Image quality in the box: brightness, glare (blown-out pixels), contrast with the
    // surroundings plus the object's own texture (not counting the noise), and noise.
    t.noise_levels = NoiseSigmaLevels(s.noise_responses);
    const double mean = s.luma_sum / s.count;
    const double variance = s.luma_sq_sum / s.count - mean * mean;
    const double luma_noise = kLumaOfChannelNoise * t.noise_levels;
    const double texture = std::sqrt(std::max(0.0, variance - luma_noise * luma_noise));
    const double contrast =
        has_rgb ? ColourContrast(s.rgb_sum / s.count, SurroundingColour(f, s, id)) + 0.5 * texture
                : o.good_contrast;
    const double q_dark = Clamp01((mean - o.black_luma) / (o.dark_luma - o.black_luma));
    const double q_glare = Clamp01(1.0 - (static_cast<double>(s.saturated) / s.count - 0.1) / 0.6);
    const double q_contrast = Clamp01(contrast / o.good_contrast);
    const double noise_ratio = t.noise_levels / o.noise_half_quality;
    const double q_noise = 1.0 / (1.0 + noise_ratio * noise_ratio);
    t.quality = has_rgb ? q_dark * q_glare * (0.2 + 0.8 * q_contrast) * q_noise : 1.0;
    const double distance_factor =
        Clamp01(1.0 - o.miss_per_m * std::max(0.0, t.depth_m - o.miss_start_distance_m));
    t.detect_probability = s.count < o.min_visible_px
                               ? 0.0
                               : (1.0 - o.miss_rate) * (1.0 - o.occlusion_miss_gain * t.occlusion) *
                                     distance_factor * t.quality;
    // Each object draws a fixed set from its own generator, so nothing another object
    // does (or whether it is in view) changes its detection.
    SeededRandom rng(MixBits(seed ^ MixBits(id)));
    const double u_detect = rng.Uniform();
    const std::array<double, 4> normal = {rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()};
    const std::array<double, 4> reach = {rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()};
    const double confidence_noise = rng.Normal();
    const double u_confuse = rng.Uniform();
    const double u_label = rng.Uniform();

    const EdgeCuts cuts = FindCuts(f, s, id, has_depth);
    t.truncated = cuts.border[0] || cuts.border[1] || cuts.border[2] || cuts.border[3];
    for (bool occluded : cuts.occluded) t.occluded_edges += occluded;
    t.visible_box = BoxPx{s.x_min - 0.5, s.y_min - 0.5, s.x_max + 0.5, s.y_max + 0.5};
    const double scale =
        (1.0 + 2.0 * (1.0 - t.quality)) * (1.0 + o.occluded_box_noise_gain * t.occlusion);
    t.box = ClipToImage(NoisyBox(t.visible_box, cuts, scale, t.occlusion, o, normal, reach),
                        f.width_px, f.height_px);
    t.iou = IoU(t.box, t.visible_box);

    const double smallness =
        Clamp01(1.0 - std::sqrt(static_cast<double>(s.count)) / o.small_object_side_px);
    t.label = object.label;
    t.confusion_probability = std::min(
        o.max_confusion_probability,
        confusion_.Rate(object.label) * o.confusion_scale *
            (1.0 + o.confusion_quality_gain * (1.0 - t.quality) +
             o.confusion_occlusion_gain * t.occlusion + o.confusion_small_gain * smallness));
    const bool confused = u_confuse < t.confusion_probability;
    t.reported_label = confused ? confusion_.Confuse(object.label, u_label) : object.label;

    const double localization = Clamp01((t.iou - 0.4) / 0.5);
    t.confidence = Clamp01(o.base_confidence * (0.4 + 0.6 * t.quality) * (1.0 - 0.5 * t.occlusion) *
                               (1.0 - o.small_confidence_loss * smallness) *
                               (1.0 - o.iou_confidence_weight * (1.0 - localization)) *
                               (confused ? o.confused_confidence_factor : 1.0) +
                           o.confidence_noise * confidence_noise);
    if (u_detect < t.detect_probability && t.confidence >= o.min_confidence && t.box.valid()) {
      out.push_back(Detection{t.reported_label, t.box, t.confidence, camera_id, timestamp_s});
      t.detected = true;
    }
    if (trace != nullptr) trace->push_back(t);
  }

  // False positives, from their own generator: boxed with the detector's edge noise
  // (as for a clear object of that size), confidences below those of true detections.
  SeededRandom rng(MixBits(seed ^ MixBits(render::kInstanceIdCount)));
  const int count = Poisson(o.false_positive_rate, rng);
  for (const FalsePositive& fp :
       false_positives_.Sample(f, count, o.random_false_positive_share, o.min_visible_px, rng)) {
    const std::array<double, 4> normal = {rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()};
    const double confidence =
        o.min_confidence + rng.Uniform() * (o.false_positive_max_confidence - o.min_confidence);
    const BoxPx box =
        ClipToImage(NoisyBox(fp.box, EdgeCuts{}, 1.0, 0.0, o, normal, {}), f.width_px, f.height_px);
    if (box.valid()) out.push_back(Detection{fp.label, box, confidence, camera_id, timestamp_s});
  }
  return out;
}

}  // namespace vireloc::sim
