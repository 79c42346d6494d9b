#include "sim/rig/camera_calibration.hpp"

#include <catch2/catch.hpp>
#include <string>

namespace vireloc::sim {
namespace {

const char* kValidCamera = R"(
image_width: 800
image_height: 600
camera_name: test_cam
camera_matrix: {rows: 3, cols: 3, data: [600.0, 0, 401.5, 0, 610.0, 299.0, 0, 0, 1]}
distortion_model: plumb_bob
distortion_coefficients: {rows: 1, cols: 5, data: [0.1, -0.2, 0.001, 0.002, 0.03]}
)";

Result<CameraCalibration> Parse(const std::string& text) {
  return ParseCameraCalibration(YAML::Load(text), "cam.yaml", "");
}

// Replaces the first occurrence of `from` in the valid camera text.
std::string Mutated(const std::string& from, const std::string& to) {
  std::string text = kValidCamera;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("camera_info YAML parses into calibration, pinhole and SDK intrinsics") {
  const auto calibration = Parse(kValidCamera);
  REQUIRE(calibration.ok());
  CHECK(calibration->camera_name == "test_cam");
  CHECK(calibration->width_px == 800);
  CHECK(calibration->height_px == 600);
  CHECK(calibration->fx_px == 600.0);
  CHECK(calibration->fy_px == 610.0);
  CHECK(calibration->cx_px == 401.5);
  CHECK(calibration->cy_px == 299.0);
  CHECK(calibration->HasDistortion());

  const render::PinholeModel pinhole = ToPinholeModel(*calibration, 0.1, 50.0);
  CHECK(pinhole.width_px == 800);
  CHECK(pinhole.fy_px == 610.0);
  CHECK(pinhole.cx_px == 401.5);
  CHECK(pinhole.near_m == 0.1);
  CHECK(pinhole.far_m == 50.0);

  const CameraIntrinsics intrinsics = ToCameraIntrinsics(*calibration);
  CHECK(intrinsics.height_px == 600);
  CHECK(intrinsics.cy_px == 299.0);
  CHECK(intrinsics.distortion[1] == -0.2);
  CHECK(intrinsics.distortion[4] == 0.03);
}

TEST_CASE("the shipped camera file loads from disk") {
  const auto calibration = LoadCameraCalibration(std::string(VIRELOC_SOURCE_DIR) +
                                                 "/scenarios/rigs/cameras/vga_525.yaml");
  REQUIRE(calibration.ok());
  CHECK(calibration->width_px == 640);
  CHECK(calibration->fx_px == 525.0);
  CHECK_FALSE(calibration->HasDistortion());
}

TEST_CASE("bad camera_info fields are errors naming file and field") {
  struct Case {
    std::string text;
    std::string field;
  };
  const std::vector<Case> cases = {
      {Mutated("image_width: 800", "image_width: 0"), "image_width = 0"},
      {Mutated("image_height: 600", "image_height: sixhundred"), "image_height = sixhundred"},
      {Mutated("image_width: 800", "image_widht: 800"), "image_widht"},
      {Mutated("rows: 3, cols: 3", "rows: 2, cols: 3"), "camera_matrix.rows = 2"},
      {Mutated("[600.0, 0, 401.5", "[-600.0, 0, 401.5"), "camera_matrix.data"},
      {Mutated("[600.0, 0, 401.5", "[600.0, 3, 401.5"), "camera_matrix.data"},
      {Mutated("401.5, 0, 610.0", "901.5, 0, 610.0"), "camera_matrix.data"},
      {Mutated("0, 0, 1]", "0, 1]"), "camera_matrix.data"},
      {Mutated("plumb_bob", "equidistant"), "distortion_model = equidistant"},
      {Mutated("0.03]", "0.03, 0.0]"), "distortion_coefficients.data"},
      {Mutated("camera_name: test_cam\n", "camera_name: test_cam\nframe_rate: 30\n"),
       "frame_rate = 30"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const auto calibration = Parse(c.text);
    REQUIRE_FALSE(calibration.ok());
    INFO(calibration.message());
    CHECK(calibration.message().rfind("cam.yaml: ", 0) == 0);
    CHECK(calibration.message().find(c.field) != std::string::npos);
  }
}

TEST_CASE("a missing field and a missing file are named") {
  const auto missing = Parse(Mutated("distortion_model: plumb_bob\n", ""));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.message().find("distortion_model") != std::string::npos);
  CHECK(missing.message().find("required") != std::string::npos);

  const auto no_file = LoadCameraCalibration("/nonexistent/cam.yaml");
  REQUIRE_FALSE(no_file.ok());
  CHECK(no_file.message().find("/nonexistent/cam.yaml") != std::string::npos);
}

TEST_CASE("inline intrinsics label errors with the caller's field prefix") {
  const auto calibration =
      ParseCameraCalibration(YAML::Load(Mutated("image_width: 800", "image_width: -5")), "rig.yaml",
                             "cameras[1].camera_info");
  REQUIRE_FALSE(calibration.ok());
  CHECK(calibration.message().find("rig.yaml: cameras[1].camera_info.image_width = -5") !=
        std::string::npos);
}

}  // namespace vireloc::sim
