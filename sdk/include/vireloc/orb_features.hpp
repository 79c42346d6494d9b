// ORB point features as the SDK stores them: 256-bit binary descriptors and compact
// keypoints, and the extractor that turns a camera image into them (OpenCV's ORB
// inside; no OpenCV type appears here). Matching and bag-of-words live elsewhere
// (vocabulary.hpp, point_relocalizer.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vireloc/image.hpp"
#include "vireloc/status.hpp"

namespace vireloc {

// A 256-bit ORB descriptor as four 64-bit words (byte i of OpenCV's descriptor is
// byte i of this array in little-endian order).
using OrbDescriptor = std::array<std::uint64_t, 4>;

// A detected keypoint, 16 bytes: position in pixels of the full-resolution image,
// orientation in degrees [0, 360) as ORB computes it, and the pyramid level.
struct Keypoint {
  float x_px = 0;
  float y_px = 0;
  float angle_deg = 0;
  std::int32_t octave = 0;
};

// Options of the ORB extractor. OpenCV's default FAST threshold (20) finds only about
// half the requested features on ordinary indoor frames; 7 reaches ~1000 on 640x480.
struct OrbOptions {
  int feature_count = 1000;   // features kept per image, > 0
  double scale_factor = 1.2;  // pyramid scale between levels, in (1, 2]
  int pyramid_levels = 8;     // in [1, 16]
  int fast_threshold = 7;     // FAST intensity threshold, in [1, 255]
  int edge_threshold_px = 19; // border without features, in [1, 255]; >= patch radius
};

// "orb.feature_count = 0: must be > 0" style message, or Ok.
Status ValidateOrbOptions(const OrbOptions& options);

// Keypoints and descriptors of one image; keypoints[i] goes with descriptors[i].
struct OrbFeatures {
  std::vector<Keypoint> keypoints;
  std::vector<OrbDescriptor> descriptors;
};

// Detects and describes ORB features of `image` (any PixelFormat; colour is
// converted to grey). Fails on an empty or malformed view or invalid options; a
// textureless image is not an error, it returns few or no features.
// Thread-safe: no shared state.
Result<OrbFeatures> ExtractOrbFeatures(const ImageView& image, const OrbOptions& options);

}  // namespace vireloc
