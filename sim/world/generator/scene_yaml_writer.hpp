// Writes a SceneDescription as a scene file scene_parser.hpp reads back (World::Load),
// in the shipped scenes' layout: one item per line in flow style, lengths to the
// millimetre, keys left out where they hold the parser's default. The text depends on
// the description only, so the same description is always the same bytes.
#pragma once

#include <string>
#include <vector>

#include "sim/world/scene_description.hpp"

namespace vireloc::sim {

// `header_lines` become "# ..." comments at the top.
std::string SceneYaml(const SceneDescription& scene, const std::vector<std::string>& header_lines);

// A number as the scene files write it: at most 3 decimals, no trailing zeros, no "-0".
std::string FormatSceneNumber(double value);

}  // namespace vireloc::sim
