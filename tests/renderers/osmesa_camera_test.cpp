// OsmesaCamera geometry: projection, instance ids and depth against analytic ray
// casting of a scene of quads built here; input validation; a render timed by stage.
#include "renderers/osmesa/osmesa_camera.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "osmesa_test_scene.hpp"

namespace vireloc::render {
namespace {

using testing::CastPixel;
using testing::Quad;

constexpr std::uint32_t kWallId = 1, kFloorId = 2, kBoxFrontId = 3, kMarkerId = 4;

// A back wall (with sky above it), a floor, a small block face and a marker square.
std::vector<Quad> TestQuads() {
  return {
      Quad{{6.0, 8.0, -1.0}, {0.0, -16.0, 0.0}, {0.0, 0.0, 2.6}, kWallId},
      Quad{{0.0, 8.0, -1.0}, {6.0, 0.0, 0.0}, {0.0, -16.0, 0.0}, kFloorId},
      Quad{{3.5, 0.9, -1.0}, {0.0, -0.8, 0.0}, {0.0, 0.0, 0.7}, kBoxFrontId},
      Quad{{2.5, -0.37, 0.41}, {0.0, -0.23, 0.0}, {0.0, 0.0, 0.19}, kMarkerId},
  };
}

SceneGeometry SceneOf(const std::vector<Quad>& quads) {
  SceneGeometry scene;
  scene.materials = {testing::Matte({0.6f, 0.6f, 0.6f}), testing::Matte({0.3f, 0.5f, 0.2f})};
  for (std::size_t i = 0; i < quads.size(); ++i) {
    testing::AddQuad(scene, quads[i], static_cast<int>(i % 2));
  }
  return scene;
}

std::size_t At(const PinholeModel& pinhole, int u, int v) {
  return static_cast<std::size_t>(v) * pinhole.width_px + u;
}

// True when pixel (u, v) and its 8 neighbours see the same object in the analytic
// scene, i.e. (u, v) is not on a silhouette edge.
bool AwayFromEdges(const std::vector<std::uint32_t>& truth, const PinholeModel& pinhole, int u,
                   int v) {
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int uu = u + du, vv = v + dv;
      if (uu < 0 || vv < 0 || uu >= pinhole.width_px || vv >= pinhole.height_px) continue;
      if (truth[At(pinhole, uu, vv)] != truth[At(pinhole, u, v)]) return false;
    }
  }
  return true;
}

TEST_CASE("ids and depth equal analytic ray casting of every pixel", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  const std::vector<Quad> quads = TestQuads();
  OsmesaCamera camera = testing::MakeCamera(SceneOf(quads), pinhole);
  const Eigen::Isometry3d X_WC = testing::LookAlongX({0.2, 0.1, 0.3}, 0.12, 0.08);
  const CameraFrame frame = camera.Render(X_WC, testing::FlatLighting(), 1);
  const CameraFrame cheap = camera.RenderIdsAndDepth(X_WC);

  REQUIRE(frame.width_px == pinhole.width_px);
  REQUIRE(frame.height_px == pinhole.height_px);
  REQUIRE(frame.instance_ids.size() == std::size_t(pinhole.width_px * pinhole.height_px));
  REQUIRE(frame.depth_m.size() == frame.instance_ids.size());
  REQUIRE(frame.rgb.size() == 3 * frame.instance_ids.size());
  CHECK(cheap.rgb.empty());

  std::vector<std::uint32_t> truth_ids(frame.instance_ids.size());
  std::vector<double> truth_depth_m(frame.instance_ids.size());
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      const testing::Hit hit = CastPixel(quads, pinhole, X_WC, u, v);
      truth_ids[At(pinhole, u, v)] = hit.instance_id;
      truth_depth_m[At(pinhole, u, v)] = hit.depth_m;
    }
  }
  std::size_t compared = 0, wrong_ids = 0, wrong_depths = 0, cheap_mismatches = 0;
  std::size_t seen[5] = {0, 0, 0, 0, 0};
  double worst_depth_error_m = 0.0;
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      const std::size_t i = At(pinhole, u, v);
      if (frame.instance_ids[i] != cheap.instance_ids[i] ||
          frame.depth_m[i] != cheap.depth_m[i]) {
        ++cheap_mismatches;
      }
      if (!AwayFromEdges(truth_ids, pinhole, u, v)) continue;
      ++compared;
      if (frame.instance_ids[i] != truth_ids[i]) ++wrong_ids;
      if (truth_ids[i] < 5) ++seen[truth_ids[i]];
      const double error_m = std::abs(frame.depth_m[i] - truth_depth_m[i]);
      worst_depth_error_m = std::max(worst_depth_error_m, error_m);
      if (error_m > 0.01) ++wrong_depths;
    }
  }
  INFO("worst depth error " << worst_depth_error_m << " m");
  CHECK(compared > std::size_t(0.8 * pinhole.width_px * pinhole.height_px));
  CHECK(wrong_ids == 0);
  CHECK(wrong_depths == 0);
  CHECK(cheap_mismatches == 0);
  // The view really contains sky and every object, so each id was tested.
  for (int id = 0; id < 5; ++id) {
    INFO("id " << id);
    CHECK(seen[id] > 20);
  }
}

