// The materials of a generated scene: procedural floors, walls and ceilings whose
// colours and texture seeds vary with the scene's seed (so two generated offices do not
// share one carpet), and the photo materials its posters draw from: the KDE wallpapers
// the shipped scenes use (never the pictures that train the ORB vocabulary).
#pragma once

#include <string>
#include <vector>

#include "sim/world/generator/seeded_random.hpp"
#include "sim/world/scene_description.hpp"

namespace vireloc::sim {

// A procedural surface: the pattern, a few typical colours (one is drawn, then jittered)
// and its texture repeat.
struct SurfaceStyle {
  ProceduralPattern pattern = ProceduralPattern::kNoise;
  std::vector<Eigen::Vector3f> colors_rgb;
  double tile_m = 2.0;
  float specular = 0.05f;
};

// Adds material `name` in the style, its colour and seed drawn from `rng`; returns the name.
std::string AddVariedMaterial(SceneDescription& scene, const std::string& name,
                              const SurfaceStyle& style, SeededRandom& rng);
// A flat colour (rack paint, door frames).
std::string AddPlainMaterial(SceneDescription& scene, const std::string& name,
                             const Eigen::Vector3f& color_rgb, float specular);
// One material per shipped wallpaper ("photo_autumn" ...); returns their names.
std::vector<std::string> AddPhotoMaterials(SceneDescription& scene);
// Drops the materials nothing refers to, so the file lists only what it draws.
void DropUnusedMaterials(SceneDescription& scene);

}  // namespace vireloc::sim
