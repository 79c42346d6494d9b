// The World built from a small description: instance ids and ground truth of placed
// models, the free-space query and the lighting presets.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "sim/world/scene_parser.hpp"
#include "sim/world/world.hpp"

using namespace vireloc::sim;

namespace {

// A 10 x 8 m room with a doorway wall, a pillar, a chair and two lamp groups.
World SmallWorld() {
  const std::string text =
      "name: small\n"
      "ambient_rgb: [0.4, 0.4, 0.4]\n"
      "materials:\n"
      "  grey: {color_rgb: [0.5, 0.5, 0.5]}\n"
      "  floor: {procedural: tiles, seed: 3, tile_m: 1.0}\n"
      "floors:\n"
      "  - {polygon_m: [[-5, -4], [5, -4], [5, 4], [-5, 4]], material: floor}\n"
      "walls:\n"
      "  - {points_m: [[-5, -4], [5, -4], [5, 4], [-5, 4]], closed: true, thickness_m: 0.2, material: grey}\n"
      "  - {from_m: [2, -4], to_m: [2, 4], thickness_m: 0.2, material: grey, openings: [{along_m: 4.0, width_m: 1.0}]}\n"
      "pillars:\n"
      "  - {center_m: [-2, 2], size_m: [0.6, 0.6, 3], material: grey}\n"
      "objects:\n"
      "  - {name: the_chair, asset: \"BlendSwap-CC-0#chair2\", label: chair, position_m: [-2, -2], yaw_deg: 90}\n"
      "  - {name: the_lamp_shade, asset: \"BlendSwap-CC-0#chair2\", label: chair, position_m: [3, 2], detectable: false, obstacle: false}\n"
      "lamps:\n"
      "  - {position_m: [0, 0, 2.8], group: left}\n"
      "  - {position_m: [3, 0, 2.8], group: right}\n";
  auto scene = ParseSceneText(text, "small.yaml");
  REQUIRE(scene.ok());
  auto world = World::Build(*scene, "small.yaml");
  REQUIRE(world.ok());
  return *world;
}

const SceneObject* Named(const World& world, const std::string& name) {
  for (const auto& object : world.objects()) {
    if (object.name == name) return &object;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("placed models get their own instance id and ground-truth box") {
  const World world = SmallWorld();
  const SceneObject* chair = Named(world, "the_chair");
  REQUIRE(chair != nullptr);
  CHECK(chair->label == "chair");
  CHECK(chair->asset == "BlendSwap-CC-0#chair2");
  CHECK(chair->detectable);
  CHECK_FALSE(Named(world, "the_lamp_shade")->detectable);
  CHECK(chair->instance_id != Named(world, "the_lamp_shade")->instance_id);
  // Catalog: width 40.3 cm, depth 48.9, height 86.8. Yaw 90: depth along W y.
  CHECK(chair->size_O_m.x() == Approx(0.489).epsilon(0.01));
  CHECK(chair->size_O_m.y() == Approx(0.403).epsilon(0.01));
  CHECK(chair->size_W_m.x() == Approx(0.403).epsilon(0.01));
  CHECK(chair->size_W_m.y() == Approx(0.489).epsilon(0.01));
  CHECK(chair->center_W_m.x() == Approx(-2.0).margin(1e-3));
  CHECK(chair->center_W_m.y() == Approx(-2.0).margin(1e-3));
  CHECK(chair->center_W_m.z() == Approx(0.434).epsilon(0.01));
  CHECK(std::abs(vireloc::YawOf(chair->X_WO) - M_PI / 2) < 1e-9);
  // Every vertex of the chair's meshes lies in its ground-truth box.
  int vertices = 0;
  for (const auto& mesh : world.geometry().meshes) {
    if (mesh.instance_id != chair->instance_id) continue;
    for (const auto& p : mesh.positions_W) {
      const Eigen::Vector3d d = (p.cast<double>() - chair->center_W_m).cwiseAbs();
      CHECK((d.array() <= 0.5 * chair->size_W_m.array() + 1e-4).all());
      ++vertices;
    }
  }
  CHECK(vertices > 100);
  REQUIRE(world.FindObject(chair->instance_id) == chair);
  CHECK(world.FindObject(0) == nullptr);
  CHECK(world.FindObject(60000) == nullptr);
}

TEST_CASE("IsFree rejects walls, pillars, furniture and the outside, accepts the origin") {
  const World world = SmallWorld();
  const double r = 0.3;
  CHECK(world.IsFree(0.0, 0.0, r));
  CHECK_FALSE(world.IsFree(5.0, 0.0, 0.0));    // inside the outer wall
  CHECK_FALSE(world.IsFree(4.75, 0.0, r));     // too close to it
  CHECK(world.IsFree(4.5, 0.0, r));
  CHECK_FALSE(world.IsFree(-2.0, 2.0, 0.0));   // inside the pillar
  CHECK_FALSE(world.IsFree(-2.0, 2.55, r));    // touching it
  CHECK(world.IsFree(-2.0, 2.7, r));
  CHECK_FALSE(world.IsFree(-2.0, -2.0, r));    // the chair
  CHECK(world.IsFree(3.0, 2.0, r));            // obstacle: false
  CHECK(world.IsFree(2.0, 0.0, r));            // in the doorway (lintel is above the robot)
  CHECK_FALSE(world.IsFree(2.0, 1.0, r));      // beside it
  CHECK_FALSE(world.IsFree(20.0, 0.0, 0.0));   // off the map
  CHECK_FALSE(world.IsFree(NAN, 0.0, 0.1));
  CHECK(world.bounds().min_m.x() == Approx(-5.0));
  CHECK(world.bounds().max_m.y() == Approx(4.0));
}

TEST_CASE("lighting presets follow the scene's lamps and the overrides") {
  const World world = SmallWorld();
  LightingSpec day;
  const auto lit = world.Lighting(day);
  REQUIRE(lit.lamps.size() == 2);
  CHECK(lit.lamps[0].on);
  CHECK(lit.sun_enabled);
  CHECK_FALSE(lit.sun_shadows);  // indoors the ceiling would block it
  CHECK(lit.ambient_rgb.x() == Approx(0.4f));

  LightingSpec dark;
  dark.preset = LightingPreset::kDark;
  const auto unlit = world.Lighting(dark);
  CHECK(unlit.ambient_rgb.x() < 0.1f * lit.ambient_rgb.x());
  CHECK_FALSE(unlit.sun_enabled);
  CHECK_FALSE(unlit.lamps[0].on);
  CHECK_FALSE(unlit.lamps[1].on);

  LightingSpec night;
  night.preset = LightingPreset::kNightLamps;
  night.lamp_groups["right"] = false;
  const auto half = world.Lighting(night);
  CHECK(half.lamps[0].on);
  CHECK_FALSE(half.lamps[1].on);
  CHECK_FALSE(half.sun_enabled);

  LightingSpec low_sun;
  low_sun.sun_elevation_deg = 90.0;
  low_sun.exposure = 2.0;
  low_sun.ambient = 0.1;
  const auto overhead = world.Lighting(low_sun);
  CHECK(overhead.sun_direction_W.z() == Approx(-1.0f).margin(1e-5));
  CHECK(overhead.exposure == Approx(2.0f));
  CHECK(overhead.ambient_rgb.y() == Approx(0.1f));

  CHECK(world.CheckLighting(night).ok());
  LightingSpec unknown;
  unknown.lamp_groups["hallway"] = true;
  const auto status = world.CheckLighting(unknown);
  REQUIRE_FALSE(status.ok());
  CHECK(status.message().find("lamp group 'hallway'") != std::string::npos);
  CHECK(status.message().find("left, right") != std::string::npos);
  LightingSpec too_high;
  too_high.sun_elevation_deg = 100.0;
  CHECK(world.CheckLighting(too_high).message().find("sun_elevation_deg") != std::string::npos);

  CHECK(LightingPresetFromName("night_lamps").value() == LightingPreset::kNightLamps);
  CHECK_FALSE(LightingPresetFromName("noon").ok());
  const auto groups = world.lamp_groups();
  CHECK(groups == std::vector<std::string>{"left", "right"});
}

TEST_CASE("repeated models share one loaded asset and its materials") {
  const World world = SmallWorld();
  REQUIRE(world.credits().size() == 1);
  CHECK(world.credits()[0].instances == 2);
  CHECK(world.credits()[0].creator == "Ingoenius");
  std::set<int> chair_materials[2];
  for (const auto& mesh : world.geometry().meshes) {
    const auto* object = world.FindObject(mesh.instance_id);
    if (object->name == "the_chair") chair_materials[0].insert(mesh.material);
    if (object->name == "the_lamp_shade") chair_materials[1].insert(mesh.material);
  }
  CHECK_FALSE(chair_materials[0].empty());
  CHECK(chair_materials[0] == chair_materials[1]);
}

TEST_CASE("free points are drawn from the caller's generator and are free") {
  const World world = SmallWorld();
  std::mt19937_64 a(7), b(7);
  for (int i = 0; i < 50; ++i) {
    const auto p = world.SampleFreePoint(a, 0.3);
    const auto q = world.SampleFreePoint(b, 0.3);
    REQUIRE(p.has_value());
    CHECK(world.IsFree(p->x(), p->y(), 0.3));
    CHECK(*p == *q);
  }
  // A robot wider than the room never fits.
  CHECK_FALSE(world.SampleFreePoint(a, 6.0, 200).has_value());
}
