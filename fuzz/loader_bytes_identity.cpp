// LoaderBytes for the text and image targets: the fuzz input is the file itself.
#include "fuzz_target.hpp"

namespace vireloc::fuzz {

std::vector<std::uint8_t> LoaderBytes(const std::uint8_t* data, std::size_t size) {
  return std::vector<std::uint8_t>(data, data + size);
}

}  // namespace vireloc::fuzz
