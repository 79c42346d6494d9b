// CRC-32 (IEEE 802.3, the same value as common/binary_io's Crc32) computed eight
// bytes at a time ("slicing-by-8"), about 4x faster than the byte-wise table. The
// vocabulary's load budget (a 4 MB tree in a few ms) needs it; the result is
// interchangeable with Crc32, which the tests check. A candidate to move into common/.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vireloc::internal {

std::uint32_t Crc32Slicing8(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace vireloc::internal
