// OsmesaCamera appearance: lighting levels, lamps that light only their range,
// seeded sensor noise, textures, emissive materials and sun shadows, on a scene of
// analytic quads built here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "renderers/osmesa/osmesa_camera.hpp"
#include "osmesa_test_scene.hpp"

namespace vireloc::render {
namespace {

using testing::Quad;

constexpr std::uint32_t kFloorId = 1, kWallId = 2, kPosterId = 3, kBlockId = 4;

// A floor, a back wall, a textured poster on the wall and a block above the floor.
std::vector<Quad> RoomQuads() {
  return {
      Quad{{0.0, 6.0, 0.0}, {8.0, 0.0, 0.0}, {0.0, -12.0, 0.0}, kFloorId},
      Quad{{8.0, 6.0, 0.0}, {0.0, -12.0, 0.0}, {0.0, 0.0, 4.0}, kWallId},
      // Corner bottom-left as seen from the camera (edge_u to the image right).
      Quad{{7.99, 1.0, 0.8}, {0.0, -2.0, 0.0}, {0.0, 0.0, 2.0}, kPosterId},
      Quad{{4.0, 2.5, 0.6}, {0.0, -1.0, 0.0}, {0.0, 0.0, 0.8}, kBlockId},
  };
}

// A 4 x 4 grid of distinct colours: cell (row from top r, column c) has
// red = 40 + 60 c, green = 40 + 60 r, blue = 200.
Texture GridTexture() {
  Texture texture;
  texture.width_px = texture.height_px = 64;
  texture.rgb.resize(64 * 64 * 3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* px = &texture.rgb[(y * 64 + x) * 3];
      px[0] = static_cast<std::uint8_t>(40 + 60 * (x / 16));
      px[1] = static_cast<std::uint8_t>(40 + 60 * (y / 16));
      px[2] = 200;
    }
  }
  return texture;
}

SceneGeometry RoomScene() {
  SceneGeometry scene;
  scene.textures = {GridTexture()};
  Material poster = testing::Matte({1.0f, 1.0f, 1.0f});
  poster.texture = 0;
  scene.materials = {testing::Matte({0.6f, 0.6f, 0.6f}), testing::Matte({0.7f, 0.7f, 0.7f}),
                     poster, testing::Matte({0.5f, 0.4f, 0.3f})};
  const std::vector<Quad> quads = RoomQuads();
  for (std::size_t i = 0; i < quads.size(); ++i) {
    testing::AddQuad(scene, quads[i], static_cast<int>(i));
  }
  return scene;
}

OsmesaCamera MakeCamera(const SceneGeometry& scene) {
  OsmesaCameraOptions options;
  options.shadow_map_size_px = 1024;
  Result<OsmesaCamera> camera = OsmesaCamera::Create(scene, testing::TestPinhole(), options);
  INFO(camera.message());
  REQUIRE(camera.ok());
  return std::move(camera).value();
}

Eigen::Isometry3d RoomView() { return testing::LookAlongX({0.5, 0.0, 1.6}, 0.0, 0.15); }

double MeanIntensity(const CameraFrame& frame) {
  double sum = 0.0;
  for (std::uint8_t value : frame.rgb) sum += value;
  return sum / static_cast<double>(frame.rgb.size());
}

Lighting Day() {
  Lighting lighting;  // ambient, shadowed sun, sky
  lighting.sensor_noise = false;
  return lighting;
}

Lighting Dark() {
  Lighting lighting;
  lighting.ambient_rgb = {0.02f, 0.02f, 0.02f};
  lighting.sky_rgb = {0.01f, 0.01f, 0.02f};
  lighting.sun_enabled = false;
  lighting.sensor_noise = false;
  return lighting;
}

TEST_CASE("dark lighting lowers the mean intensity versus day", "[osmesa]") {
  OsmesaCamera camera = MakeCamera(RoomScene());
  const double day = MeanIntensity(camera.Render(RoomView(), Day(), 1));
  const double dark = MeanIntensity(camera.Render(RoomView(), Dark(), 1));
  INFO("day " << day << ", dark " << dark);
  CHECK(day > 60.0);
  CHECK(dark < 0.5 * day);
  // Exposure scales the signal too.
  Lighting short_exposure = Day();
  short_exposure.exposure = 0.25f;
  CHECK(MeanIntensity(camera.Render(RoomView(), short_exposure, 1)) < 0.8 * day);
}

// World point seen at pixel (u, v) with z-depth `depth_m`.
Eigen::Vector3d BackProject(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC, int u,
                            int v, double depth_m) {
  const Eigen::Vector3d p_C(depth_m * (u - pinhole.cx_px) / pinhole.fx_px,
                            depth_m * (v - pinhole.cy_px) / pinhole.fy_px, depth_m);
  return X_WC * p_C;
}

void CheckLampChangesOnlyItsRange(const Lamp& lamp_on) {
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = MakeCamera(RoomScene());
  Lighting lighting = Dark();
  lighting.ambient_rgb = {0.1f, 0.1f, 0.1f};
  Lamp other = lamp_on;  // a second lamp stays on elsewhere, so sums must be exact
  other.kind = LampKind::kPoint;
  other.position_W = {5.0f, -3.5f, 1.0f};
  other.range_m = 2.0f;
  other.on = true;
  Lamp switched = lamp_on;
  switched.on = false;
  lighting.lamps = {other, switched};
  const CameraFrame off = camera.Render(RoomView(), lighting, 5);
  lighting.lamps[1].on = true;
  const CameraFrame on = camera.Render(RoomView(), lighting, 5);

  std::size_t far_pixels = 0, far_changed = 0, near_changed = 0;
  for (int v = 0; v < pinhole.height_px; ++v) {
    for (int u = 0; u < pinhole.width_px; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * pinhole.width_px + u;
      const bool changed = off.rgb[3 * i] != on.rgb[3 * i] ||
                           off.rgb[3 * i + 1] != on.rgb[3 * i + 1] ||
                           off.rgb[3 * i + 2] != on.rgb[3 * i + 2];
      if (on.instance_ids[i] == kNoInstance) {
        if (changed) ++far_changed;  // the sky is never lit
        continue;
      }
      const double distance_m =
          (BackProject(pinhole, RoomView(), u, v, on.depth_m[i]) -
           lamp_on.position_W.cast<double>())
              .norm();
      if (distance_m > 1.02 * lamp_on.range_m) {
        ++far_pixels;
        if (changed) ++far_changed;
      } else if (changed) {
        ++near_changed;
      }
    }
  }
  INFO("far " << far_pixels << ", far changed " << far_changed << ", near changed "
              << near_changed);
  CHECK(far_pixels > 1000);
  CHECK(far_changed == 0);
  CHECK(near_changed > 300);
}

TEST_CASE("switching a point lamp on changes only pixels within its range", "[osmesa]") {
  Lamp lamp;
  lamp.kind = LampKind::kPoint;
  lamp.position_W = {4.0f, 1.5f, 0.3f};
  lamp.range_m = 1.5f;
  lamp.intensity = 2.0f;
  CheckLampChangesOnlyItsRange(lamp);
}

TEST_CASE("a spot lamp lights its cone and nothing outside its range", "[osmesa]") {
  Lamp lamp;
  lamp.kind = LampKind::kSpot;
  lamp.position_W = {3.0f, -1.0f, 2.5f};
  lamp.direction_W = {0.0f, 0.0f, -1.0f};
  lamp.cone_half_angle_rad = 0.5f;
  lamp.range_m = 3.0f;
  lamp.intensity = 3.0f;
  CheckLampChangesOnlyItsRange(lamp);

  // The floor right below the spot is lit, the floor beside the cone is not.
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = MakeCamera(RoomScene());
  Lighting lighting = Dark();
  const CameraFrame off = camera.Render(RoomView(), lighting, 0);
  lighting.lamps = {lamp};
  const CameraFrame on = camera.Render(RoomView(), lighting, 0);
  const auto pixel_of = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector2d uv = testing::Project(pinhole, RoomView(), p_W);
    return static_cast<std::size_t>(std::lround(uv.y())) * pinhole.width_px +
           static_cast<std::size_t>(std::lround(uv.x()));
  };
  const std::size_t below = pixel_of({3.0, -1.0, 0.0});
  const std::size_t beside = pixel_of({3.0, 1.0, 0.0});  // 2 m off axis: 39 deg > 29 deg
  REQUIRE(on.instance_ids[below] == kFloorId);
  REQUIRE(on.instance_ids[beside] == kFloorId);
  CHECK(on.rgb[3 * below] > off.rgb[3 * below] + 50);
  CHECK(on.rgb[3 * beside] == off.rgb[3 * beside]);
}

