// Fuzz target `scene`: ParseSceneText, what World::Load runs on a scene file (the
// models it names are loaded later, by the world, and are not fuzzed here).
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "sim/world/scene_parser.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  (void)sim::ParseSceneText(Text(file.data(), file.size()), "fuzz_scene.yaml");
}

}  // namespace vireloc::fuzz
