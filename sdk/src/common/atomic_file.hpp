// Whole-file reads and atomic writes. A write goes to a temporary file beside the
// target, is flushed to disk, then renamed over the target, so a crash or an
// interrupted run leaves either the old file or the new one, never half of one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vireloc/status.hpp"

namespace vireloc::internal {

Status WriteFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);
Result<std::vector<std::uint8_t>> ReadWholeFile(const std::string& path);

}  // namespace vireloc::internal