TEST_CASE("the lighting pass writes every pixel of an image not made of whole tiles",
          "[osmesa]") {
  // 150 x 97 px: the last tile column and row are cut by the border and drawn as
  // triangles, the others as tile-sized points. A pixel the pass skipped would keep
  // the previous frame's value (0 in a fresh camera), so the bright frame must be
  // bright everywhere and a dark frame after it equal the one of a fresh camera.
  PinholeModel pinhole = testing::TestPinhole();
  pinhole.width_px = 150;
  pinhole.height_px = 97;
  pinhole.cx_px = 74.5;
  pinhole.cy_px = 48.0;
  OsmesaCameraOptions options;
  options.shadow_map_size_px = 512;
  Result<OsmesaCamera> used = OsmesaCamera::Create(RoomScene(), pinhole, options);
  Result<OsmesaCamera> fresh = OsmesaCamera::Create(RoomScene(), pinhole, options);
  REQUIRE(used.ok());
  REQUIRE(fresh.ok());
  Lighting bright = Day();
  bright.ambient_rgb = {0.8f, 0.8f, 0.8f};
  Lamp lamp;
  lamp.position_W = {3.0f, 0.0f, 1.0f};
  lamp.range_m = 2.0f;
  Lighting dark = Dark();
  dark.lamps = {lamp};  // lamps in some tiles only: several programs per frame
  const CameraFrame first = used->Render(RoomView(), bright, 1);
  const CameraFrame after_bright = used->Render(RoomView(), dark, 2);
  const CameraFrame alone = fresh->Render(RoomView(), dark, 2);
  REQUIRE(after_bright.rgb.size() == 150u * 97u * 3u);
  // Bright everywhere, the border included (an unwritten pixel reads 0).
  CHECK(*std::min_element(first.rgb.begin(), first.rgb.end()) > 20);
  CHECK(after_bright.rgb == alone.rgb);
}

