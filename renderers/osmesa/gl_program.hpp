// Compiling and linking GLSL programs with errors that carry the driver's log.
// Handles are plain integers so this header stays free of GL types.
#pragma once

#include <cstdint>
#include <string>

#include "vireloc/status.hpp"

namespace vireloc::render {

// Needs a current GL context. `name` labels error messages. An empty
// `fragment_source` builds a depth-only program.
Result<std::uint32_t> BuildGlProgram(const std::string& name, const std::string& vertex_source,
                                     const std::string& fragment_source);

// Uniform location in `program`, -1 if the linker removed it (then glUniform* ignores it).
int UniformLocation(std::uint32_t program, const char* uniform_name);

// The first pending GL error as text ("" when none), for failing loudly after setup.
std::string PendingGlError();

}  // namespace vireloc::render
