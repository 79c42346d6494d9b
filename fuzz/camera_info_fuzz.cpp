// Fuzz target `camera_info`: LoadCameraInfoFile, the ROS camera_info YAML of `vireloc
// map` and `vireloc relocalize --camera`.
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "vireloc/sensor_files.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  (void)LoadCameraInfoFile(WriteScratch("camera.yaml", file.data(), file.size()));
}

}  // namespace vireloc::fuzz