TEST_CASE("the same seed gives identical images, another seed different noise", "[osmesa]") {
  OsmesaCamera camera = MakeCamera(RoomScene());
  Lighting lighting = Day();
  lighting.sensor_noise = true;
  const CameraFrame a = camera.Render(RoomView(), lighting, 42);
  const CameraFrame b = camera.Render(RoomView(), lighting, 42);
  const CameraFrame c = camera.Render(RoomView(), lighting, 43);
  CHECK(a.rgb == b.rgb);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) differ += a.rgb[i] != c.rgb[i];
  CHECK(differ > a.rgb.size() / 4);
  // Noise never touches ids or depth.
  CHECK(a.instance_ids == c.instance_ids);
  CHECK(a.depth_m == c.depth_m);
}

// Noise of `noisy` against `clean`, in units of the sigma the sensor model predicts
// at each pixel's clean level: shot noise sqrt(electrons) and read noise in the
// well, scaled by the gain, through the gamma 2.2 tone curve. Returns the rms (1 =
// as predicted) and the mean in levels, over pixels away from the clamp.
struct NoiseCheck {
  double rms_over_predicted = 0.0, mean_levels = 0.0;
  std::size_t pixels = 0;
};
NoiseCheck CompareNoise(const CameraFrame& noisy, const CameraFrame& clean, const Lighting& l) {
  double sum_ratio2 = 0.0, sum_noise = 0.0;
  NoiseCheck out;
  for (std::size_t i = 0; i < clean.rgb.size(); ++i) {
    if (clean.rgb[i] < 40 || clean.rgb[i] > 215) continue;
    const double linear = std::pow(clean.rgb[i] / 255.0, 2.2);
    const double electrons = linear / l.gain * l.full_well_electrons;
    const double sigma_linear =
        l.gain * std::sqrt(electrons + l.read_noise_electrons * l.read_noise_electrons) /
        l.full_well_electrons;
    const double levels_per_linear = 255.0 / 2.2 * std::pow(linear, 1.0 / 2.2 - 1.0);
    const double sigma_levels = std::hypot(levels_per_linear * sigma_linear, 0.29);  // + rounding
    const double noise = double(noisy.rgb[i]) - clean.rgb[i];
    sum_ratio2 += (noise / sigma_levels) * (noise / sigma_levels);
    sum_noise += noise;
    ++out.pixels;
  }
  if (out.pixels == 0) return out;
  out.rms_over_predicted = std::sqrt(sum_ratio2 / out.pixels);
  out.mean_levels = sum_noise / out.pixels;
  return out;
}

