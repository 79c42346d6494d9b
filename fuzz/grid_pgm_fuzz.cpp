// Fuzz target `grid_pgm`: LoadGridMap on a valid map_server YAML naming a fuzzed image
// (PGM seeds; any format OpenCV reads is accepted by the loader).
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "tiny_fixtures.hpp"
#include "vireloc/grid_map.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  static const std::string yaml = [] {
    const std::vector<std::uint8_t> text = TinyGridYaml("grid_image.pgm");
    return WriteScratch("grid_image.yaml", text.data(), text.size());
  }();
  WriteScratch("grid_image.pgm", file.data(), file.size());
  (void)LoadGridMap(yaml);
}

}  // namespace vireloc::fuzz
