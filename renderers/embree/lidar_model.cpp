#include "renderers/embree/lidar_model.hpp"

#include <cmath>
#include <sstream>

#include "vireloc/units.hpp"

namespace vireloc::render {
namespace {

constexpr double kDegToRad = kPi / 180.0;

std::string Broken(const std::string& field, double value, const std::string& rule) {
  std::ostringstream out;
  out << "lidar." << field << " = " << value << ": " << rule;
  return out.str();
}

}  // namespace

LidarModel LidarModel::Planar(double fov_deg, double step_deg, double min_range_m,
                              double max_range_m) {
  LidarModel model;
  model.elevations_rad = {0.0};
  model.azimuth_step_rad = step_deg * kDegToRad;
  model.azimuth_count = step_deg > 0.0 ? static_cast<int>(std::lround(fov_deg / step_deg)) : 0;
  // A full circle must not repeat its first ray; a partial fan includes both edges.
  const bool full_circle = std::abs(fov_deg - 360.0) < 1e-9;
  if (!full_circle) model.azimuth_count += 1;
  model.azimuth_start_rad = -0.5 * fov_deg * kDegToRad;
  model.min_range_m = min_range_m;
  model.max_range_m = max_range_m;
  return model;
}

LidarModel LidarModel::MultiBeam(int ring_count, double min_elevation_deg,
                                 double max_elevation_deg, double azimuth_step_deg,
                                 double min_range_m, double max_range_m) {
  LidarModel model;
  model.elevations_rad.clear();
  for (int ring = 0; ring < ring_count; ++ring) {
    const double fraction = ring_count > 1 ? static_cast<double>(ring) / (ring_count - 1) : 0.5;
    const double elevation_deg =
        min_elevation_deg + fraction * (max_elevation_deg - min_elevation_deg);
    model.elevations_rad.push_back(elevation_deg * kDegToRad);
  }
  model.azimuth_start_rad = -kPi;
  model.azimuth_step_rad = azimuth_step_deg * kDegToRad;
  model.azimuth_count =
      azimuth_step_deg > 0.0 ? static_cast<int>(std::lround(360.0 / azimuth_step_deg)) : 0;
  model.min_range_m = min_range_m;
  model.max_range_m = max_range_m;
  return model;
}

std::string LidarModel::Validate() const {
  if (elevations_rad.empty()) return "lidar.elevations_rad: empty: needs at least one ring";
  for (double elevation_rad : elevations_rad) {
    if (!std::isfinite(elevation_rad) || std::abs(elevation_rad) >= 0.5 * kPi) {
      return Broken("elevations_rad", elevation_rad, "must be finite and in (-pi/2, pi/2)");
    }
  }
  if (!std::isfinite(azimuth_start_rad)) {
    return Broken("azimuth_start_rad", azimuth_start_rad, "must be finite");
  }
  if (!(azimuth_step_rad > 0.0) || !std::isfinite(azimuth_step_rad)) {
    return Broken("azimuth_step_rad", azimuth_step_rad, "must be finite and > 0");
  }
  if (azimuth_count < 1) return Broken("azimuth_count", azimuth_count, "must be >= 1");
  if (static_cast<long long>(azimuth_count) * RingCount() > 50'000'000LL) {
    return Broken("azimuth_count", azimuth_count, "rings x azimuths must be <= 5e7 rays");
  }
  if (!(min_range_m >= 0.0) || !std::isfinite(min_range_m)) {
    return Broken("min_range_m", min_range_m, "must be finite and >= 0");
  }
  if (!(max_range_m > min_range_m) || !std::isfinite(max_range_m)) {
    return Broken("max_range_m", max_range_m, "must be finite and > min_range_m");
  }
  if (!(range_noise_sigma_m >= 0.0) || !std::isfinite(range_noise_sigma_m)) {
    return Broken("range_noise_sigma_m", range_noise_sigma_m, "must be finite and >= 0");
  }
  if (!(dropout_probability >= 0.0 && dropout_probability <= 1.0)) {
    return Broken("dropout_probability", dropout_probability, "must be in [0, 1]");
  }
  return {};
}

Eigen::Vector3d LidarModel::RayDirection_L(int ray_index) const {
  const int ring = ray_index / azimuth_count;
  const int column = ray_index % azimuth_count;
  const double elevation_rad = elevations_rad[ring];
  const double azimuth_rad = azimuth_start_rad + column * azimuth_step_rad;
  const double horizontal = std::cos(elevation_rad);
  return {horizontal * std::cos(azimuth_rad), horizontal * std::sin(azimuth_rad),
          std::sin(elevation_rad)};
}

int LidarScan::ReturnCount() const {
  int count = 0;
  for (float range_m : ranges_m) count += std::isfinite(range_m) ? 1 : 0;
  return count;
}

bool LidarScan::HasReturn(int ray_index) const {
  return std::isfinite(ranges_m[static_cast<std::size_t>(ray_index)]);
}

}  // namespace vireloc::render