TEST_CASE("sensor noise is shot noise plus read noise, amplified by the gain", "[osmesa]") {
  OsmesaCamera camera = MakeCamera(RoomScene());
  Lighting lighting = Day();
  lighting.full_well_electrons = 2000.0f;  // a small well, so the noise is well above rounding
  lighting.read_noise_electrons = 8.0f;
  const CameraFrame clean = camera.Render(RoomView(), lighting, 42);
  lighting.sensor_noise = true;
  const NoiseCheck day = CompareNoise(camera.Render(RoomView(), lighting, 42), clean, lighting);
  INFO("exposure 1 gain 1: rms/predicted " << day.rms_over_predicted << ", mean "
                                           << day.mean_levels);
  REQUIRE(day.pixels > clean.rgb.size() / 4);
  CHECK(day.rms_over_predicted == Approx(1.0).margin(0.15));
  CHECK(std::abs(day.mean_levels) < 0.5);

  // The same output brightness from a quarter of the light: exposure cannot make up
  // for it, the gain does, and the gain amplifies the noise of fewer electrons.
  Lighting dim = lighting;
  dim.ambient_rgb *= 0.25f;
  dim.sun_intensity *= 0.25f;
  dim.sky_rgb *= 0.25f;
  dim.gain = 4.0f;
  dim.sensor_noise = false;
  const CameraFrame dim_clean = camera.Render(RoomView(), dim, 42);
  dim.sensor_noise = true;
  const CameraFrame dim_noisy = camera.Render(RoomView(), dim, 42);
  const NoiseCheck gained = CompareNoise(dim_noisy, dim_clean, dim);
  INFO("exposure 1 gain 4: rms/predicted " << gained.rms_over_predicted);
  CHECK(gained.rms_over_predicted == Approx(1.0).margin(0.15));
  // Noisier in absolute levels: shot noise alone would make it twice (4x fewer
  // electrons, 4x gain); the read noise, now a larger share, adds to that.
  double day_rms = 0.0, dim_rms = 0.0;
  std::size_t n = 0;
  const CameraFrame day_noisy = camera.Render(RoomView(), lighting, 42);
  for (std::size_t i = 0; i < clean.rgb.size(); ++i) {
    if (clean.rgb[i] < 60 || clean.rgb[i] > 200 || std::abs(clean.rgb[i] - dim_clean.rgb[i]) > 2)
      continue;
    day_rms += std::pow(double(day_noisy.rgb[i]) - clean.rgb[i], 2);
    dim_rms += std::pow(double(dim_noisy.rgb[i]) - dim_clean.rgb[i], 2);
    ++n;
  }
  REQUIRE(n > 1000);
  INFO("rms levels, gain 1: " << std::sqrt(day_rms / n) << ", gain 4: " << std::sqrt(dim_rms / n));
  CHECK(std::sqrt(dim_rms / day_rms) > 1.9);
  CHECK(std::sqrt(dim_rms / day_rms) < 3.0);
}

// Expected 8-bit output for an sRGB texel under ambient 1 (albedo = texel), with the
// camera's gamma 2.2 tone curve.
double ExpectedFromTexel(int srgb) {
  const double s = srgb / 255.0;
  const double linear = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  return 255.0 * std::pow(linear, 1.0 / 2.2);
}

