// The SDK's own use of the public file helpers (vireloc/file_io.hpp).
#pragma once

#include "vireloc/file_io.hpp"

namespace vireloc::internal {

using ::vireloc::ReadWholeFile;
using ::vireloc::WriteFileAtomically;

}  // namespace vireloc::internal
