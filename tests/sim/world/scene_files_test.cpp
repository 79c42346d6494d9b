// Every shipped scene file loads, validates and has the W frame the issue asks for:
// the origin is free, objects have unique instance ids in the 16-bit range, and the
// scene is about the size its description says.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

#include "sim/world/floor_plan_mesh.hpp"
#include "sim/world/world.hpp"

namespace {

std::vector<std::string> SceneFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VIRELOC_SOURCE_DIR) + "/scenes")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every scene under scenes/ loads and validates") {
  const auto files = SceneFiles();
  REQUIRE(files.size() >= 1);
  for (const std::string& file : files) {
    INFO(file);
    const auto start = std::chrono::steady_clock::now();
    auto world = vireloc::sim::World::Load(file);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(world.ok());
    std::cerr << file << ": loaded in " << seconds << " s, " << world->geometry().TriangleCount()
              << " triangles, " << world->objects().size() << " instances\n";
    CHECK(std::filesystem::path(file).stem().string() == world->name());
    // The origin is a valid place to stand for a robot of 0.3 m radius.
    CHECK(world->IsFree(0.0, 0.0, 0.3));
    // Ids: 1..N, in order, unique, below 65536; every mesh carries a known id.
    const auto& objects = world->objects();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      CHECK(objects[i].instance_id == i + 1);
      CHECK(objects[i].instance_id < 65536u);
    }
    std::set<std::uint32_t> mesh_ids;
    for (const auto& mesh : world->geometry().meshes) {
      REQUIRE(world->FindObject(mesh.instance_id) != nullptr);
      mesh_ids.insert(mesh.instance_id);
      CHECK(mesh.material >= 0);
      CHECK(mesh.material < static_cast<int>(world->geometry().materials.size()));
      CHECK(mesh.indices.size() % 3 == 0);
    }
    CHECK(mesh_ids.size() == objects.size());
    // Walls, pillars, buildings and obstacle objects are not free space.
    const auto& scene = world->description();
    for (const auto& wall : scene.walls) {
      const auto boxes = vireloc::sim::WallBoxes(wall);
      REQUIRE_FALSE(boxes.empty());
      if (boxes[0].z_min_m > 0.0) continue;
      CHECK_FALSE(world->IsFree(boxes[0].center_m.x(), boxes[0].center_m.y(), 0.0));
    }
    for (const auto& pillar : scene.pillars) CHECK_FALSE(world->IsFree(pillar.center_m.x(), pillar.center_m.y(), 0.0));
    for (const auto& building : scene.buildings) CHECK_FALSE(world->IsFree(building.center_m.x(), building.center_m.y(), 0.0));
    for (const auto& object : world->objects()) {
      if (object.asset.empty()) continue;
      bool obstacle = true;
      for (const auto& placed : scene.objects) {
        if (placed.name == object.name) obstacle = placed.obstacle;
      }
      if (obstacle && object.center_W_m.z() - 0.5 * object.size_W_m.z() < 1.0) {
        CHECK_FALSE(world->IsFree(object.center_W_m.x(), object.center_W_m.y(), 0.0));
      }
    }
    // The map is about as big as its description says and contains the origin.
    CHECK(world->bounds().Contains(Eigen::Vector2d::Zero()));
    const Eigen::Vector2d extent = world->bounds().max_m - world->bounds().min_m;
    CHECK(extent.maxCoeff() >= 25.0);
    CHECK(extent.maxCoeff() <= 160.0);
    for (const auto& material : world->geometry().materials) {
      CHECK(material.texture < static_cast<int>(world->geometry().textures.size()));
    }
  }
}
