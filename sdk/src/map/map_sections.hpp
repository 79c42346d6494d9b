// The visual map file's framing: a header, then tagged sections, each with its own
// length and CRC-32, so components add sections without touching the others and a
// damaged section is named in the error.
//
//   header:  magic "VMAP" (u32), version (u32), section_count (u32),
//            header_crc (u32, CRC-32 of the 12 bytes before it)
//   section: tag (4 ASCII bytes), payload_bytes (u64), payload_crc (u32), payload
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc::internal {

struct SectionView {
  std::string tag;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

struct SectionBytes {
  std::string tag;
  std::vector<std::uint8_t> bytes;
};

// "tag = 'ab': must be 4 printable ASCII characters", or Ok.
Status ValidateSectionTag(const std::string& tag);

std::vector<std::uint8_t> WriteSections(std::uint32_t version,
                                        const std::vector<SectionBytes>& sections);

// Checks header, version, every section's bounds and checksum, and that no tag
// repeats. The views point into `bytes`.
Result<std::vector<SectionView>> ReadSections(const std::vector<std::uint8_t>& bytes,
                                              std::uint32_t expected_version,
                                              const std::string& what);

}  // namespace vireloc::internal
