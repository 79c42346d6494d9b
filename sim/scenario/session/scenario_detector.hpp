// The simulated object detector as a scenario configures it (detector noise), and
// the seed of each (frame, camera) so detections are reproducible frame by frame.
#pragma once

#include <cstdint>

#include "sim/rig/sensor_seeds.hpp"
#include "sim/rig/simulated_detector.hpp"
#include "sim/scenario/spec/scenario_spec.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {

inline Result<SimulatedDetector> MakeScenarioDetector(const DetectorNoiseSpec& noise, const World& world) {
  SimulatedDetectorOptions options;
  options.box_jitter_px = noise.box_noise_px;
  options.base_miss_rate = noise.miss_rate;
  options.false_positives_per_frame = noise.false_positive_rate;
  options.min_visible_px = noise.min_visible_px;
  options.miss_start_distance_m = noise.miss_start_distance_m;
  options.miss_per_m = noise.miss_per_m;
  return SimulatedDetector::Create(options, world);
}

// A stream per camera, apart from the sensors' own streams.
inline std::uint64_t DetectorSeed(std::uint64_t scenario_seed, std::uint64_t frame_index, int camera_index) {
  constexpr std::uint64_t kDetectorStreamBase = 0xDE7E'0000ULL;
  return DeriveSeed(scenario_seed, frame_index, kDetectorStreamBase + static_cast<std::uint64_t>(camera_index));
}

}  // namespace vireloc::sim
