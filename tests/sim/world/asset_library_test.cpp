// SweetHome3D models load from the .sh3f ZIPs and are sized to the catalog's real
// dimensions (within 1%), with the footprint centred and the bottom on z = 0.
#include <catch2/catch.hpp>

#include "sim/world/asset_import.hpp"
#include "sim/world/asset_library.hpp"

using namespace vireloc::sim;

namespace {

void CheckSizedToCatalog(AssetLibrary& library, const std::string& reference) {
  INFO(reference);
  auto asset = library.Get(reference);
  REQUIRE(asset.ok());
  const FurnitureEntry& entry = (*asset)->entry;
  Eigen::Vector3f low = Eigen::Vector3f::Constant(1e9f), high = -low;
  std::size_t triangles = 0;
  for (const AssetMesh& mesh : (*asset)->meshes) {
    for (const auto& p : mesh.positions_O) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    for (std::uint32_t index : mesh.indices) REQUIRE(index < mesh.positions_O.size());
    triangles += mesh.indices.size() / 3;
  }
  CHECK(triangles > 0);
  const Eigen::Vector3f size = high - low;
  // O: x = depth, y = width, z = height.
  CHECK(size.x() == Approx(entry.depth_cm / 100.0).epsilon(0.01));
  CHECK(size.y() == Approx(entry.width_cm / 100.0).epsilon(0.01));
  CHECK(size.z() == Approx(entry.height_cm / 100.0).epsilon(0.01));
  CHECK(low.z() == Approx(0.0f).margin(1e-4));
  CHECK(low.x() + high.x() == Approx(0.0f).margin(1e-4));
  CHECK(low.y() + high.y() == Approx(0.0f).margin(1e-4));
}

}  // namespace

TEST_CASE("models are scaled to the catalog's width, depth and height") {
  AssetLibrary library;
  CheckSizedToCatalog(library, "BlendSwap-CC-0#armchair");    // CC0 pack
  CheckSizedToCatalog(library, "Scopia#peugeot-308");         // 4.44 m long car
  CheckSizedToCatalog(library, "KatorLegaz#filing-cabinet");
  CheckSizedToCatalog(library, "BlendSwap-CC-0#headphones");  // has a modelRotation
}

TEST_CASE("the catalog entry carries the real size, author and model path") {
  AssetLibrary library;
  auto entry = library.Entry("BlendSwap-CC-0#armchair");
  REQUIRE(entry.ok());
  CHECK(entry->catalog_id == "Blend Swap CC-0#armchair");
  CHECK(entry->width_cm == Approx(59.4));
  CHECK(entry->depth_cm == Approx(62.7));
  CHECK(entry->height_cm == Approx(105.0));
  CHECK(entry->creator == "Absfrm");
  CHECK(entry->model_path == "blendswap-cc-0/armchair/armchair.obj");
}

TEST_CASE("a model's textures come out of the ZIP decoded and downscaled") {
  AssetLibrary library(AssetLibraryOptions{"/usr/share/sweethome3d/furniture", 128});
  auto car = library.Get("Scopia#peugeot-308");
  REQUIRE(car.ok());
  REQUIRE_FALSE((*car)->textures.empty());
  for (const auto& texture : (*car)->textures) {
    CHECK(std::max(texture.width_px, texture.height_px) <= 128);
    CHECK(texture.rgb.size() == static_cast<std::size_t>(texture.width_px) * texture.height_px * 3);
  }
  bool textured = false;
  for (const auto& mesh : (*car)->meshes) {
    if ((*car)->materials[mesh.material].texture >= 0) textured = !mesh.uvs.empty() || textured;
  }
  CHECK(textured);
}

TEST_CASE("assets are cached per library, unknown ones are clear errors") {
  AssetLibrary library;
  auto first = library.Get("BlendSwap-CC-0#chair2");
  auto second = library.Get("BlendSwap-CC-0#chair2");
  REQUIRE(first.ok());
  CHECK(first->get() == second->get());
  CHECK(library.loaded().size() == 1);
  auto missing = library.Get("BlendSwap-CC-0#no_such_model");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.message() == "asset 'BlendSwap-CC-0#no_such_model': pack 'BlendSwap-CC-0' has no model 'no_such_model'");
  CHECK(library.Get("Nope#chair").message().find("furniture pack 'Nope' not found") != std::string::npos);
  CHECK(library.Get("no-hash").message().find("<pack>#<key>") != std::string::npos);
}

TEST_CASE("the SweetHome3D to O rotation is proper: front +z becomes +x, up +y becomes +z") {
  const Eigen::Matrix3d R = SweetHomeToAssetFrame();
  CHECK(R.determinant() == Approx(1.0));
  CHECK((R * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  CHECK((R * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
}
