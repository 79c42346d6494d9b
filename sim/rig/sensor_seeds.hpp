// Where every random number of a simulated frame comes from. A sensor's noise seed
// is a pure function of (scenario seed, frame index, stream), so a frame renders the
// same whether it is the first or the thousandth of a run, alone or in parallel,
// and adding a sensor to the rig does not change the others' noise.
#pragma once

#include <cmath>
#include <cstdint>

namespace vireloc::sim {

// Streams: sensor i of a rig uses stream i (cameras first, then LiDARs, as in
// SensorRig::CameraSensorIndex / LidarSensorIndex); the primary-SLAM pose noise
// uses kSlamPoseStream, its drift kSlamDriftStream.
inline constexpr std::uint64_t kSlamPoseStream = 0xFFFF'0001ULL;
// The primary SLAM's drift (a random walk along the mapping path) has its own stream.
inline constexpr std::uint64_t kSlamDriftStream = 0xFFFF'0002ULL;
// The simulated detector of camera i draws from its own stream, so detections do
// not reuse the camera's image-noise seed.
constexpr std::uint64_t DetectorStream(std::uint64_t camera_sensor_index) {
  return 0x1'0000ULL + camera_sensor_index;
}

// SplitMix64's finalizer: a bijective mix with good avalanche, so neighbouring
// inputs give unrelated outputs.
constexpr std::uint64_t MixBits(std::uint64_t x) {
  x += 0x9E37'79B9'7F4A'7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58'476D'1CE4'E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D0'49BB'1331'11EBULL;
  return x ^ (x >> 31);
}

constexpr std::uint64_t DeriveSeed(std::uint64_t scenario_seed, std::uint64_t frame_index,
                                   std::uint64_t stream) {
  return MixBits(MixBits(MixBits(scenario_seed) ^ frame_index) ^ stream);
}

// A small generator with a fully specified output (std:: distributions differ
// between standard libraries), for the harness's own noise.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}

  std::uint64_t NextBits() {
    state_ += 0x9E37'79B9'7F4A'7C15ULL;
    return MixBits(state_);
  }
  // Uniform in (0, 1): never exactly 0, so log() below is safe.
  double Uniform() { return (static_cast<double>(NextBits() >> 11) + 0.5) * 0x1.0p-53; }
  // Standard normal by Box-Muller (one of the pair; simplicity over speed).
  double Normal() {
    constexpr double kTwoPi = 6.283185307179586476925;
    const double u1 = Uniform();
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace vireloc::sim
