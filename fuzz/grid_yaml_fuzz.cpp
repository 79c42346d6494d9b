// Fuzz target `grid_yaml`: LoadGridMap on a fuzzed map_server YAML beside a valid PGM
// (grid.pgm, which the seeds name).
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "tiny_fixtures.hpp"
#include "vireloc/grid_map.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  static const bool image_written = [] {
    const std::vector<std::uint8_t> pgm = TinyGridPgm();
    WriteScratch("grid.pgm", pgm.data(), pgm.size());
    return true;
  }();
  (void)image_written;
  (void)LoadGridMap(WriteScratch("grid.yaml", file.data(), file.size()));
}

}  // namespace vireloc::fuzz
