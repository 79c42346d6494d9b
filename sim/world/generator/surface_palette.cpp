#include "sim/world/generator/surface_palette.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace vireloc::sim {
namespace {

// The photographs the shipped scenes hang (scenes/ASSETS.md): plasma-workspace-wallpapers.
const std::vector<std::string> kPhotos = {"Autumn",     "BytheWater", "ColdRipple",  "FallenLeaf",
                                          "Path",       "Kite",       "EveningGlow", "OneStandsOut",
                                          "summer_1am", "Grey",       "DarkestHour", "PastelHills"};

float RoundColor(double value) {
  return static_cast<float>(std::round(std::clamp(value, 0.0, 1.0) * 100.0) / 100.0);
}

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

std::string AddVariedMaterial(SceneDescription& scene, const std::string& name,
                              const SurfaceStyle& style, SeededRandom& rng) {
  SurfaceMaterial material;
  material.name = name;
  material.kind = SurfaceKind::kProcedural;
  material.pattern = style.pattern;
  const Eigen::Vector3f base = rng.Pick(style.colors_rgb);
  // A common brightness shift and a smaller tint: the drawn colour stays of its kind
  // (a beige stays beige) while no two seeds share it.
  const double brightness = rng.Uniform(-0.05, 0.05);
  for (int channel = 0; channel < 3; ++channel) {
    material.color_rgb[channel] = RoundColor(base[channel] + brightness + rng.Uniform(-0.03, 0.03));
  }
  material.seed = static_cast<std::uint32_t>(rng.Between(1, 99999));
  material.tile_m = style.tile_m;
  material.specular = style.specular;
  scene.materials.push_back(material);
  return name;
}

std::string AddPlainMaterial(SceneDescription& scene, const std::string& name,
                             const Eigen::Vector3f& color_rgb, float specular) {
  SurfaceMaterial material;
  material.name = name;
  material.color_rgb = color_rgb;
  material.specular = specular;
  scene.materials.push_back(material);
  return name;
}

std::vector<std::string> AddPhotoMaterials(SceneDescription& scene) {
  std::vector<std::string> names;
  for (const std::string& photo : kPhotos) {
    SurfaceMaterial material;
    material.name = "photo_" + Lower(photo);
    material.kind = SurfaceKind::kPhoto;
    material.photo = photo;
    material.color_rgb = Eigen::Vector3f::Ones();
    scene.materials.push_back(material);
    names.push_back(material.name);
  }
  return names;
}

void DropUnusedMaterials(SceneDescription& scene) {
  std::set<std::string> used;
  for (const auto* areas : {&scene.floors, &scene.ceilings}) {
    for (const FloorArea& area : *areas) used.insert(area.material);
  }
  for (const Wall& wall : scene.walls) used.insert(wall.material);
  for (const auto* blocks : {&scene.pillars, &scene.buildings}) {
    for (const Block& block : *blocks) {
      used.insert(block.material);
      used.insert(block.roof_material);
    }
  }
  for (const Poster& poster : scene.posters) used.insert(poster.material);
  for (const Lane& lane : scene.lanes) used.insert(lane.material);
  auto& materials = scene.materials;
  materials.erase(std::remove_if(materials.begin(), materials.end(),
                                 [&](const SurfaceMaterial& m) { return used.count(m.name) == 0; }),
                  materials.end());
}

}  // namespace vireloc::sim
