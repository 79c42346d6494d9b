// ROS camera_info YAML files as robots have them (the three distortion models ROS
// knows) and image files, read through the SDK.
#include "vireloc/sensor_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace vireloc {
namespace {

namespace fs = std::filesystem;

std::string WriteCameraInfo(const std::string& name, const std::string& model,
                            const std::string& coefficients, int count) {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "sensor_files";
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path)
      << "# written by ROS camera_calibration\n"
      << "image_width: 640\nimage_height: 480\ncamera_name: " << name << "\n"
      << "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [500, 0, 320, 0, 505, 240, 0, 0, 1]\n"
      << "distortion_model: " << model << "\n"
      << "distortion_coefficients:\n  rows: 1\n  cols: " << count << "\n  data: [" << coefficients
      << "]\n";
  return path.string();
}

}  // namespace

TEST_CASE("camera_info files of the three ROS distortion models load with their coefficients",
          "[sensor_files]") {
  auto plumb_bob = LoadCameraInfoFile(
      WriteCameraInfo("plumb", "plumb_bob", "-0.3, 0.1, 0.001, 0.002, -0.02", 5), 4);
  REQUIRE(plumb_bob.ok());
  CHECK(plumb_bob->camera_id == 4);
  CHECK(plumb_bob->name == "plumb");
  CHECK(plumb_bob->intrinsics.width_px == 640);
  CHECK(plumb_bob->intrinsics.fy_px == 505);
  CHECK(plumb_bob->intrinsics.distortion_model == DistortionModel::kPlumbBob);
  CHECK(plumb_bob->intrinsics.distortion[4] == Approx(-0.02));
  auto rational = LoadCameraInfoFile(
      WriteCameraInfo("rational", "rational_polynomial", "1, 2, 3, 4, 5, 6, 7, 8", 8));
  REQUIRE(rational.ok());
  CHECK(rational->intrinsics.distortion_model == DistortionModel::kRationalPolynomial);
  CHECK(rational->intrinsics.distortion[7] == 8);
  auto fisheye =
      LoadCameraInfoFile(WriteCameraInfo("fisheye", "equidistant", "0.1, -0.01, 0.002, 0", 4));
  REQUIRE(fisheye.ok());
  CHECK(fisheye->intrinsics.distortion_model == DistortionModel::kEquidistant);
  CHECK(fisheye->intrinsics.distortion[0] == Approx(0.1));
  CHECK(std::string(ToString(fisheye->intrinsics.distortion_model)) == "equidistant");
}

TEST_CASE("a camera_info file with an unknown model or the wrong coefficient count is an error",
          "[sensor_files]") {
  const std::string unknown = WriteCameraInfo("unknown", "kannala_brandt", "0, 0, 0, 0", 4);
  CHECK_THAT(LoadCameraInfoFile(unknown).message(),
             Catch::Contains(unknown) && Catch::Contains("distortion_model"));
  const std::string short_list =
      WriteCameraInfo("short", "rational_polynomial", "0, 0, 0, 0, 0", 5);
  CHECK_THAT(LoadCameraInfoFile(short_list).message(), Catch::Contains("distortion_coefficients"));
  CHECK_THAT(LoadCameraInfoFile("/no/such/camera.yaml").message(),
             Catch::Contains("/no/such/camera.yaml"));
  CHECK_THAT(LoadGrayImageFile("/no/such/image.png").message(),
             Catch::Contains("/no/such/image.png"));
}

// Found by fuzz/camera_info: an image size beyond int (an empty `image_height:` reads
// as 1.8e308) was cast to int, which is undefined behaviour; it is checked as read.
TEST_CASE("a camera_info image size out of range is an error naming the file", "[sensor_files]") {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "sensor_files";
  fs::create_directories(dir);
  for (const char* height : {"1e308", "-5", "0", "70000", ".nan"}) {
    INFO(height);
    const fs::path path = dir / "bad_size.yaml";
    std::ofstream(path) << "image_width: 640\nimage_height: " << height
                        << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n"
                        << "  data: [500, 0, 320, 0, 505, 240, 0, 0, 1]\n";
    const auto loaded = LoadCameraInfoFile(path.string());
    REQUIRE_FALSE(loaded.ok());
    CHECK_THAT(loaded.message(), Catch::Contains(path.string()) && Catch::Contains("[1, 65536]"));
  }
  // The same for a matrix's rows and cols (found by fuzz/camera_info: an empty `cols:`
  // was cast to int): compared as read, an error naming the field.
  for (const char* cols : {"1e308", "-1e308", ".nan", "3.5", "~"}) {
    INFO(cols);
    const fs::path path = dir / "bad_cols.yaml";
    std::ofstream(path) << "image_width: 640\nimage_height: 480\ncamera_matrix:\n  rows: 3\n"
                        << "  cols: " << cols << "\n  data: [500, 0, 320, 0, 505, 240, 0, 0, 1]\n";
    const auto loaded = LoadCameraInfoFile(path.string());
    REQUIRE_FALSE(loaded.ok());
    CHECK_THAT(loaded.message(),
               Catch::Contains(path.string()) && Catch::Contains("camera_matrix"));
  }
}

}  // namespace vireloc

namespace vireloc {

// Issue 20: libjpeg decodes a truncated file with a warning only, so a half-copied
// JPEG loaded as a whole image (exit 0). A file that lost its end is now an error.
TEST_CASE("a truncated JPEG is an error naming the file and a whole one loads", "[sensor_files]") {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "sensor_files";
  fs::create_directories(dir);
  cv::Mat picture(48, 64, CV_8UC1);
  cv::randu(picture, 0, 255);
  std::vector<std::uint8_t> jpeg;
  REQUIRE(cv::imencode(".jpg", picture, jpeg));
  const auto write = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    return path;
  };
  auto whole = LoadGrayImageFile(write("whole.jpg", jpeg));
  REQUIRE(whole.ok());
  CHECK(whole->width_px == 64);
  CHECK(whole->height_px == 48);

  std::vector<std::uint8_t> padded = jpeg;
  padded.insert(padded.end(), 16, 0);  // some encoders pad after the end marker
  CHECK(LoadGrayImageFile(write("padded.jpg", padded)).ok());

  const std::vector<std::uint8_t> cut(jpeg.begin(), jpeg.begin() + jpeg.size() * 2 / 3);
  const std::string cut_path = write("cut.jpg", cut);
  auto truncated = LoadGrayImageFile(cut_path);
  REQUIRE_FALSE(truncated.ok());
  CHECK_THAT(truncated.message(), Catch::Contains(cut_path));
  CHECK_THAT(truncated.message(), Catch::Contains("truncated JPEG"));
}

}  // namespace vireloc

namespace vireloc {

TEST_CASE("distortion model names and coefficient counts, both ways", "[sensor_files]") {
  const std::vector<std::pair<DistortionModel, int>> models = {
      {DistortionModel::kPlumbBob, 5},
      {DistortionModel::kRationalPolynomial, 8},
      {DistortionModel::kEquidistant, 4}};
  for (const auto& [model, count] : models) {
    DistortionModel parsed = DistortionModel::kEquidistant;
    REQUIRE(DistortionModelFromString(ToString(model), &parsed));
    CHECK(parsed == model);
    CHECK(DistortionCoefficientCount(model) == count);
  }
  DistortionModel untouched = DistortionModel::kRationalPolynomial;
  CHECK_FALSE(DistortionModelFromString("fisheye", &untouched));
  CHECK_FALSE(DistortionModelFromString("", &untouched));
  CHECK(untouched == DistortionModel::kRationalPolynomial);
}

}  // namespace vireloc
