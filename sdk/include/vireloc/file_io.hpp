/// @file
/// Whole-file reads and atomic writes, as the SDK writes its own map files: a write
/// goes to a temporary file beside the target (PATH.tmp.PID), is flushed to disk,
/// then renamed over the target, so a crash or an interrupted run leaves either the old
/// file or the new one, never half of one. Robots and tools writing files beside a map
/// use the same.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc {

/// Writes `bytes` to `path` atomically; errors name the path and the system's reason.
Status WriteFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

/// The whole file; errors name the path (missing, not a regular file, unreadable).
Result<std::vector<std::uint8_t>> ReadWholeFile(const std::string& path);

/// CRC-32 (IEEE 802.3 polynomial, zlib's) of a byte range, continuing from `crc`.
std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace vireloc
