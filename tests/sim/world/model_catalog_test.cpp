// The generator's view of the installed SweetHome3D catalogs: every role it lays out
// has models, each a plausible size for its part, labelled as the shipped scenes label
// them, and a seeded pick is the same pick every time.
#include "sim/world/generator/model_catalog.hpp"

#include <catch2/catch.hpp>
#include <iostream>
#include <set>

namespace vireloc::sim {
namespace {

const std::vector<ModelRole> kAllRoles = {
    ModelRole::kDesk,         ModelRole::kChair,    ModelRole::kDeskChair, ModelRole::kStool,
    ModelRole::kMeetingTable, ModelRole::kLabBench, ModelRole::kCabinet,   ModelRole::kShelf,
    ModelRole::kPlant,        ModelRole::kSofa,     ModelRole::kFridge,    ModelRole::kWhiteboard,
    ModelRole::kWaterCooler,  ModelRole::kDoor,     ModelRole::kDockDoor,  ModelRole::kCrate,
    ModelRole::kPallet,       ModelRole::kForklift, ModelRole::kVan};

const ModelCatalog& InstalledCatalog() {
  static const ModelCatalog catalog = [] {
    auto loaded = ModelCatalog::Load("/usr/share/sweethome3d/furniture");
    REQUIRE(loaded.ok());
    return *loaded;
  }();
  return catalog;
}

}  // namespace

TEST_CASE("every generator role has models in the installed catalog") {
  const ModelCatalog& catalog = InstalledCatalog();
  CHECK(catalog.entry_count() > 500);  // the five packs: about 800 entries
  for (const ModelRole role : kAllRoles) {
    INFO(ToString(role));
    const auto& models = catalog.Candidates(role);
    CHECK_FALSE(models.empty());
    std::cerr << ToString(role) << ":";
    for (const ModelChoice& model : models) {
      std::cerr << " " << model.reference;
      CHECK(model.depth_m > 0.0);
      CHECK(model.width_m > 0.0);
      CHECK(model.height_m > 0.0);
      CHECK(model.elevation_m < 0.02);  // standing on the floor
    }
    std::cerr << "\n";
  }
}

TEST_CASE("roles carry the shipped scenes' labels and plausible sizes") {
  const ModelCatalog& catalog = InstalledCatalog();
  const std::set<std::string> shipped = {"desk",         "chair", "table",    "cabinet",
                                         "sofa",         "plant", "fridge",   "whiteboard",
                                         "water_cooler", "door",  "forklift", "van"};
  for (const ModelRole role : kAllRoles) {
    for (const ModelChoice& model : catalog.Candidates(role)) {
      INFO(ToString(role) << " " << model.reference);
      if (role != ModelRole::kCrate && role != ModelRole::kPallet)
        CHECK(shipped.count(model.label) == 1);
    }
  }
  for (const ModelChoice& chair : catalog.Candidates(ModelRole::kChair)) {
    INFO(chair.reference);
    CHECK(chair.height_m >= 0.75);
    CHECK(chair.height_m <= 1.1);
    CHECK(std::max(chair.depth_m, chair.width_m) <= 0.7);
  }
  for (const ModelChoice& desk : catalog.Candidates(ModelRole::kDesk)) {
    INFO(desk.reference);
    CHECK(desk.width_m >= 1.0);
    CHECK(desk.height_m <= 1.1);
  }
}

TEST_CASE("a seeded pick is repeatable and draws distinct models") {
  const ModelCatalog& catalog = InstalledCatalog();
  SeededRandom a(7), b(7);
  const auto first = catalog.Pick(ModelRole::kCabinet, 3, a);
  const auto second = catalog.Pick(ModelRole::kCabinet, 3, b);
  REQUIRE(first.ok());
  REQUIRE(second.ok());
  REQUIRE(first->size() == 3);
  std::set<std::string> references;
  for (std::size_t i = 0; i < first->size(); ++i) {
    CHECK((*first)[i].reference == (*second)[i].reference);
    references.insert((*first)[i].reference);
  }
  CHECK(references.size() == 3);
}

TEST_CASE("a missing furniture folder is an error naming it") {
  const auto catalog = ModelCatalog::Load("/nonexistent/furniture");
  REQUIRE_FALSE(catalog.ok());
  CHECK(catalog.message().find("/nonexistent/furniture") != std::string::npos);
}

}  // namespace vireloc::sim
