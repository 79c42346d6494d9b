// DnnDetector end to end with a tiny ONNX model generated at test time by
// make_tiny_yolo.py (Debian's python3-onnx): its output encodes known boxes, so the
// letterbox mapping, both YOLO layouts, the confidence filter and class-wise NMS are
// checked on real OpenCV dnn inference.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "objects/yolo_decoder.hpp"
#include "vireloc/dnn_detector.hpp"

namespace vireloc {
namespace {

namespace fs = std::filesystem;

// A python3 that can import onnx, or "" (Debian's lives in /usr/bin; a pyenv shim
// earlier on PATH may lack it).
std::string PythonWithOnnx() {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    const std::string probe = std::string(python) + " -c 'import onnx' > /dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

struct TempDir {
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "vireloc_dnn_XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

// Candidates in network-input pixels (64 x 64): cx, cy, w, h, objectness, scores.
const char* kRows =
    "[[16, 24, 10, 12, 0.9, 0.9, 0.05, 0.05],"   // chair, conf 0.81 (v8: 0.9)
    " [17, 25, 10, 12, 0.9, 0.8, 0.05, 0.05],"   // chair overlapping it: NMS drops it
    " [16, 24, 10, 12, 0.9, 0.05, 0.7, 0.05],"   // table on the chair: other class, kept
    " [48, 40, 8, 8, 0.8, 0.05, 0.05, 0.9],"     // plant, conf 0.72 (v8: 0.9)
    " [40, 20, 6, 6, 0.1, 0.2, 0.1, 0.1]]";      // weak: filtered out in both layouts

Result<std::unique_ptr<DnnDetector>> MakeDetector(const std::string& python, const TempDir& dir,
                                                  const std::string& layout, int label_count) {
  const fs::path model = dir.path / ("tiny_" + layout + ".onnx");
  const std::string script = std::string(VIRELOC_SOURCE_DIR) + "/tests/sdk/objects/make_tiny_yolo.py";
  const std::string command = python + " " + script + " " + model.string() + " " + layout +
                              " 64 '" + kRows + "'";
  REQUIRE(std::system(command.c_str()) == 0);
  const fs::path labels = dir.path / "labels.txt";
  std::ofstream(labels) << (label_count == 3 ? "chair\ntable\nplant\n\n" : "chair\ntable\n");
  DnnDetectorOptions options;
  options.model_path = model.string();
  options.labels_path = labels.string();
  options.input_width_px = 64;
  options.input_height_px = 64;
  return DnnDetector::Create(options);
}

// The 128 x 96 image is letterboxed at scale 0.5 with 8 px of padding on top, so a
// network edge e maps to x = e / 0.5 - 0.5 and y = (e - 8) / 0.5 - 0.5.
BoxPx Expected(double cx, double cy, double w, double h) {
  return BoxPx{(cx - w / 2) * 2 - 0.5, (cy - h / 2 - 8) * 2 - 0.5, (cx + w / 2) * 2 - 0.5,
               (cy + h / 2 - 8) * 2 - 0.5};
}

void CheckBox(const BoxPx& got, const BoxPx& want) {
  CHECK(got.x_min_px == Approx(want.x_min_px).margin(1e-3));
  CHECK(got.y_min_px == Approx(want.y_min_px).margin(1e-3));
  CHECK(got.x_max_px == Approx(want.x_max_px).margin(1e-3));
  CHECK(got.y_max_px == Approx(want.y_max_px).margin(1e-3));
}

TEST_CASE("DnnDetector decodes a real ONNX model in both YOLO layouts") {
  const std::string python = PythonWithOnnx();
  if (python.empty()) {
    WARN("SKIPPED: python3-onnx is not installed (apt-get install python3-onnx)");
    return;
  }
  TempDir dir;
  std::vector<std::uint8_t> pixels(128 * 96 * 3, 90);
  const ImageView image{128, 96, 128 * 3, PixelFormat::kRgb8, pixels.data()};
  for (const std::string layout : {"v5", "v8"}) {
    INFO("layout " << layout);
    auto detector = MakeDetector(python, dir, layout, 3);
    REQUIRE(detector.ok());
    const auto detections = (*detector)->Detect(image, 7, 12.5);
    REQUIRE(detections.ok());
    REQUIRE(detections->size() == 3);
    const bool v5 = layout == "v5";
    // Highest confidence first; in v8 chair and plant tie at 0.9 (class order: chair).
    const auto& d = *detections;
    CHECK(d[0].label == "chair");
    CHECK(d[0].confidence == Approx(v5 ? 0.81 : 0.9).margin(1e-5));
    CheckBox(d[0].box, Expected(16, 24, 10, 12));
    CHECK(d[1].label == "plant");
    CHECK(d[1].confidence == Approx(v5 ? 0.72 : 0.9).margin(1e-5));
    CheckBox(d[1].box, Expected(48, 40, 8, 8));
    CHECK(d[2].label == "table");
    CHECK(d[2].confidence == Approx(v5 ? 0.63 : 0.7).margin(1e-5));
    CheckBox(d[2].box, Expected(16, 24, 10, 12));
    for (const Detection& det : d) {
      CHECK(det.camera_id == 7);
      CHECK(det.timestamp_s == 12.5);
    }
  }
  SECTION("a grey image works too") {
    auto detector = MakeDetector(python, dir, "v5", 3);
    REQUIRE(detector.ok());
    std::vector<std::uint8_t> grey(128 * 96, 40);
    const auto d = (*detector)->Detect(ImageView{128, 96, 128, PixelFormat::kGray8, grey.data()}, 0, 0);
    REQUIRE(d.ok());
    CHECK(d->size() == 3);
  }
  SECTION("a labels file that does not fit the output is an error naming the shape") {
    auto detector = MakeDetector(python, dir, "v5", 2);
    REQUIRE(detector.ok());
    const auto d = (*detector)->Detect(image, 0, 0);
    REQUIRE_FALSE(d.ok());
    CHECK_THAT(d.message(), Catch::Contains("[5, 8]") && Catch::Contains("fits neither"));
  }
}

TEST_CASE("DnnDetector reports bad files and options") {
  TempDir dir;
  DnnDetectorOptions options;
  options.model_path = (dir.path / "missing.onnx").string();
  options.labels_path = (dir.path / "labels.txt").string();
  auto r = DnnDetector::Create(options);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("labels.txt: cannot open"));
  std::ofstream(options.labels_path) << "chair\n\ntable\n";
  r = DnnDetector::Create(options);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("line 2 is empty"));
  std::ofstream(options.labels_path) << "chair\ntable\n";
  r = DnnDetector::Create(options);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("missing.onnx: cannot open"));
  std::ofstream(options.model_path) << "not a model";
  r = DnnDetector::Create(options);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("cannot read the ONNX model"));
  options.nms_iou_threshold = 0;
  r = DnnDetector::Create(options);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("nms_iou_threshold = 0"));
}

TEST_CASE("letterbox geometry and class-wise NMS") {
  const internal::Letterbox l = internal::ComputeLetterbox(640, 480, 320, 320);
  CHECK(l.scale == Approx(0.5));
  CHECK(l.resized_height_px == 240);
  CHECK(l.pad_y_px == 40);
  CHECK(l.pad_x_px == 0);
  const std::vector<internal::RawDetection> raw = {
      {0, 0.9, BoxPx{0, 0, 10, 10}}, {0, 0.8, BoxPx{1, 1, 11, 11}}, {0, 0.7, BoxPx{50, 50, 60, 60}},
      {1, 0.6, BoxPx{0, 0, 10, 10}}};
  const auto kept = internal::ClasswiseNms(raw, 0.5, 10);
  REQUIRE(kept.size() == 3);
  CHECK(kept[0].confidence == 0.9);
  CHECK(kept[1].confidence == 0.7);
  CHECK(kept[2].class_index == 1);
  CHECK(internal::ClasswiseNms(raw, 0.5, 2).size() == 2);
}

}  // namespace
}  // namespace vireloc
