// Fuzz target `image`: LoadGrayImageFile, the PNG/JPEG reader of `vireloc map` and
// `vireloc relocalize` (OpenCV's decoders behind our checks).
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "vireloc/sensor_files.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  (void)LoadGrayImageFile(WriteScratch("image", file.data(), file.size()));
}

}  // namespace vireloc::fuzz
