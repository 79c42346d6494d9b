// Bad scene files give errors that name the file, the key path, the value and the
// rule; good ones parse into the values they say.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "sim/world/scene_parser.hpp"
#include "sim/world/world.hpp"

using vireloc::sim::ParseSceneText;

namespace {

// A minimal valid scene; tests append or replace lines to break it.
std::string Minimal(const std::string& extra = "") {
  return "name: tiny\n"
         "materials:\n"
         "  grey: {color_rgb: [0.5, 0.5, 0.5]}\n"
         "floors:\n"
         "  - {polygon_m: [[-2, -2], [2, -2], [2, 2], [-2, 2]], material: grey}\n" +
         extra;
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("a minimal scene parses with its values") {
  auto scene = ParseSceneText(Minimal("walls:\n  - {from_m: [-2, 2], to_m: [2, 2], height_m: 2.5, material: grey}\n"), "tiny.yaml");
  REQUIRE(scene.ok());
  CHECK(scene->name == "tiny");
  REQUIRE(scene->walls.size() == 1);
  CHECK(scene->walls[0].height_m == Approx(2.5));
  CHECK(scene->walls[0].thickness_m == Approx(0.15));  // the default
  REQUIRE(scene->floors.size() == 1);
  CHECK(scene->floors[0].polygon_m.size() == 4);
}

TEST_CASE("an unknown top-level key is an error naming the file and the key") {
  auto scene = ParseSceneText(Minimal("lightz: 3\n"), "bad_top.yaml");
  REQUIRE_FALSE(scene.ok());
  CHECK(Contains(scene.message(), "bad_top.yaml"));
  CHECK(Contains(scene.message(), "lightz"));
  CHECK(Contains(scene.message(), "unknown key"));
}

TEST_CASE("a misspelled nested key names its full path and line") {
  auto scene = ParseSceneText(
      Minimal("objects:\n"
              "  - {asset: \"BlendSwap-CC-0#armchair\", label: chair, position_m: [0, 0]}\n"
              "  - {asset: \"BlendSwap-CC-0#armchair\", label: chair, position_m: [1, 0], yaw_dge: 90}\n"),
      "bad_nested.yaml");
  REQUIRE_FALSE(scene.ok());
  CHECK(Contains(scene.message(), "bad_nested.yaml: objects[1].yaw_dge"));
  CHECK(Contains(scene.message(), "unknown key"));
  CHECK(Contains(scene.message(), "line 8"));
}

TEST_CASE("a value of the wrong type names the field and the value") {
  auto scene = ParseSceneText(
      Minimal("walls:\n  - {from_m: [0, 0], to_m: [1, 0], height_m: tall, material: grey}\n"),
      "bad_type.yaml");
  REQUIRE_FALSE(scene.ok());
  CHECK(Contains(scene.message(), "bad_type.yaml: walls[0].height_m = tall: must be a number"));

  auto points = ParseSceneText(Minimal("lanes:\n  - {points_m: [[0, 0], [1]]}\n"), "bad_points.yaml");
  REQUIRE_FALSE(points.ok());
  CHECK(Contains(points.message(), "lanes[0].points_m"));

  auto flag = ParseSceneText(Minimal("outdoor: maybe\n"), "bad_flag.yaml");
  REQUIRE_FALSE(flag.ok());
  CHECK(Contains(flag.message(), "outdoor = maybe: must be true or false"));
}

TEST_CASE("an out-of-range value names the field, the value and the range") {
  auto scene = ParseSceneText(Minimal("sun: {elevation_deg: 120}\n"), "bad_range.yaml");
  REQUIRE_FALSE(scene.ok());
  CHECK(Contains(scene.message(), "bad_range.yaml: sun.elevation_deg = 120: must be in [-90, 90]"));

  auto colour = ParseSceneText(Minimal("lamps:\n  - {position_m: [0, 0, 2], color_rgb: [1, 2, 1]}\n"), "bad_colour.yaml");
  REQUIRE_FALSE(colour.ok());
  CHECK(Contains(colour.message(), "lamps[0].color_rgb"));
  CHECK(Contains(colour.message(), "[0, 1]"));

  auto opening = ParseSceneText(
      Minimal("walls:\n  - {from_m: [0, 0], to_m: [3, 0], material: grey, openings: [{along_m: 2.9, width_m: 1.0}]}\n"),
      "bad_opening.yaml");
  REQUIRE_FALSE(opening.ok());
  CHECK(Contains(opening.message(), "walls[0].openings[0].along_m = 2.9"));
}

// Issue 20: a coordinate of 1e308 was accepted and turned into inf in the geometry, and
// the render then failed blaming the rig file. Every point list keeps the scene bound.
TEST_CASE("coordinates beyond 5 km in a polygon, a wall polyline or a lane are errors") {
  const std::string far_floor =
      "name: far\nmaterials:\n  grey: {color_rgb: [0.5, 0.5, 0.5]}\nfloors:\n"
      "  - {polygon_m: [[-2, -2], [1e308, -2], [2, 2]], material: grey}\n";
  auto floor = ParseSceneText(far_floor, "far_floor.yaml");
  REQUIRE_FALSE(floor.ok());
  CHECK(Contains(floor.message(), "far_floor.yaml: floors[0].polygon_m"));
  CHECK(Contains(floor.message(), "[-5000, 5000]"));
  CHECK(Contains(floor.message(), "element 1"));

  auto wall = ParseSceneText(
      Minimal("walls:\n  - {points_m: [[0, 0], [0, -1e308]], material: grey}\n"), "far_wall.yaml");
  REQUIRE_FALSE(wall.ok());
  CHECK(Contains(wall.message(), "far_wall.yaml: walls[0].points_m"));

  auto lane =
      ParseSceneText(Minimal("lanes:\n  - {points_m: [[0, 0], [5001, 0]]}\n"), "far_lane.yaml");
  REQUIRE_FALSE(lane.ok());
  CHECK(Contains(lane.message(), "far_lane.yaml: lanes[0].points_m"));

  auto object = ParseSceneText(
      Minimal("objects:\n  - {asset: 'p#k', label: chair, position_m: [1e308, 0]}\n"),
      "far_object.yaml");
  REQUIRE_FALSE(object.ok());
  CHECK(Contains(object.message(), "far_object.yaml: objects[0].position_m"));

  auto edge =
      ParseSceneText(Minimal("lanes:\n  - {points_m: [[0, 0], [5000, -5000]]}\n"), "edge.yaml");
  CHECK(edge.ok());
}

TEST_CASE("references to undefined materials and malformed asset ids are errors") {
  auto material = ParseSceneText(Minimal("pillars:\n  - {center_m: [1, 1], size_m: [0.5, 0.5, 3], material: marble}\n"), "bad_material.yaml");
  REQUIRE_FALSE(material.ok());
  CHECK(Contains(material.message(), "bad_material.yaml: pillars[0].material = marble"));

  auto asset = ParseSceneText(Minimal("objects:\n  - {asset: armchair, label: chair, position_m: [0, 0]}\n"), "bad_asset.yaml");
  REQUIRE_FALSE(asset.ok());
  CHECK(Contains(asset.message(), "objects[0].asset = armchair"));
  CHECK(Contains(asset.message(), "<pack>#<key>"));

  auto photo = ParseSceneText("name: p\nmaterials:\n  x: {photo: ../../etc, color_rgb: [1, 1, 1]}\nfloors:\n  - {polygon_m: [[0, 0], [1, 0], [1, 1]], material: x}\n", "bad_photo.yaml");
  REQUIRE_FALSE(photo.ok());
  CHECK(Contains(photo.message(), "materials.x.photo"));
}

TEST_CASE("missing name, missing floors, duplicate object names and broken YAML are errors") {
  CHECK(Contains(ParseSceneText("floors: []\n", "a.yaml").message(), "a.yaml: name"));
  CHECK(Contains(ParseSceneText("name: x\n", "b.yaml").message(), "floors"));
  auto twice = ParseSceneText(Minimal("objects:\n"
                                      "  - {name: c, asset: \"A#b\", label: chair, position_m: [0, 0]}\n"
                                      "  - {name: c, asset: \"A#b\", label: chair, position_m: [1, 0]}\n"),
                              "c.yaml");
  CHECK(Contains(twice.message(), "objects[1].name = c: object names must be unique"));
  CHECK(Contains(ParseSceneText("name: [unclosed\n", "d.yaml").message(), "d.yaml: not valid YAML"));
}

TEST_CASE("a missing asset is an error naming the scene file, the object and the asset") {
  const std::string path = std::string(VIRELOC_BINARY_DIR) + "/world_test_missing_asset.yaml";
  {
    std::ofstream out(path);
    out << Minimal("objects:\n"
                   "  - {name: good_chair, asset: \"BlendSwap-CC-0#chair2\", label: chair, position_m: [0, 1]}\n"
                   "  - {name: ghost_chair, asset: \"BlendSwap-CC-0#no_such_chair\", label: chair, position_m: [1, 1]}\n");
  }
  auto world = vireloc::sim::World::Load(path);
  REQUIRE_FALSE(world.ok());
  CHECK(Contains(world.message(), path));
  CHECK(Contains(world.message(), "objects[1] 'ghost_chair'"));
  CHECK(Contains(world.message(), "BlendSwap-CC-0#no_such_chair"));

  std::ofstream(path) << Minimal("objects:\n  - {name: x, asset: \"NoSuchPack#chair\", label: chair, position_m: [0, 1]}\n");
  auto pack = vireloc::sim::World::Load(path);
  REQUIRE_FALSE(pack.ok());
  CHECK(Contains(pack.message(), "furniture pack 'NoSuchPack' not found"));
  std::filesystem::remove(path);

  auto missing_file = vireloc::sim::World::Load("/nonexistent/scene.yaml");
  REQUIRE_FALSE(missing_file.ok());
  CHECK(Contains(missing_file.message(), "/nonexistent/scene.yaml"));
}

TEST_CASE("a photo that is not a wallpaper is an error naming the material") {
  auto scene = ParseSceneText("name: p\nmaterials:\n  x: {photo: NoSuchWallpaper}\nfloors:\n  - {polygon_m: [[0, 0], [1, 0], [1, 1]], material: x}\n", "photo.yaml");
  REQUIRE(scene.ok());
  auto world = vireloc::sim::World::Build(*scene, "photo.yaml");
  REQUIRE_FALSE(world.ok());
  CHECK(Contains(world.message(), "photo.yaml: materials.x"));
  CHECK(Contains(world.message(), "NoSuchWallpaper"));
}
