// A camera's auto-exposure: the controller that brings every frame to a target
// brightness, first with the exposure time (no noise cost) up to its limit, then
// with analog gain (which amplifies the noise of the few electrons collected, see
// render::Lighting). This is what a robot's camera does at dusk, and why a dark
// scene shows up as a normally bright but noisy image rather than a black one.
//
// It meters the mean luma of the frame it just produced (average metering) and
// steps towards the target; at the 2-3 Hz the scenarios capture, a real camera
// running at 30 Hz has long settled, so one full step per captured frame is the
// stand-in. A rig keeps one state per camera (sensor_rig.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc::sim {

struct AutoExposureOptions {
  bool enabled = true;
  double target_level = 118.0;       // mean luma (0-255) to reach: 18 % grey through gamma 2.2
  double min_exposure = 1.0 / 64.0;  // relative to the scene's reference exposure 1
  double max_exposure = 4.0;         // e.g. 8 ms at 1 -> 33 ms, the frame time at 30 fps
  double max_gain = 16.0;            // 24 dB analog gain
  double gamma = 2.2;                // the camera's tone curve (OsmesaCameraOptions::output_gamma)
};

// Range checks. InvalidField gives the first bad field's name and its rule ("" when
// all are good), for config readers; Validate says it as "auto_exposure.<field> =
// <value>: <rule>".
struct FieldRule {
  std::string field, rule;
  double value = 0.0;
};
FieldRule InvalidField(const AutoExposureOptions& options);
Status Validate(const AutoExposureOptions& options);

struct ExposureSetting {
  double exposure = 1.0;
  double gain = 1.0;
};

// Mean luma (0-255) of an interleaved RGB8 image, on a 4-pixel grid; 0 when empty.
double MeteredLevel(const std::vector<std::uint8_t>& rgb, int width_px, int height_px);

// The setting for the next frame after `current` gave `metered_level`, aiming at
// the options' target times `compensation` (exposure compensation, a factor on the
// target's linear brightness: 2 = one stop brighter). Exposure first, then gain.
// A compensation that is not a finite positive number leaves the setting as it is.
ExposureSetting NextExposure(const ExposureSetting& current, double metered_level,
                             const AutoExposureOptions& options, double compensation = 1.0);

// True when `metered_level` is within 5 % (linear) of the compensated target, or
// the setting is at the limit that stops it getting closer.
bool ExposureSettled(const ExposureSetting& current, double metered_level,
                     const AutoExposureOptions& options, double compensation = 1.0);

}  // namespace vireloc::sim