// Counts pixels whose centre is clearly inside the marker's projected rectangle but
// do not show it, or clearly outside and do. Level camera: the marker (in a plane
// x = const) projects to an axis-aligned rectangle.
struct MarkerCheck {
  std::size_t inside = 0, misplaced = 0;
  Eigen::Vector2d centroid_error_px = Eigen::Vector2d::Zero();
  bool centre_pixel_hit = false;
};

MarkerCheck CheckMarker(const CameraFrame& frame, const PinholeModel& pinhole,
                        const Eigen::Isometry3d& X_WC, const Quad& marker) {
  const Eigen::Vector2d a = testing::Project(pinhole, X_WC, marker.corner_W);
  const Eigen::Vector2d b = testing::Project(
      pinhole, X_WC, marker.corner_W + marker.edge_u_W + marker.edge_v_W);
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  constexpr double kMarginPx = 0.02;
  MarkerCheck check;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::size_t marker_pixels = 0;
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      const bool is_marker = frame.instance_ids[At(pinhole, u, v)] == kMarkerId;
      if (is_marker) {
        sum += Eigen::Vector2d(u, v);
        ++marker_pixels;
      }
      const bool in = u > lo.x() + kMarginPx && u < hi.x() - kMarginPx &&
                      v > lo.y() + kMarginPx && v < hi.y() - kMarginPx;
      const bool out = u < lo.x() - kMarginPx || u > hi.x() + kMarginPx ||
                       v < lo.y() - kMarginPx || v > hi.y() + kMarginPx;
      if (in) ++check.inside;
      if ((in && !is_marker) || (out && is_marker)) ++check.misplaced;
    }
  }
  const Eigen::Vector2d centre = testing::Project(
      pinhole, X_WC, marker.corner_W + 0.5 * (marker.edge_u_W + marker.edge_v_W));
  if (marker_pixels > 0) check.centroid_error_px = sum / marker_pixels - centre;
  const int u_centre = static_cast<int>(std::lround(centre.x()));
  const int v_centre = static_cast<int>(std::lround(centre.y()));
  check.centre_pixel_hit = frame.instance_ids[At(pinhole, u_centre, v_centre)] == kMarkerId;
  return check;
}

TEST_CASE("the marker covers exactly the pixel centres the pinhole model puts in it",
          "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  const std::vector<Quad> quads = TestQuads();
  OsmesaCamera camera = testing::MakeCamera(SceneOf(quads), pinhole);
  // Sub-pixel camera shifts sweep the marker's edges across pixel centres, so an
  // error of half a pixel (or less) in the projection cannot hide.
  const double pixel_at_marker_m = 2.5 / pinhole.fx_px;
  for (int step = 0; step < 8; ++step) {
    const double shift_m = pixel_at_marker_m * step / 8.0;
    const Eigen::Isometry3d X_WC =
        testing::LookAlongX({0.0, shift_m, 0.3 + 0.7 * shift_m}, 0.0, 0.0);
    const MarkerCheck check =
        CheckMarker(camera.RenderIdsAndDepth(X_WC), pinhole, X_WC, quads[3]);
    INFO("step " << step);
    CHECK(check.inside > 300);
    CHECK(check.misplaced == 0);
    CHECK(check.centroid_error_px.cwiseAbs().maxCoeff() <= 0.5);
    CHECK(check.centre_pixel_hit);
  }
}

