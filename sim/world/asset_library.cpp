#include "sim/world/asset_library.hpp"

#include <filesystem>

#include "sim/world/asset_import.hpp"

namespace vireloc::sim {

AssetLibrary::AssetLibrary(AssetLibraryOptions options) : options_(std::move(options)) {}

Result<AssetLibrary::Pack*> AssetLibrary::OpenPack(const std::string& pack) {
  if (auto it = packs_.find(pack); it != packs_.end()) return &it->second;
  const std::string path = options_.furniture_dir + "/" + pack + ".sh3f";
  if (!std::filesystem::exists(path)) {
    return Status::Error("furniture pack '" + pack + "' not found (no file " + path + ")");
  }
  auto archive = ZipArchive::Open(path);
  if (!archive) return archive.status();
  auto text = (*archive)->Read("PluginFurnitureCatalog.properties");
  if (!text) return text.status();
  auto catalog = ParseFurnitureCatalog(std::string(text->begin(), text->end()), pack,
                                       path + ": PluginFurnitureCatalog.properties");
  if (!catalog) return catalog.status();
  Pack& stored = packs_[pack];
  stored.archive = *archive;
  stored.catalog = std::move(catalog).value();
  return &stored;
}

Result<FurnitureEntry> AssetLibrary::Entry(const std::string& reference) {
  auto parts = SplitAssetReference(reference);
  if (!parts) return parts.status();
  auto pack = OpenPack(parts->first);
  if (!pack) return pack.status();
  const auto& entries = (*pack)->catalog.entries;
  const auto it = entries.find(parts->second);
  if (it == entries.end()) {
    return Status::Error("asset '" + reference + "': pack '" + parts->first + "' has no model '" +
                         parts->second + "'");
  }
  return it->second;
}

Result<std::shared_ptr<const Asset>> AssetLibrary::Get(const std::string& reference) {
  if (auto it = assets_.find(reference); it != assets_.end()) return it->second;
  auto entry = Entry(reference);
  if (!entry) return entry.status();
  Pack* pack = *OpenPack(SplitAssetReference(reference)->first);
  auto asset = ImportAsset(*pack->archive, *entry, options_.max_texture_side_px);
  if (!asset) return Status::Error("asset '" + reference + "': " + asset.message());
  asset->reference = reference;
  asset->license = pack->catalog.license;
  auto shared = std::make_shared<const Asset>(std::move(asset).value());
  assets_.emplace(reference, shared);
  return shared;
}

}  // namespace vireloc::sim
