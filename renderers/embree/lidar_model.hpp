// What a simulated LiDAR is (its beam pattern, range limits and error model) and
// what one scan returns. Plain data, no Embree types: the rig, the CLI and the
// primary-localizer stand-in read these; EmbreeLidar (embree_lidar.hpp) fills them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vireloc::render {

// A LiDAR in its own frame L (x forward, y left, z up). Rays leave L's origin in
// rings: one ring per elevation angle, each swept over the same azimuths.
// Azimuth is measured about +z from +x (counter-clockwise seen from above, so +y is
// +90 deg); elevation is positive above the x-y plane. A 2D planar scanner is one
// ring at elevation 0.
struct LidarModel {
  std::vector<double> elevations_rad{0.0};  // one per ring, any order
  double azimuth_start_rad = -3.14159265358979323846;  // first ray of every ring
  double azimuth_step_rad = 0.25 * 3.14159265358979323846 / 180.0;
  int azimuth_count = 1440;  // rays per ring
  double min_range_m = 0.1;  // returns closer than this are dropped (sensor blind zone)
  double max_range_m = 30.0;  // nothing beyond this is returned
  double range_noise_sigma_m = 0.0;  // Gaussian noise added along the ray
  double dropout_probability = 0.0;  // chance a ray that hit something returns nothing

  int RingCount() const { return static_cast<int>(elevations_rad.size()); }
  int RayCount() const { return RingCount() * azimuth_count; }

  // A 2D planar scanner centred on +x: fov_deg wide, one ray per step_deg.
  // Planar(360, 0.25, 0.1, 30) is a 1440-ray full-circle scanner.
  static LidarModel Planar(double fov_deg, double step_deg, double min_range_m,
                           double max_range_m);
  // A spinning multi-beam scanner: `ring_count` rings spread evenly from
  // min_elevation_deg to max_elevation_deg, a full 360 deg sweep with
  // azimuth_step_deg between rays (e.g. 32 rings, -25..15 deg, 0.2 deg = 32 x 1800).
  static LidarModel MultiBeam(int ring_count, double min_elevation_deg, double max_elevation_deg,
                              double azimuth_step_deg, double min_range_m, double max_range_m);

  // Empty when valid; otherwise "lidar.<field> = <value>: <rule>" for the first
  // broken rule.
  std::string Validate() const;

  // Unit direction of ray `ray_index` in L (see LidarScan for the ray order).
  Eigen::Vector3d RayDirection_L(int ray_index) const;
};

// One scan. Ray i belongs to ring i / azimuth_count and azimuth i % azimuth_count
// (ring-major, rings in the model's elevations order). Every vector has RayCount
// entries; a ray without a return has range NaN, point NaN and instance id 0.
struct LidarScan {
  int ring_count = 0;
  int azimuth_count = 0;
  std::vector<float> ranges_m;            // along the ray, from L's origin
  std::vector<Eigen::Vector3f> points_L;  // the return in the sensor frame L
  std::vector<std::uint32_t> instance_ids;  // Mesh::instance_id of the hit, kNoInstance = none

  int RayCount() const { return static_cast<int>(ranges_m.size()); }
  int ReturnCount() const;
  bool HasReturn(int ray_index) const;
};

}  // namespace vireloc::render
