// World loading cost per shipped scene: parsing the YAML alone (the baseline) and the
// whole World::Load (textures decoded, models read from the .sh3f ZIPs with assimp,
// geometry generated), as wall and CPU time, with the triangle and texture budget.
#include <ctime>
#include <string>

#include "bench_util.hpp"
#include "sim/world/scene_parser.hpp"
#include "sim/world/world.hpp"

int main() {
  using vireloc::bench::MedianMs;
  using vireloc::bench::PrintJson;
  for (const char* name : {"corridor", "office", "hall", "garage", "park"}) {
    const std::string path = std::string(VIRELOC_SOURCE_DIR) + "/scenes/" + name + ".yaml";
    std::fprintf(stderr, "sim_world_bench: %s\n", name);
    const double parse_ms = MedianMs(3, [&] { (void)vireloc::sim::ParseSceneFile(path); });
    std::size_t triangles = 0, texture_bytes = 0, instances = 0;
    const std::clock_t cpu_start = std::clock();
    const double load_ms = MedianMs(3, [&] {
      auto world = vireloc::sim::World::Load(path);
      if (!world) {
        std::fprintf(stderr, "%s\n", world.message().c_str());
        return;
      }
      triangles = world->geometry().TriangleCount();
      instances = world->objects().size();
      texture_bytes = 0;
      for (const auto& texture : world->geometry().textures) texture_bytes += texture.rgb.size();
    });
    const double cpu_ms = 1000.0 * (std::clock() - cpu_start) / CLOCKS_PER_SEC / 3.0;
    PrintJson(std::string("world_load_ms_") + name, load_ms,
              "\"cpu_ms\": " + std::to_string(cpu_ms) + ", \"parse_only_ms\": " +
                  std::to_string(parse_ms) + ", \"triangles\": " + std::to_string(triangles) +
                  ", \"instances\": " + std::to_string(instances) + ", \"texture_mb\": " +
                  std::to_string(texture_bytes / 1048576.0));
  }
  return 0;
}
