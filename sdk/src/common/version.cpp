#include "vireloc/version.hpp"

namespace vireloc {

const char* Version() { return VIRELOC_VERSION_STRING; }

}  // namespace vireloc
