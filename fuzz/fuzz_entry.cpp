// libFuzzer's entry, and the replay executables' (same function, same checks).
#include <cstdio>
#include <cstdlib>

#include "fuzz_target.hpp"

namespace vireloc::fuzz {

void Broken(const char* what) {
  std::fprintf(stderr, "vireloc fuzz: broken invariant: %s\n", what);
  std::abort();
}

}  // namespace vireloc::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vireloc::fuzz::Exercise(vireloc::fuzz::LoaderBytes(data, size));
  return 0;
}
