// The OSMesa camera's fast powers (highlights and tone curve, shader_sources.cpp)
// against the built-in pow on the office scene: every RGB value within one grey
// level, ids and depth identical. Lives with the rig tests because it needs the
// office world (sim/world) as well as the camera.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <string>

#include "renderers/osmesa/osmesa_camera.hpp"
#include "sim/world/world.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

// The camera 1.2 m above `x_m, y_m`, level, looking along `yaw_rad` (C: x right,
// y down, z forward).
Eigen::Isometry3d LevelCamera(double x_m, double y_m, double yaw_rad) {
  Eigen::Matrix3d R_W_level;  // looking along W +x
  R_W_level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * R_W_level;
  X_WC.translation() = Eigen::Vector3d(x_m, y_m, 1.2);
  return X_WC;
}

render::OsmesaCamera MakeCamera(const World& world, bool exact_powers) {
  render::OsmesaCameraOptions options;
  options.exact_powers = exact_powers;
  auto camera = render::OsmesaCamera::Create(world.geometry(), render::PinholeModel{}, options);
  INFO(camera.message());
  REQUIRE(camera.ok());
  return std::move(camera).value();
}

TEST_CASE("fast powers keep the office render within one grey level of pow", "[osmesa]") {
  auto world = World::Load(std::string(VIRELOC_SOURCE_DIR) + "/scenes/office.yaml");
  INFO(world.message());
  REQUIRE(world.ok());
  render::OsmesaCamera exact = MakeCamera(*world, true);
  render::OsmesaCamera fast = MakeCamera(*world, false);
  LightingSpec night;
  night.preset = LightingPreset::kNightLamps;
  for (const LightingSpec& spec : {LightingSpec{}, night}) {
    const render::Lighting lighting = world->Lighting(spec);
    for (int view = 0; view < 4; ++view) {
      const Eigen::Isometry3d X_WC = LevelCamera(view == 3 ? -4.0 : 0.0, 0.0, view * kPi / 2);
      const render::CameraFrame a = exact.Render(X_WC, lighting, 7);
      const render::CameraFrame b = fast.Render(X_WC, lighting, 7);
      REQUIRE(a.rgb.size() == b.rgb.size());
      int max_difference = 0;
      long differing = 0;
      for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const int d = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
        max_difference = std::max(max_difference, d);
        differing += d != 0;
      }
      INFO("preset " << int(spec.preset) << ", view " << view << ": " << differing
                     << " values differ");
      CHECK(max_difference <= 1);
      // Compared outside CHECK so a failure does not print 300k values.
      const bool same_ids = a.instance_ids == b.instance_ids;
      const bool same_depth = a.depth_m == b.depth_m;
      CHECK(same_ids);
      CHECK(same_depth);
    }
  }
}

}  // namespace
}  // namespace vireloc::sim
