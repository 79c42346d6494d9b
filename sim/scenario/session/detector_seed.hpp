// The simulated detector's seed for each (frame, camera), so detections are
// reproducible frame by frame and independent of the sensors' own noise.
#pragma once

#include <cstdint>

#include "sim/rig/sensor_seeds.hpp"

namespace vireloc::sim {

// A stream per camera, apart from the sensors' own streams.
inline std::uint64_t DetectorSeed(std::uint64_t scenario_seed, std::uint64_t frame_index,
                                  int camera_index) {
  constexpr std::uint64_t kDetectorStreamBase = 0xDE7E'0000ULL;
  return DeriveSeed(scenario_seed, frame_index,
                    kDetectorStreamBase + static_cast<std::uint64_t>(camera_index));
}

}  // namespace vireloc::sim
