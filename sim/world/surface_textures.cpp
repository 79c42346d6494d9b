#include "sim/world/surface_textures.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "sim/world/procedural_texture.hpp"
#include "sim/world/texture_image.hpp"

namespace vireloc::sim {

namespace {

// The longer side of a wallpaper file named "<width>x<height>.<ext>", 0 if unnamed so.
int LongerSideFromName(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const auto x = stem.find('x');
  if (x == std::string::npos) return 0;
  try {
    return std::max(std::stoi(stem.substr(0, x)), std::stoi(stem.substr(x + 1)));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

Result<std::string> WallpaperPath(const std::string& wallpaper_dir, const std::string& name,
                                  int wanted_side_px) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(wallpaper_dir) / name / "contents" / "images";
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    return Status::Error("photo '" + name + "': no wallpaper folder " + folder.string() +
                         " (is plasma-workspace-wallpapers installed?)");
  }
  // Decoding a 5K picture to shrink it costs far more than reading a smaller one: take
  // the smallest landscape picture at least wanted_side_px long, else the largest.
  std::vector<std::pair<int, fs::path>> pictures;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string extension = entry.path().extension().string();
    if (extension != ".jpg" && extension != ".png") continue;
    const std::string stem = entry.path().stem().string();
    const auto x = stem.find('x');
    const bool portrait = x != std::string::npos && LongerSideFromName(entry.path()) != 0 &&
                          std::atoi(stem.c_str()) < std::atoi(stem.c_str() + x + 1);
    if (!portrait) pictures.emplace_back(LongerSideFromName(entry.path()), entry.path());
  }
  if (pictures.empty()) return Status::Error("photo '" + name + "': no landscape .jpg or .png in " + folder.string());
  std::sort(pictures.begin(), pictures.end());
  for (const auto& [side_px, path] : pictures) {
    if (side_px >= wanted_side_px) return path.string();
  }
  return pictures.back().second.string();
}

Result<std::optional<render::Texture>> SurfaceTexture(const SurfaceMaterial& material,
                                                      const SurfaceTextureOptions& options) {
  switch (material.kind) {
    case SurfaceKind::kPhoto: {
      auto path = WallpaperPath(options.wallpaper_dir, material.photo, options.max_photo_side_px);
      if (!path) return Status::Error("material '" + material.name + "': " + path.message());
      auto texture = LoadTextureFile(*path, options.max_photo_side_px);
      if (!texture) return Status::Error("material '" + material.name + "': " + texture.message());
      return std::optional<render::Texture>(std::move(texture).value());
    }
    case SurfaceKind::kProcedural:
      return std::optional<render::Texture>(
          MakeProceduralTexture(material.pattern, material.seed, options.procedural_side_px));
    case SurfaceKind::kColor:
    default:
      return std::optional<render::Texture>();
  }
}

}  // namespace vireloc::sim
