#include "sim/rig/structure_false_positives.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

namespace vireloc::sim {
namespace {

struct Segment {
  std::uint32_t id = render::kNoInstance;
  int count = 0;
  int x_min = INT_MAX, y_min = INT_MAX, x_max = -1, y_max = -1;
  double weight = 0.0;
};

std::size_t Pick(std::size_t n, double u) {
  return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
}

// The size range of the old uniform false positives, anywhere in the image.
BoxPx RandomRectangle(const render::CameraFrame& f, SeededRandom& rng) {
  const double w = 20 + 120 * rng.Uniform(), h = 20 + 120 * rng.Uniform();
  const double x = rng.Uniform() * std::max(0.0, f.width_px - w);
  const double y = rng.Uniform() * std::max(0.0, f.height_px - h);
  return BoxPx{x - 0.5, y - 0.5, x + w - 0.5, y + h - 0.5};
}

// Column and row of the `rank`-th pixel (row-major) of instance `id`.
std::pair<int, int> NthPixel(const render::CameraFrame& f, std::uint32_t id, std::size_t rank) {
  for (std::size_t i = 0; i < f.instance_ids.size(); ++i) {
    if (f.instance_ids[i] == id && rank-- == 0) {
      return {static_cast<int>(i % f.width_px), static_cast<int>(i / f.width_px)};
    }
  }
  return {0, 0};  // unreachable: rank < the segment's pixel count
}

// A segment no larger than an object close up is boxed whole, as a detector boxes a
// poster or a door; a larger one (a wall, a pillar filling the view) gives an
// object-sized part, 15-45 % of the image height tall with an aspect of 1:2 to 2:1,
// around one of its pixels and inside its extent.
BoxPx SegmentBox(const render::CameraFrame& f, const Segment& s, SeededRandom& rng) {
  const BoxPx whole{s.x_min - 0.5, s.y_min - 0.5, s.x_max + 0.5, s.y_max + 0.5};
  const double tall = f.height_px * (0.15 + 0.3 * rng.Uniform());
  const double aspect = std::exp(std::log(2.0) * (2.0 * rng.Uniform() - 1.0));
  const double u_anchor = rng.Uniform();
  if (whole.width_px() <= 0.6 * f.width_px && whole.height_px() <= 0.6 * f.height_px) return whole;
  const double h = std::min(whole.height_px(), tall);
  const double w = std::min(whole.width_px(), h * aspect);
  const auto [x, y] = NthPixel(f, s.id, Pick(static_cast<std::size_t>(s.count), u_anchor));
  const double x0 = std::clamp(x - 0.5 * w, whole.x_min_px, whole.x_max_px - w);
  const double y0 = std::clamp(y - 0.5 * h, whole.y_min_px, whole.y_max_px - h);
  return BoxPx{x0, y0, x0 + w, y0 + h};
}

}  // namespace

StructureLure LureOf(const std::string& kind) {
  static const std::map<std::string, StructureLure> kLures = {
      {"poster", {3.0, {"whiteboard", "tv", "picture", "monitor"}}},
      {"window", {3.0, {"whiteboard", "tv", "picture", "monitor"}}},
      {"door", {3.0, {"wardrobe", "cabinet", "fridge"}}},
      {"pillar", {2.0, {"person", "cabinet", "fridge", "wardrobe"}}},
      {"street_light", {2.0, {"person", "tree", "traffic_light"}}},
      {"building", {1.0, {"truck", "van", "cabinet"}}},
      {"lamp", {0.5, {"tv", "monitor"}}},
      {"wall", {0.5, {"door", "cabinet", "wardrobe", "whiteboard"}}},
      {"floor", {0.0, {}}},
      {"ceiling", {0.0, {}}},
      {"road", {0.0, {}}},
  };
  const auto it = kLures.find(kind);
  return it != kLures.end() ? it->second : StructureLure{1.0, {}};
}

StructureFalsePositives::StructureFalsePositives(std::map<std::uint32_t, std::string> kinds,
                                                 const std::vector<std::uint32_t>& detectable,
                                                 std::vector<std::string> labels)
    : kinds_(std::move(kinds)),
      detectable_(render::kInstanceIdCount, false),
      labels_(std::move(labels)) {
  for (std::uint32_t id : detectable) {
    if (id < render::kInstanceIdCount) detectable_[id] = true;
  }
  std::sort(labels_.begin(), labels_.end());
  labels_.erase(std::unique(labels_.begin(), labels_.end()), labels_.end());
}

std::vector<FalsePositive> StructureFalsePositives::Sample(const render::CameraFrame& f, int count,
                                                           double random_share,
                                                           double min_visible_px,
                                                           SeededRandom& rng) const {
  std::vector<FalsePositive> out;
  if (count <= 0 || labels_.empty()) return out;
  // Only frames that get a false positive pay for this pass.
  std::vector<int> slot(render::kInstanceIdCount, -1);
  std::vector<Segment> segments;
  for (std::size_t i = 0; i < f.instance_ids.size(); ++i) {
    const std::uint32_t id = f.instance_ids[i];
    if (id == render::kNoInstance || id >= render::kInstanceIdCount || detectable_[id]) continue;
    if (slot[id] < 0) {
      slot[id] = static_cast<int>(segments.size());
      segments.push_back(Segment{id});
    }
    Segment& s = segments[slot[id]];
    const int x = static_cast<int>(i % f.width_px), y = static_cast<int>(i / f.width_px);
    ++s.count;
    s.x_min = std::min(s.x_min, x);
    s.x_max = std::max(s.x_max, x);
    s.y_min = std::min(s.y_min, y);
    s.y_max = std::max(s.y_max, y);
  }
  double total_weight = 0.0;
  std::vector<Segment> lures;
  for (Segment& s : segments) {
    const auto kind = kinds_.find(s.id);
    s.weight = LureOf(kind != kinds_.end() ? kind->second : std::string()).weight;
    if (s.count >= min_visible_px && s.weight > 0.0) {
      total_weight += s.weight;
      lures.push_back(s);
    }
  }
  for (int k = 0; k < count; ++k) {
    const bool random = rng.Uniform() < random_share || lures.empty();
    double pick = rng.Uniform() * total_weight;
    const double u_label = rng.Uniform();
    if (random) {
      out.push_back(FalsePositive{labels_[Pick(labels_.size(), u_label)], RandomRectangle(f, rng),
                                  render::kNoInstance});
      continue;
    }
    std::size_t chosen = 0;
    while (chosen + 1 < lures.size() && pick >= lures[chosen].weight)
      pick -= lures[chosen++].weight;
    const Segment& s = lures[chosen];
    const auto kind = kinds_.find(s.id);
    const StructureLure lure = LureOf(kind != kinds_.end() ? kind->second : std::string());
    std::vector<const std::string*> known;
    for (const std::string& label : lure.labels) {
      if (std::binary_search(labels_.begin(), labels_.end(), label)) known.push_back(&label);
    }
    const std::string& label = lure.labels.empty() ? labels_[Pick(labels_.size(), u_label)]
                               : known.empty()     ? lure.labels.front()
                                                   : *known[Pick(known.size(), u_label)];
    out.push_back(FalsePositive{label, SegmentBox(f, s, rng), s.id});
  }
  return out;
}

}  // namespace vireloc::sim
