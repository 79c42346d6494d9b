// Turning encoded pictures (JPEG/PNG from a file or a ZIP member) into the RGB8
// textures the renderers take, downscaled so big photographs do not cost memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

// Decodes with OpenCV; the longer side is reduced to max_side_px (area filter) when larger.
// `source` names the picture in errors.
Result<render::Texture> DecodeTexture(const std::vector<std::uint8_t>& encoded, int max_side_px,
                                      const std::string& source);

Result<render::Texture> LoadTextureFile(const std::string& path, int max_side_px);

}  // namespace vireloc::sim
