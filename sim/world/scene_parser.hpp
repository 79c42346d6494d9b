// Reads a scene file (YAML) into a SceneDescription, strictly: an unknown or
// misspelled key, a value of the wrong type, a value out of range or a reference to
// an undefined material is an error naming the file, the key path, the value and the
// rule. Asset references are only checked for their form here; whether the model
// exists is checked when the World loads it.
//
// The format, top level (every list optional):
//   name: office              description: "..."        outdoor: false
//   ambient_rgb: [r, g, b]    sun: {elevation_deg, azimuth_deg, color_rgb, intensity}
//   materials: {NAME: {color_rgb, photo | procedural, seed, tile_m, specular, emissive_rgb}}
//   floors / ceilings: [{polygon_m: [[x, y], ...], z_m, material}]
//   walls: [{from_m, to_m, openings: [{along_m, width_m, height_m}] | points_m, closed,
//            height_m, thickness_m, material}]
//   pillars / buildings: [{name, center_m, size_m: [x, y, height], yaw_deg, material,
//                          roof_material}]
//   posters: [{name, center_m: [x, y, z], facing_deg, size_m: [w, h], material}]
//   objects: [{name, asset: "<pack>#<key>", label, position_m, elevation_m, yaw_deg,
//              scale, detectable, obstacle}]
//   lamps: [{name, kind: point|spot, position_m, direction, cone_half_angle_deg,
//            color_rgb, intensity, range_m, group, fixture}]
//   lanes: [{name, points_m, width_m, material}]
#pragma once

#include <string>

#include "sim/world/scene_description.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

Result<SceneDescription> ParseSceneFile(const std::string& path);
// `file` names the text in error messages.
Result<SceneDescription> ParseSceneText(const std::string& yaml_text, const std::string& file);

}  // namespace vireloc::sim
