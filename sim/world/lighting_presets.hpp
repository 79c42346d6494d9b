// The lighting of a moment, from the scene's lights and a preset (day, evening,
// night_lamps, dark) plus optional continuous overrides. Indoors the sun is only a
// shading term (no shadows: the ceiling would block it); outdoors it casts shadows
// and the preset sets its height and colour.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "sim/world/scene_description.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

enum class LightingPreset { kDay, kEvening, kNightLamps, kDark };

// "day", "evening", "night_lamps", "dark"; anything else is an error listing them.
Result<LightingPreset> LightingPresetFromName(const std::string& name);
std::string LightingPresetName(LightingPreset preset);

struct LightingSpec {
  LightingPreset preset = LightingPreset::kDay;
  std::optional<double> sun_elevation_deg;  // [-90, 90]; <= 0 turns the sun off
  std::optional<double> sun_azimuth_deg;    // counter-clockwise from W's +x
  std::optional<double> ambient;            // grey ambient level [0, 2], replaces the preset's
  std::optional<double> exposure;           // (0, 16]
  std::map<std::string, bool> lamp_groups;  // group -> on/off, over the preset's choice
};

// Checks ranges and that every lamp group exists in the scene. `where` prefixes messages.
Status CheckLightingSpec(const LightingSpec& spec, const SceneDescription& scene,
                         const std::string& where);

// Assumes CheckLightingSpec passed; out-of-range values are clamped.
render::Lighting MakeLighting(const SceneDescription& scene, const LightingSpec& spec);

// The direction sunlight travels for a sun seen at (elevation, azimuth), in W.
Eigen::Vector3f SunDirection_W(double elevation_deg, double azimuth_deg);

}  // namespace vireloc::sim
