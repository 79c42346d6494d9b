// The two functions every fuzz target defines (one target per *_fuzz.cpp). The
// libFuzzer build calls them from LLVMFuzzerTestOneInput (fuzz_entry.cpp); the replay
// executables of the normal build call the same entry on the regression inputs under
// tests/data/fuzz/<target>/ (replay_main.cpp), so a crash found once stays fixed.
//
// A loader's documented failure (an error Result) is an answer, not a finding; a crash,
// undefined behaviour, an exception escaping a loader or a broken round trip is one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vireloc::fuzz {

// The file the loader reads, made from the fuzz input: for the checksummed binary
// formats the first byte chooses whether to repair the checksums (checksum_repair.hpp);
// for text formats it is the input itself.
std::vector<std::uint8_t> LoaderBytes(const std::uint8_t* data, std::size_t size);

// Feeds `file` to the real loader entry point, and what loads to its first users.
void Exercise(const std::vector<std::uint8_t>& file);

// Stops the process loudly: an invariant of ours broke (libFuzzer saves the input).
[[noreturn]] void Broken(const char* what);

}  // namespace vireloc::fuzz
