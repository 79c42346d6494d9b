// SimulatedDetector: one pass over the id image gathers per-object pixel statistics,
// a second look at each object's box surroundings gives its contrast; the noise
// model then turns visibility and image quality into detections.
#include "sim/rig/simulated_detector.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "sim/rig/luma.hpp"
#include "sim/rig/sensor_seeds.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {
namespace {

constexpr std::size_t kIdSpace = 65536;  // instance ids are 16-bit (scene_geometry.hpp)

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

int Poisson(double mean, SeededRandom& rng) {
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.Uniform(); p > limit && k < 1000; p *= rng.Uniform()) ++k;
  return k;
}

}  // namespace

Status Validate(const SimulatedDetectorOptions& o) {
  if (!(o.min_visible_px >= 1)) return RangeError("min_visible_px", o.min_visible_px, "must be >= 1");
  if (!(o.miss_rate >= 0 && o.miss_rate <= 1))
    return RangeError("miss_rate", o.miss_rate, "must be in [0, 1]");
  if (!(o.occlusion_miss_gain >= 0 && o.occlusion_miss_gain <= 1))
    return RangeError("occlusion_miss_gain", o.occlusion_miss_gain, "must be in [0, 1]");
  if (!(o.miss_start_distance_m >= 0))
    return RangeError("miss_start_distance_m", o.miss_start_distance_m, "must be >= 0");
  if (!(o.miss_per_m >= 0)) return RangeError("miss_per_m", o.miss_per_m, "must be >= 0");
  if (!(o.box_noise_px >= 0)) return RangeError("box_noise_px", o.box_noise_px, "must be >= 0");
  if (!(o.false_positive_rate >= 0 && o.false_positive_rate <= 20))
    return RangeError("false_positive_rate", o.false_positive_rate, "must be in [0, 20]");
  if (!(o.base_confidence > 0 && o.base_confidence <= 1))
    return RangeError("base_confidence", o.base_confidence, "must be in (0, 1]");
  if (!(o.confidence_noise >= 0)) return RangeError("confidence_noise", o.confidence_noise, "must be >= 0");
  if (!(o.min_confidence >= 0 && o.min_confidence < 1))
    return RangeError("min_confidence", o.min_confidence, "must be in [0, 1)");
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
                                     std::map<std::uint32_t, DetectableObject> objects)
    : options_(options), objects_(std::move(objects)) {
  std::set<std::string> labels;
  for (const auto& [id, o] : objects_) labels.insert(o.label);
  labels_.assign(labels.begin(), labels.end());
  slot_of_id_.assign(kIdSpace, -1);
  for (const auto& [id, o] : objects_) {
    slot_of_id_[id] = static_cast<int>(ids_.size());
    ids_.push_back(id);
  }
}

Result<SimulatedDetector> SimulatedDetector::Create(
    const SimulatedDetectorOptions& options, std::map<std::uint32_t, DetectableObject> objects) {
  if (Status s = Validate(options); !s) return s;
  for (const auto& [id, o] : objects) {
    if (id == render::kNoInstance || id >= kIdSpace) {
      return Status::Error("SimulatedDetector: instance id " + std::to_string(id) +
                           " must be in [1, 65535]");
    }
    if (o.label.empty()) {
      return Status::Error("SimulatedDetector: instance id " + std::to_string(id) + " has no label");
    }
  }
  return SimulatedDetector(options, std::move(objects));
}

Result<SimulatedDetector> SimulatedDetector::Create(const SimulatedDetectorOptions& options,
                                                    const World& world) {
  std::map<std::uint32_t, DetectableObject> objects;
  for (const SceneObject& o : world.objects()) {
    if (o.detectable) objects[o.instance_id] = DetectableObject{o.label, o.size_O_m};
  }
  return Create(options, std::move(objects));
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
    if (id >= kIdSpace || slot_of_id_[id] < 0) continue;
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

  SeededRandom rng(seed);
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
    // Fixed draws per object keep the stream aligned whatever happens to the others.
    const double u = rng.Uniform();
    const double sigma_px = o.box_noise_px * (1.0 + 2.0 * (1.0 - t.quality));
    const double jitter[4] = {rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()};
    const double confidence_noise = rng.Normal();
    const double confidence =
        Clamp01(o.base_confidence * (0.4 + 0.6 * t.quality) * (1.0 - 0.5 * t.occlusion) +
                o.confidence_noise * confidence_noise);
    if (u < t.detect_probability && confidence >= o.min_confidence) {
      const BoxPx box = ClipToImage(BoxPx{s.x_min - 0.5 + sigma_px * jitter[0], s.y_min - 0.5 + sigma_px * jitter[1],
                                          s.x_max + 0.5 + sigma_px * jitter[2], s.y_max + 0.5 + sigma_px * jitter[3]},
                                    f.width_px, f.height_px);
      if (box.valid()) {
        out.push_back(Detection{object.label, box, confidence, camera_id, timestamp_s});
        t.detected = true;
      }
    }
    if (trace != nullptr) trace->push_back(t);
  }

  // False positives: a random label at a random place, with a weak confidence.
  if (!labels_.empty()) {
    const int count = Poisson(o.false_positive_rate, rng);
    for (int k = 0; k < count; ++k) {
      const std::string& label = labels_[std::min(labels_.size() - 1,
                                                  static_cast<std::size_t>(rng.Uniform() * labels_.size()))];
      const double w = 20 + 120 * rng.Uniform(), h = 20 + 120 * rng.Uniform();
      const double x = rng.Uniform() * (f.width_px - w), y = rng.Uniform() * (f.height_px - h);
      const double confidence = o.min_confidence + rng.Uniform() * std::max(0.0, 0.6 - o.min_confidence);
      const BoxPx box = ClipToImage(BoxPx{x, y, x + w, y + h}, f.width_px, f.height_px);
      if (box.valid()) out.push_back(Detection{label, box, confidence, camera_id, timestamp_s});
    }
  }
  return out;
}

}  // namespace vireloc::sim
