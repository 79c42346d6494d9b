// Textures for the generated surfaces: real photographs from the KDE wallpaper
// package (plasma-workspace-wallpapers) by name, or procedural patterns. Only that
// folder is searched, so scenes cannot pull in the pictures reserved for training
// the ORB vocabulary (mate-backgrounds, opencv-doc).
#pragma once

#include <optional>
#include <string>

#include "renderers/common/scene_geometry.hpp"
#include "sim/world/scene_description.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct SurfaceTextureOptions {
  std::string wallpaper_dir = "/usr/share/wallpapers";
  int max_photo_side_px = 640;
  int procedural_side_px = 512;
};

// <wallpaper_dir>/<name>/contents/images/<file>: the smallest landscape picture whose
// longer side is at least wanted_side_px (file names are "<w>x<h>.jpg").
Result<std::string> WallpaperPath(const std::string& wallpaper_dir, const std::string& name,
                                  int wanted_side_px);

// Nothing for plain colours; an error names the material and the missing picture.
Result<std::optional<render::Texture>> SurfaceTexture(const SurfaceMaterial& material,
                                                      const SurfaceTextureOptions& options);

}  // namespace vireloc::sim
