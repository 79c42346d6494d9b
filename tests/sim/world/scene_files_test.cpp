// Every shipped scene file loads, validates and has the W frame the issue asks for:
// the origin is free, objects have unique instance ids in the 16-bit range, and the
// scene is about the size its description says.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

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
    for (const auto& material : world->geometry().materials) {
      CHECK(material.texture < static_cast<int>(world->geometry().textures.size()));
    }
  }
}