TEST_CASE("sky pixels get id 0, depth 0 and the sky colour", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = testing::MakeCamera(SceneOf(TestQuads()), pinhole);
  Lighting lighting = testing::FlatLighting();
  lighting.sky_rgb = {0.2f, 0.5f, 0.9f};
  const CameraFrame frame =
      camera.Render(testing::LookAlongX({0.0, 0.0, 0.3}, 0.0, 0.0), lighting, 3);
  const std::size_t top_left = 0;
  CHECK(frame.instance_ids[top_left] == kNoInstance);
  CHECK(frame.depth_m[top_left] == 0.0f);
  for (int c = 0; c < 3; ++c) {
    const double expected = 255.0 * std::pow(lighting.sky_rgb[c], 1.0 / 2.2);
    CHECK(std::abs(frame.rgb[3 * top_left + c] - expected) <= 1.0);
  }
}

TEST_CASE("a render timed by stage is the same frame, its stages within its time", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = testing::MakeCamera(SceneOf(TestQuads()), pinhole);
  Lighting lighting = testing::FlatLighting();
  lighting.sensor_noise = true;
  const Eigen::Isometry3d X_WC = testing::LookAlongX({0.0, 0.0, 0.3}, 0.0, 0.0);
  const CameraFrame plain = camera.Render(X_WC, lighting, 5);
  CameraStageTimes times;
  times.lighting_draws = -1;
  const auto start = std::chrono::steady_clock::now();
  const CameraFrame timed = camera.Render(X_WC, lighting, 5, &times);
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  CHECK(timed.rgb == plain.rgb);
  CHECK(timed.instance_ids == plain.instance_ids);
  CHECK(timed.depth_m == plain.depth_m);
  CHECK(times.geometry_ms > 0.0);
  CHECK(times.lighting_ms > 0.0);
  CHECK(times.lighting_draws >= 1);
  const double stages_ms = times.shadow_map_ms + times.geometry_ms + times.ids_depth_readback_ms +
                           times.lamp_tiles_ms + times.lighting_ms + times.rgb_readback_ms;
  CHECK(stages_ms <= total_ms);
}

TEST_CASE("bad scenes and pinholes are rejected with the field named", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  SceneGeometry scene = SceneOf(TestQuads());
  scene.meshes[2].indices[4] = 17;
  Result<OsmesaCamera> bad_index = OsmesaCamera::Create(scene, pinhole);
  REQUIRE_FALSE(bad_index.ok());
  CHECK(bad_index.message() == "meshes[2].indices[4] = 17: must be < 4 vertices");

  scene = SceneOf(TestQuads());
  scene.meshes[1].material = 9;
  Result<OsmesaCamera> bad_material = OsmesaCamera::Create(scene, pinhole);
  REQUIRE_FALSE(bad_material.ok());
  CHECK_THAT(bad_material.message(), Catch::Contains("meshes[1].material = 9"));

  scene = SceneOf(TestQuads());
  scene.meshes[0].instance_id = 0;
  CHECK_THAT(OsmesaCamera::Create(scene, pinhole).message(),
             Catch::Contains("meshes[0].instance_id = 0"));

  PinholeModel wrong = pinhole;
  wrong.far_m = 0.05;
  CHECK_THAT(OsmesaCamera::Create(SceneOf(TestQuads()), wrong).message(),
             Catch::Contains("pinhole.far_m = 0.05"));
}

TEST_CASE("an empty scene renders only sky", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = testing::MakeCamera(SceneGeometry{}, pinhole);
  Lighting lighting = testing::FlatLighting();
  lighting.sky_rgb = {0.5f, 0.5f, 0.5f};
  const CameraFrame frame =
      camera.Render(testing::LookAlongX({0.0, 0.0, 0.0}, 0.0, 0.0), lighting, 0);
  std::size_t not_sky = 0;
  for (std::size_t i = 0; i < frame.instance_ids.size(); ++i) {
    not_sky += frame.instance_ids[i] != kNoInstance || frame.depth_m[i] != 0.0f ||
               frame.rgb[3 * i] != frame.rgb[0];
  }
  CHECK(not_sky == 0);
  CHECK(std::abs(frame.rgb[0] - 255.0 * std::pow(0.5, 1.0 / 2.2)) <= 1.0);
}

}  // namespace
}  // namespace vireloc::render
