// Generated scenes hold what the shipped scenes promise: the file loads with the strict
// loader (World::Load), the origin is free, the free space is one piece reachable from
// it, nothing overlaps a wall or another object, two lamp groups; the same options give
// the same bytes; the poster density changes the posters and nothing else.
#include "sim/world/generator/scene_generator.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sim/world/floor_plan_mesh.hpp"
#include "sim/world/generator/layout_canvas.hpp"
#include "sim/world/generator/reachable_area.hpp"
#include "sim/world/generator/scene_yaml_writer.hpp"
#include "sim/world/scene_parser.hpp"
#include "sim/world/world.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

const ModelCatalog& InstalledCatalog() {
  static const ModelCatalog catalog = [] {
    auto loaded = ModelCatalog::Load("/usr/share/sweethome3d/furniture");
    REQUIRE(loaded.ok());
    return *loaded;
  }();
  return catalog;
}

SceneGeneratorOptions Options(SceneKind kind, std::uint64_t seed) {
  SceneGeneratorOptions options;
  options.kind = kind;
  options.seed = seed;
  return options;
}

GeneratedScene Generate(const SceneGeneratorOptions& options) {
  auto scene = GenerateScene(options, InstalledCatalog());
  INFO(GenerateCommand(options));
  REQUIRE(scene.ok());
  return *scene;
}

fs::path ScratchFile(const std::string& name) {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "sim_world_generator";
  fs::create_directories(dir);
  return dir / name;
}

// The box the World built for an object, in the form the generator checks with.
OrientedBox WorldBox(const SceneObject& object) {
  OrientedBox box;
  box.center_m = object.X_WO.translation().head<2>();
  const Eigen::Matrix3d R = object.X_WO.linear();
  box.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  box.size_m = object.size_O_m;
  box.z_min_m = object.X_WO.translation().z() - 0.5 * object.size_O_m.z();
  return box;
}

// No two placed models and no model and wall or pillar share volume (2 mm of rounding
// allowed).
void CheckNoOverlaps(const World& world) {
  std::vector<std::pair<std::string, OrientedBox>> models, structure;
  for (const SceneObject& object : world.objects()) {
    if (!object.asset.empty()) models.emplace_back(object.name, WorldBox(object));
  }
  for (std::size_t i = 0; i < world.description().walls.size(); ++i) {
    for (const OrientedBox& box : WallBoxes(world.description().walls[i])) {
      structure.emplace_back("wall " + std::to_string(i), box);
    }
  }
  for (const Block& pillar : world.description().pillars)
    structure.emplace_back(pillar.name, BlockBox(pillar));
  int overlaps = 0;
  for (std::size_t i = 0; i < models.size(); ++i) {
    for (std::size_t j = i + 1; j < models.size(); ++j) {
      if (BoxesOverlap(models[i].second, models[j].second, -0.002)) {
        UNSCOPED_INFO(models[i].first << " overlaps " << models[j].first);
        ++overlaps;
      }
    }
    for (const auto& [name, box] : structure) {
      if (BoxesOverlap(box, models[i].second, -0.002)) {
        UNSCOPED_INFO(models[i].first << " overlaps " << name);
        ++overlaps;
      }
    }
  }
  CHECK(overlaps == 0);
}

// The World's own free-space query, flooded from the origin on a 0.2 m grid.
void CheckReachable(const World& world) {
  const FreeCells cells = SampleFreeCells(world.bounds(), 0.2, [&](const Eigen::Vector2d& p) {
    return world.IsFree(p.x(), p.y(), 0.3);
  });
  const ReachReport reach = MeasureReach(cells, Eigen::Vector2d::Zero());
  CHECK(reach.start_free);
  INFO("free " << reach.free_m2 << " m2, reachable " << reach.reachable_m2 << " m2");
  // The generator opens every pocket above 0.1 m2 on its finer grid; this coarser grid
  // with the World's rim test can differ by a few cells at narrow gaps.
  CHECK(reach.reachable_share() >= 0.98);
}

}  // namespace

TEST_CASE("generated scenes load with the strict loader and keep the scene promises") {
  for (const SceneKind kind : {SceneKind::kOffice, SceneKind::kLab, SceneKind::kWarehouse}) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      const SceneGeneratorOptions options = Options(kind, seed);
      INFO(GenerateCommand(options));
      const GeneratedScene scene = Generate(options);
      const fs::path file =
          ScratchFile(std::string(ToString(kind)) + "_" + std::to_string(seed) + ".yaml");
      std::ofstream(file) << GeneratedSceneYaml(scene, options);
      const auto start = std::chrono::steady_clock::now();
      auto world = World::Load(file.string());
      REQUIRE(world.ok());
      std::cerr << GenerateCommand(options) << ": " << world->description().objects.size()
                << " objects, " << world->description().posters.size() << " posters, "
                << world->geometry().TriangleCount() << " triangles, loaded in "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                << " s\n";
      CHECK(world->IsFree(0.0, 0.0, 0.3));
      CHECK(world->lamp_groups().size() >= 2);
      CHECK(world->bounds().Contains(Eigen::Vector2d::Zero()));
      CHECK_FALSE(world->description().objects.empty());
      CHECK(scene.reachable_share > 0.99);
      // Doors: openings between rooms or door models on the outer walls.
      int doors = 0;
      for (const Wall& wall : world->description().walls) doors += wall.openings.empty() ? 0 : 1;
      for (const PlacedObject& object : world->description().objects)
        doors += object.label == "door";
      CHECK(doors >= 1);
      CheckNoOverlaps(*world);
      CheckReachable(*world);
    }
  }
}

