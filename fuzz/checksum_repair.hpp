// Random mutations of a checksummed file almost always stop at the checksum. To reach
// the parsers behind it, the binary targets recompute every checksum of the mutated
// bytes when the input's first byte is odd (the rest is the file); an even first byte
// feeds the rest as it is, so the checksum checks are fuzzed too. Each function
// repairs what it can find and leaves bytes it cannot frame alone.
#pragma once

#include <cstdint>
#include <vector>

namespace vireloc::fuzz {

// The VisualMap file: the header CRC, each framed section's payload CRC, and inside an
// OBJM section the object map's own trailing CRC.
void RepairMapChecksums(std::vector<std::uint8_t>* bytes);
// The vocabulary file: payload CRC and header CRC.
void RepairVocabularyChecksums(std::vector<std::uint8_t>* bytes);
// An object section payload (ObjectMap::Serialize): its trailing CRC.
void RepairObjectSectionChecksum(std::vector<std::uint8_t>* bytes);

// Splits the mode byte off: true when the checksums are to be repaired.
bool TakeRepairFlag(const std::uint8_t** data, std::size_t* size);

}  // namespace vireloc::fuzz
