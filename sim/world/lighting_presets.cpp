#include "sim/world/lighting_presets.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace vireloc::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

struct PresetLook {
  double ambient_scale;  // times the scene's day ambient
  bool sun;
  double sun_elevation_deg;  // < 0: keep the scene's
  Eigen::Vector3f sun_tint;
  double sun_scale;
  bool lamps_on;
  Eigen::Vector3f sky_rgb;
};

PresetLook LookOf(LightingPreset preset, bool outdoor) {
  switch (preset) {
    case LightingPreset::kEvening:
      return {0.45, true, 6.0, {1.0f, 0.62f, 0.38f}, 0.6, true, {0.55f, 0.35f, 0.3f}};
    case LightingPreset::kNightLamps:
      return {0.12, false, -1.0, {1, 1, 1}, 0.0, true, {0.02f, 0.02f, 0.05f}};
    case LightingPreset::kDark:
      return {0.04, false, -1.0, {1, 1, 1}, 0.0, false, {0.0f, 0.0f, 0.01f}};
    case LightingPreset::kDay:
    default:
      // Street lamps are off in daylight; indoor lamps are on.
      return {1.0, true, -1.0, {1, 1, 1}, 1.0, !outdoor, {0.55f, 0.7f, 0.9f}};
  }
}

}  // namespace

Result<LightingPreset> LightingPresetFromName(const std::string& name) {
  if (name == "day") return LightingPreset::kDay;
  if (name == "evening") return LightingPreset::kEvening;
  if (name == "night_lamps") return LightingPreset::kNightLamps;
  if (name == "dark") return LightingPreset::kDark;
  return Status::Error("lighting preset '" + name + "': must be one of day, evening, night_lamps, dark");
}

std::string LightingPresetName(LightingPreset preset) {
  switch (preset) {
    case LightingPreset::kEvening: return "evening";
    case LightingPreset::kNightLamps: return "night_lamps";
    case LightingPreset::kDark: return "dark";
    case LightingPreset::kDay:
    default: return "day";
  }
}

Status CheckLightingSpec(const LightingSpec& spec, const SceneDescription& scene,
                         const std::string& where) {
  auto out_of = [&](const std::string& field, double value, const std::string& rule) {
    return Status::Error(where + ": " + field + " = " + std::to_string(value) + ": " + rule);
  };
  if (spec.sun_elevation_deg && !(std::abs(*spec.sun_elevation_deg) <= 90.0)) {
    return out_of("sun_elevation_deg", *spec.sun_elevation_deg, "must be in [-90, 90]");
  }
  if (spec.sun_azimuth_deg && !(std::abs(*spec.sun_azimuth_deg) <= 360.0)) {
    return out_of("sun_azimuth_deg", *spec.sun_azimuth_deg, "must be in [-360, 360]");
  }
  if (spec.ambient && !(*spec.ambient >= 0.0 && *spec.ambient <= 2.0)) {
    return out_of("ambient", *spec.ambient, "must be in [0, 2]");
  }
  if (spec.exposure && !(*spec.exposure > 0.0 && *spec.exposure <= 16.0)) {
    return out_of("exposure", *spec.exposure, "must be in (0, 16]");
  }
  std::set<std::string> groups;
  for (const LampSpec& lamp : scene.lamps) groups.insert(lamp.group);
  for (const auto& [group, on] : spec.lamp_groups) {
    if (groups.count(group) == 0) {
      std::string known;
      for (const std::string& g : groups) known += (known.empty() ? "" : ", ") + g;
      return Status::Error(where + ": lamp group '" + group + "' is not in scene '" + scene.name +
                           "' (groups: " + (known.empty() ? "none" : known) + ")");
    }
  }
  return Status::Ok();
}

Eigen::Vector3f SunDirection_W(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * kDegToRad, az = azimuth_deg * kDegToRad;
  const Eigen::Vector3d towards_sun(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  return (-towards_sun).cast<float>();
}

render::Lighting MakeLighting(const SceneDescription& scene, const LightingSpec& spec) {
  const PresetLook look = LookOf(spec.preset, scene.outdoor);
  render::Lighting lighting;
  lighting.ambient_rgb = scene.ambient_rgb * static_cast<float>(look.ambient_scale);
  if (spec.ambient) lighting.ambient_rgb = Eigen::Vector3f::Constant(static_cast<float>(*spec.ambient));
  lighting.sky_rgb = scene.outdoor ? look.sky_rgb : Eigen::Vector3f(0.05f, 0.05f, 0.05f);

  double elevation_deg = look.sun_elevation_deg >= 0.0 ? look.sun_elevation_deg : scene.sun.elevation_deg;
  if (spec.sun_elevation_deg) elevation_deg = std::clamp(*spec.sun_elevation_deg, -90.0, 90.0);
  const double azimuth_deg = spec.sun_azimuth_deg.value_or(scene.sun.azimuth_deg);
  const bool sun_requested = look.sun || spec.sun_elevation_deg.has_value();
  lighting.sun_enabled = sun_requested && elevation_deg > 0.0 && scene.sun.intensity > 0.0;
  lighting.sun_direction_W = SunDirection_W(std::max(elevation_deg, 1.0), azimuth_deg);
  lighting.sun_color_rgb = scene.sun.color_rgb.cwiseProduct(look.sun_tint);
  // A low sun is weaker (longer path through the air); continuous in elevation.
  const double height_factor = std::clamp(std::sin(elevation_deg * kDegToRad) / std::sin(25.0 * kDegToRad), 0.15, 1.0);
  lighting.sun_intensity = static_cast<float>(scene.sun.intensity * (look.sun ? look.sun_scale : 1.0) * height_factor);
  lighting.sun_shadows = scene.outdoor;

  for (const LampSpec& spec_lamp : scene.lamps) {
    render::Lamp lamp;
    lamp.kind = spec_lamp.kind == LampKindSpec::kSpot ? render::LampKind::kSpot : render::LampKind::kPoint;
    lamp.position_W = spec_lamp.position_m.cast<float>();
    lamp.direction_W = spec_lamp.direction.cast<float>();
    lamp.cone_half_angle_rad = static_cast<float>(spec_lamp.cone_half_angle_deg * kDegToRad);
    lamp.color_rgb = spec_lamp.color_rgb;
    lamp.intensity = static_cast<float>(spec_lamp.intensity);
    lamp.range_m = static_cast<float>(spec_lamp.range_m);
    const auto override_on = spec.lamp_groups.find(spec_lamp.group);
    lamp.on = override_on != spec.lamp_groups.end() ? override_on->second : look.lamps_on;
    lighting.lamps.push_back(lamp);
  }
  lighting.exposure = static_cast<float>(spec.exposure.value_or(1.0));
  return lighting;
}

}  // namespace vireloc::sim
