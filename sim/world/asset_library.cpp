#include "sim/world/asset_library.hpp"

#include <algorithm>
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

Result<std::vector<std::string>> AssetLibrary::PackNames() const {
  std::error_code error;
  std::vector<std::string> names;
  for (const auto& item : std::filesystem::directory_iterator(options_.furniture_dir, error)) {
    if (item.path().extension() == ".sh3f") names.push_back(item.path().stem().string());
  }
  if (error) {
    return Status::Error("furniture folder " + options_.furniture_dir + ": " + error.message());
  }
  if (names.empty()) {
    return Status::Error("furniture folder " + options_.furniture_dir + " holds no .sh3f pack");
  }
  std::sort(names.begin(), names.end());
  return names;
}

Result<const FurnitureCatalog*> AssetLibrary::Catalog(const std::string& pack) {
  auto opened = OpenPack(pack);
  if (!opened) return opened.status();
  return &(*opened)->catalog;
}

Result<std::uint64_t> AssetLibrary::ModelBytes(const std::string& reference) {
  auto entry = Entry(reference);
  if (!entry) return entry.status();
  Pack* pack = *OpenPack(SplitAssetReference(reference)->first);
  const auto bytes = pack->archive->MemberSize(entry->model_path);
  if (!bytes) {
    return Status::Error("asset '" + reference + "': model '" + entry->model_path + "' is not in " +
                         pack->archive->path());
  }
  return *bytes;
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