TEST_CASE("a textured quad shows its texture, upright and unmirrored", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = MakeCamera(RoomScene());
  const CameraFrame frame = camera.Render(RoomView(), testing::FlatLighting(), 0);
  const Quad poster = RoomQuads()[2];
  int checked = 0;
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      // Cell centre in uv (v up from the bottom row, texture row 0 at the top).
      const double s = (column + 0.5) / 4.0, t = 1.0 - (row + 0.5) / 4.0;
      const Eigen::Vector3d p_W = poster.corner_W + s * poster.edge_u_W + t * poster.edge_v_W;
      const Eigen::Vector2d uv = testing::Project(pinhole, RoomView(), p_W);
      const std::size_t i = static_cast<std::size_t>(std::lround(uv.y())) * pinhole.width_px +
                            static_cast<std::size_t>(std::lround(uv.x()));
      INFO("cell row " << row << " column " << column);
      REQUIRE(frame.instance_ids[i] == kPosterId);
      CHECK(std::abs(frame.rgb[3 * i] - ExpectedFromTexel(40 + 60 * column)) <= 3.0);
      CHECK(std::abs(frame.rgb[3 * i + 1] - ExpectedFromTexel(40 + 60 * row)) <= 3.0);
      CHECK(std::abs(frame.rgb[3 * i + 2] - ExpectedFromTexel(200)) <= 3.0);
      ++checked;
    }
  }
  CHECK(checked == 16);
}

TEST_CASE("emissive materials glow in the dark", "[osmesa]") {
  SceneGeometry scene = RoomScene();
  scene.materials[3].emissive_rgb = {1.0f, 0.2f, 0.0f};
  OsmesaCamera camera = MakeCamera(scene);
  const PinholeModel pinhole = testing::TestPinhole();
  const CameraFrame frame = camera.Render(RoomView(), Dark(), 0);
  const Quad block = RoomQuads()[3];
  const Eigen::Vector2d uv = testing::Project(
      pinhole, RoomView(), block.corner_W + 0.5 * (block.edge_u_W + block.edge_v_W));
  const std::size_t i = static_cast<std::size_t>(std::lround(uv.y())) * pinhole.width_px +
                        static_cast<std::size_t>(std::lround(uv.x()));
  REQUIRE(frame.instance_ids[i] == kBlockId);
  CHECK(frame.rgb[3 * i] >= 250);
  CHECK(frame.rgb[3 * i + 2] < 60);
}

TEST_CASE("the sun casts the block's shadow on the floor", "[osmesa]") {
  const PinholeModel pinhole = testing::TestPinhole();
  OsmesaCamera camera = MakeCamera(RoomScene());
  // The block is the vertical quad x = 4, y in [1.5, 2.5], z in [0.6, 1.4]. With the
  // sun travelling along (0.6, 0, -0.8), its middle (z = 1) shadows the floor at
  // x = 4 + 0.75 * 1.0.
  Lighting lighting = Day();
  lighting.sun_direction_W = Eigen::Vector3f(0.6f, 0.0f, -0.8f);
  const CameraFrame shadowed = camera.Render(RoomView(), lighting, 0);
  lighting.sun_shadows = false;
  const CameraFrame unshadowed = camera.Render(RoomView(), lighting, 0);
  const auto pixel_of = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector2d uv = testing::Project(pinhole, RoomView(), p_W);
    return static_cast<std::size_t>(std::lround(uv.y())) * pinhole.width_px +
           static_cast<std::size_t>(std::lround(uv.x()));
  };
  const std::size_t in_shadow = pixel_of({4.75, 2.0, 0.0});
  const std::size_t in_sun = pixel_of({4.0, -1.0, 0.0});
  REQUIRE(shadowed.instance_ids[in_shadow] == kFloorId);
  REQUIRE(shadowed.instance_ids[in_sun] == kFloorId);
  CHECK(shadowed.rgb[3 * in_shadow] + 30 < unshadowed.rgb[3 * in_shadow]);
  // No shadow acne: open floor renders the same with and without shadow mapping.
  CHECK(shadowed.rgb[3 * in_sun] == unshadowed.rgb[3 * in_sun]);
}

}  // namespace
}  // namespace vireloc::render
