#include "sim/rig/auto_exposure.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/rig/luma.hpp"

namespace vireloc::sim {
namespace {

constexpr double kMaxStep = 8.0;  // per frame: a dark first frame is not read as pitch black

double Linear(double level, double gamma) {
  return std::pow(std::clamp(level, 0.0, 255.0) / 255.0, gamma);
}

double TargetLinear(const AutoExposureOptions& o, double compensation) {
  return std::min(Linear(o.target_level, o.gamma) * compensation, Linear(250.0, o.gamma));
}

bool UsableCompensation(double compensation) {
  return std::isfinite(compensation) && compensation > 0.0;
}

}  // namespace

FieldRule InvalidField(const AutoExposureOptions& o) {
  if (!(o.target_level >= 10.0 && o.target_level <= 240.0))
    return {"target_level", "must be in [10, 240]", o.target_level};
  if (!(o.min_exposure > 0.0 && o.min_exposure <= 1.0))
    return {"min_exposure", "must be in (0, 1]", o.min_exposure};
  if (!(o.max_exposure >= 1.0 && o.max_exposure <= 64.0))
    return {"max_exposure", "must be in [1, 64]", o.max_exposure};
  if (!(o.max_gain >= 1.0 && o.max_gain <= 256.0))
    return {"max_gain", "must be in [1, 256]", o.max_gain};
  if (!(o.gamma >= 1.0 && o.gamma <= 3.0)) return {"gamma", "must be in [1, 3]", o.gamma};
  return {};
}

Status Validate(const AutoExposureOptions& o) {
  const FieldRule bad = InvalidField(o);
  if (bad.field.empty()) return Status::Ok();
  std::ostringstream m;
  m << "auto_exposure." << bad.field << " = " << bad.value << ": " << bad.rule;
  return Status::Error(m.str());
}

double MeteredLevel(const std::vector<std::uint8_t>& rgb, int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0 ||
      rgb.size() != 3u * static_cast<std::size_t>(width_px) * height_px) {
    return 0.0;
  }
  double sum = 0.0;
  std::size_t n = 0;
  for (int y = 2; y < height_px; y += 4) {
    for (int x = 2; x < width_px; x += 4) {
      sum += Luma(&rgb[3 * (static_cast<std::size_t>(y) * width_px + x)]);
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

ExposureSetting NextExposure(const ExposureSetting& current, double metered_level,
                             const AutoExposureOptions& o, double compensation) {
  // Unclipped pixels are linear in exposure x gain, so the step is the ratio of
  // linear brightnesses; clipping makes it an underestimate, the next frame corrects.
  if (!UsableCompensation(compensation)) return current;
  const double measured = std::max(Linear(metered_level, o.gamma), 1e-6);
  const double step =
      std::clamp(TargetLinear(o, compensation) / measured, 1.0 / kMaxStep, kMaxStep);
  const double total = std::clamp(current.exposure * current.gain * step, o.min_exposure,
                                  o.max_exposure * o.max_gain);
  ExposureSetting next;
  next.exposure = std::clamp(total, o.min_exposure, o.max_exposure);
  next.gain = std::clamp(total / next.exposure, 1.0, o.max_gain);
  return next;
}

bool ExposureSettled(const ExposureSetting& current, double metered_level,
                     const AutoExposureOptions& o, double compensation) {
  if (!UsableCompensation(compensation)) return true;
  const double ratio = Linear(metered_level, o.gamma) / TargetLinear(o, compensation);
  if (std::abs(ratio - 1.0) <= 0.05) return true;
  const bool at_max = current.exposure >= o.max_exposure && current.gain >= o.max_gain;
  const bool at_min = current.exposure <= o.min_exposure && current.gain <= 1.0;
  return (ratio < 1.0 && at_max) || (ratio > 1.0 && at_min);
}

}  // namespace vireloc::sim
