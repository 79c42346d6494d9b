// A detector's output as JSON (vireloc/detections_json.hpp): round trip and refusals.
#include "vireloc/detections_json.hpp"

#include <catch2/catch.hpp>

namespace vireloc {

TEST_CASE("detections json: written and read back to the same detections", "[detections]") {
  Detection chair;
  chair.label = "chair";
  chair.box = {1.5, 2.25, 30.0, 40.5};
  chair.confidence = 0.8;
  Detection plant = chair;
  plant.label = "plant";
  plant.confidence = 1.0;
  const std::string json = DetectionsToJson({chair, plant});
  auto back = ParseDetectionsJson(json, "/cam/detections at 3 s", 2);
  REQUIRE(back.ok());
  REQUIRE(back->size() == 2);
  CHECK((*back)[0].label == "chair");
  CHECK((*back)[0].box.x_min_px == 1.5);
  CHECK((*back)[0].box.y_max_px == 40.5);
  CHECK((*back)[0].confidence == 0.8);
  CHECK((*back)[1].camera_id == 2);
  CHECK(DetectionsToJson({}) == "[]");
}

TEST_CASE("detections json: a missing confidence is 1", "[detections]") {
  auto parsed = ParseDetectionsJson(R"([{"label": "desk", "box": [0, 0, 2, 3]}])", "d", 0);
  REQUIRE(parsed.ok());
  CHECK((*parsed)[0].confidence == 1.0);
}

TEST_CASE("detections json: each malformed entry is named with where it came from",
          "[detections]") {
  const auto Message = [](const std::string& text) {
    auto parsed = ParseDetectionsJson(text, "/cam/detections at 3 s", 0);
    return parsed.ok() ? std::string("ok") : parsed.message();
  };
  CHECK(Message("{") == "/cam/detections at 3 s: must be a JSON array of detections");
  CHECK(Message(R"({"label": "x"})") ==
        "/cam/detections at 3 s: must be a JSON array of detections");
  CHECK(
      Message(R"([{"box": [0, 0, 1, 1]}])").find("/cam/detections at 3 s: [0]: needs \"label\"") ==
      0);
  CHECK(Message(R"([{"label": "a", "box": [0, 0, 1, "1"]}])") ==
        "/cam/detections at 3 s: [0].box: must be 4 numbers");
  CHECK(Message(R"([{"label": "a", "box": [0, 0, 1, 1], "confidence": "high"}])") ==
        "/cam/detections at 3 s: [0].confidence: must be a number in [0, 1]");
  CHECK(Message(R"([{"label": "a", "box": [0, 0, 1, 1]}, {"label": "b", "box": [2, 0, 1, 1]}])")
            .find("/cam/detections at 3 s: [1]: box must have x_max > x_min") == 0);
  CHECK(Message(R"([{"label": "a", "box": [0, 0, 1, 1], "confidence": 1.5}])").find("[0]: box") !=
        std::string::npos);
}

TEST_CASE("detections json: a file that is missing is named", "[detections]") {
  auto loaded = LoadDetectionsFile("/nonexistent/d.json", 0);
  REQUIRE_FALSE(loaded.ok());
  CHECK(loaded.message().find("/nonexistent/d.json") != std::string::npos);
}

}  // namespace vireloc
