// Fuzz target `keypoints`: LoadKeyPointsJson, the key points file of `vireloc plan
// --mode keypoints` and of scenario paths.
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "vireloc/mapping_planner.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  (void)LoadKeyPointsJson(WriteScratch("keypoints.json", file.data(), file.size()));
}

}  // namespace vireloc::fuzz
