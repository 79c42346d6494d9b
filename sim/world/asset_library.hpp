// Furniture, plants and vehicles from the SweetHome3D packs, loaded with assimp
// straight from the .sh3f ZIPs and sized to the catalog's real dimensions.
//
// Object frame O of every asset: origin at the centre of the footprint on the floor,
// x forward (the model's front, the catalog's depth), y left (the catalog's width),
// z up (the catalog's height). SweetHome3D models are y-up with the front facing +z;
// the conversion to O happens here once.
//
// One AssetLibrary is owned by one World: repeated objects share one loaded Asset.
// Not thread-safe.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "renderers/common/scene_geometry.hpp"
#include "sim/world/furniture_catalog.hpp"
#include "sim/world/zip_archive.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct AssetMesh {
  std::vector<Eigen::Vector3f> positions_O;
  std::vector<Eigen::Vector3f> normals_O;
  std::vector<Eigen::Vector2f> uvs;  // empty when the mesh has none
  std::vector<std::uint32_t> indices;
  int material = 0;  // index into Asset::materials
};

struct Asset {
  std::string reference;  // "<pack>#<key>"
  std::string license;    // the pack's license
  FurnitureEntry entry;
  std::vector<AssetMesh> meshes;
  std::vector<render::Material> materials;  // texture indices point into textures
  std::vector<render::Texture> textures;
  Eigen::Vector3d min_O = Eigen::Vector3d::Zero();  // bounding box after sizing, metres
  Eigen::Vector3d max_O = Eigen::Vector3d::Zero();
  std::vector<std::string> notes;  // e.g. textures the model names but the ZIP lacks

  Eigen::Vector3d size_m() const { return max_O - min_O; }
  std::size_t TriangleCount() const;
};

struct AssetLibraryOptions {
  std::string furniture_dir = "/usr/share/sweethome3d/furniture";
  int max_texture_side_px = 512;  // model textures are small on screen
};

class AssetLibrary {
 public:
  explicit AssetLibrary(AssetLibraryOptions options = {});

  // Loads (once) and returns the asset; errors name the reference and what is wrong
  // (unknown pack, unknown key, unreadable model).
  Result<std::shared_ptr<const Asset>> Get(const std::string& reference);
  // The catalog entry only, without loading meshes.
  Result<FurnitureEntry> Entry(const std::string& reference);
  // The stems of the .sh3f packs in furniture_dir, sorted (so a choice among them is
  // the same on every run); an error when the folder is missing or holds none.
  Result<std::vector<std::string>> PackNames() const;
  // Every entry of one pack, without loading meshes.
  Result<const FurnitureCatalog*> Catalog(const std::string& pack);
  // The uncompressed size of the asset's model file (its OBJ) in bytes: a cheap measure
  // of its triangle count, read from the ZIP directory without loading the model.
  Result<std::uint64_t> ModelBytes(const std::string& reference);

  // Everything loaded so far, by reference (for credits and statistics).
  const std::map<std::string, std::shared_ptr<const Asset>>& loaded() const { return assets_; }

 private:
  struct Pack {
    std::shared_ptr<ZipArchive> archive;
    FurnitureCatalog catalog;
  };
  Result<Pack*> OpenPack(const std::string& pack);

  AssetLibraryOptions options_;
  std::map<std::string, Pack> packs_;
  std::map<std::string, std::shared_ptr<const Asset>> assets_;
};

}  // namespace vireloc::sim
