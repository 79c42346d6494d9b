// Fuzz target `scenario`: ParseScenario, what `vireloc run` runs on a scenario file.
// The file sits in the scratch folder; the scene and rig files it names resolve there
// and are missing, which the loader reports like any other error.
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  const std::string path = (ScratchDir() / "fuzz_scenario.yaml").string();
  (void)sim::ParseScenario(Text(file.data(), file.size()), path);
}

}  // namespace vireloc::fuzz
