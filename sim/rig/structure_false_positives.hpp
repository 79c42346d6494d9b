// StructureFalsePositives: where the simulated detector's false positives come from.
// A real detector's background errors are rarely boxes on empty wall: they sit on
// things that look like objects, a framed poster read as a TV or whiteboard, a door
// or a square pillar read as a wardrobe or a cabinet, a pillar or a pole read as a
// person (Hoiem et al. 2012 and TIDE, Bolya et al. 2020, count such boxes, with IoU
// below 0.1 to every object, as background errors). So most false positives here are
// drawn on a visible segment of real, non-detectable structure from the instance-id
// pass, labelled by what that kind of structure is plausibly taken for; a small share
// stay pure random rectangles.
//
// Structure kinds are the World's labels of non-detectable instances (see
// LureOf). Boxes come out before the detector's box noise, which the detector adds;
// confidences are the detector's business too.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "renderers/common/camera_frame.hpp"
#include "renderers/common/scene_geometry.hpp"
#include "sim/rig/sensor_seeds.hpp"
#include "vireloc/detection.hpp"

namespace vireloc::sim {

// What a kind of structure can be taken for, and how readily.
struct StructureLure {
  double weight = 1.0;  // relative chance that a false positive picks a segment of this kind
  std::vector<std::string> labels;  // plausible labels; empty: any label the detector knows
};

// The lure of a structural kind:
//   poster, window          3    whiteboard, tv, picture, monitor
//   door                    3    wardrobe, cabinet, fridge
//   pillar                  2    person, cabinet, fridge, wardrobe
//   street_light            2    person, tree, traffic_light
//   building                1    truck, van, cabinet
//   lamp                    0.5  tv, monitor
//   wall                    0.5  door, cabinet, wardrobe, whiteboard
//   floor, ceiling, road    0    (never: nothing object-like to box)
//   anything else           1    any label the detector knows
StructureLure LureOf(const std::string& kind);

struct FalsePositive {
  std::string label;
  BoxPx box;                                        // before the detector's box noise
  std::uint32_t instance_id = render::kNoInstance;  // structure it sits on; 0: a random rectangle
};

class StructureFalsePositives {
 public:
  StructureFalsePositives() = default;
  // `kinds`: the structural kind of non-detectable ids (ids in neither map count as
  // "anything else"); `detectable`: ids of detectable objects, never used as structure;
  // `labels`: the labels the detector knows (its map's vocabulary).
  StructureFalsePositives(std::map<std::uint32_t, std::string> kinds,
                          const std::vector<std::uint32_t>& detectable,
                          std::vector<std::string> labels);

  // `count` false positives in `frame`. Each is a random rectangle with a random known
  // label with probability `random_share`, or when no structure segment of at least
  // `min_visible_px` pixels and a non-zero lure is visible; otherwise it boxes a
  // segment picked by lure weight: the whole segment when it is object-sized, else an
  // object-sized part of it around one of its pixels. The label is a uniformly drawn
  // plausible label the detector knows, or the first plausible label when it knows
  // none (a real detector still reports it; a map without that label ignores it).
  std::vector<FalsePositive> Sample(const render::CameraFrame& frame, int count,
                                    double random_share, double min_visible_px,
                                    SeededRandom& rng) const;

 private:
  std::map<std::uint32_t, std::string> kinds_;
  std::vector<bool> detectable_;     // by instance id
  std::vector<std::string> labels_;  // sorted, distinct
};

}  // namespace vireloc::sim