TEST_CASE("the same options give the same bytes and another seed another layout") {
  for (const SceneKind kind : {SceneKind::kOffice, SceneKind::kLab, SceneKind::kWarehouse}) {
    INFO(ToString(kind));
    const std::string first = GeneratedSceneYaml(Generate(Options(kind, 5)), Options(kind, 5));
    const std::string again = GeneratedSceneYaml(Generate(Options(kind, 5)), Options(kind, 5));
    CHECK(first == again);
    CHECK(first.rfind("# Generated by `vireloc scene generate --kind " +
                          std::string(ToString(kind)) + " --seed 5`",
                      0) == 0);
    const GeneratedScene five = Generate(Options(kind, 5));
    const GeneratedScene six = Generate(Options(kind, 6));
    bool differs = five.description.objects.size() != six.description.objects.size();
    for (std::size_t i = 0; !differs && i < five.description.objects.size(); ++i) {
      differs =
          (five.description.objects[i].position_m - six.description.objects[i].position_m).norm() >
          0.01;
    }
    CHECK(differs);
  }
}

TEST_CASE("the poster density changes the posters only") {
  for (const SceneKind kind : {SceneKind::kOffice, SceneKind::kLab, SceneKind::kWarehouse}) {
    INFO(ToString(kind));
    SceneGeneratorOptions none = Options(kind, 4), dense = Options(kind, 4);
    none.posters_per_10m = 0.0;
    dense.posters_per_10m = 3.0;
    const GeneratedScene without = Generate(none), with = Generate(dense),
                         usual = Generate(Options(kind, 4));
    CHECK(without.description.posters.empty());
    CHECK(with.description.posters.size() > usual.description.posters.size());
    CHECK(usual.description.posters.size() > 0);
    // About the asked density: 3 per 10 m of usable wall.
    CHECK(with.posters.wanted == std::lround(3.0 * with.posters.wall_length_m / 10.0));
    CHECK(with.posters.hung >= 0.8 * with.posters.wanted);
    REQUIRE(without.description.objects.size() == with.description.objects.size());
    for (std::size_t i = 0; i < with.description.objects.size(); ++i) {
      CHECK(without.description.objects[i].position_m == with.description.objects[i].position_m);
    }
    CHECK(GeneratedSceneYaml(with, dense).find("--poster-density 3") != std::string::npos);
  }
}

TEST_CASE("a given size is used and a size the layout cannot use is refused") {
  SceneGeneratorOptions options = Options(SceneKind::kLab, 1);
  options.size_m = Eigen::Vector2d(12.0, 9.0);
  const GeneratedScene lab = Generate(options);
  const auto& floor = lab.description.floors.front().polygon_m;
  CHECK(floor[2].x() - floor[0].x() == Approx(12.0));
  CHECK(floor[2].y() - floor[0].y() == Approx(9.0));
  options.size_m = Eigen::Vector2d(5.0, 4.0);
  const Status small = ValidateSceneGeneratorOptions(options);
  REQUIRE_FALSE(small.ok());
  CHECK(small.message().find("--size 5x4") != std::string::npos);
  options.size_m.reset();
  options.posters_per_10m = -1.0;
  const Status negative = ValidateSceneGeneratorOptions(options);
  REQUIRE_FALSE(negative.ok());
  CHECK(negative.message().find("--poster-density") != std::string::npos);
  CHECK_FALSE(ParseSceneKind("hall").ok());
  CHECK(ParseSceneKind("hall").message().find("--kind hall") != std::string::npos);
}

TEST_CASE("the scene writer's text parses back to the same description") {
  const GeneratedScene scene = Generate(Options(SceneKind::kOffice, 2));
  const std::string text = SceneYaml(scene.description, {"a header"});
  auto parsed = ParseSceneText(text, "generated.yaml");
  REQUIRE(parsed.ok());
  const SceneDescription& a = scene.description;
  const SceneDescription& b = *parsed;
  CHECK(b.name == a.name);
  CHECK(b.description == a.description);
  REQUIRE(b.objects.size() == a.objects.size());
  REQUIRE(b.walls.size() == a.walls.size());
  REQUIRE(b.posters.size() == a.posters.size());
  REQUIRE(b.lamps.size() == a.lamps.size());
  REQUIRE(b.materials.size() == a.materials.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    CHECK(b.objects[i].asset == a.objects[i].asset);
    CHECK(b.objects[i].position_m == a.objects[i].position_m);
    CHECK(b.objects[i].yaw_deg == a.objects[i].yaw_deg);
    CHECK(b.objects[i].scale == a.objects[i].scale);
  }
  for (std::size_t i = 0; i < a.walls.size(); ++i)
    CHECK(b.walls[i].openings.size() == a.walls[i].openings.size());
  CHECK(FormatSceneNumber(-0.0001) == "0");
  CHECK(FormatSceneNumber(2.5) == "2.5");
  CHECK(FormatSceneNumber(3.0) == "3");
  CHECK(FormatSceneNumber(-1.23456) == "-1.235");
}

}  // namespace vireloc::sim
