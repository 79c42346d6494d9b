// The object map saved inside a VisualMap file and loaded back.
#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>

#include "synthetic_objects.hpp"
#include "vireloc/object_map_section.hpp"

namespace vireloc {
namespace {

TEST_CASE("the object map travels inside the visual map file") {
  auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(vocabulary.ok());
  auto shared = std::make_shared<const Vocabulary>(std::move(*vocabulary));
  auto map = VisualMap::Create(shared);
  REQUIRE(map.ok());
  // A point-only map has no objects, and says so without an error.
  const auto none = LoadObjectMap(*map);
  REQUIRE(none.ok());
  CHECK(none->empty());

  ObjectMap objects;
  REQUIRE(objects.Add(MapObject{1, "chair", test::MakeEllipsoid({1, 2, 0.4}, {0.3, 0.2, 0.45}, 0.3), 12}).ok());
  REQUIRE(objects.Add(MapObject{2, "plant", test::MakeEllipsoid({3, -1, 0.6}, {0.2, 0.2, 0.6}, 0.0), 30}).ok());
  REQUIRE(StoreObjectMap(*map, objects).ok());

  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vireloc_objects_" + std::to_string(getpid()) + ".vmap")).string();
  REQUIRE(map->Save(path).ok());
  auto loaded = VisualMap::Load(path, shared);
  std::filesystem::remove(path);
  REQUIRE(loaded.ok());
  const auto back = LoadObjectMap(*loaded);
  REQUIRE(back.ok());
  REQUIRE(back->size() == 2);
  CHECK(back->Find(2)->label == "plant");
  CHECK((back->Find(1)->ellipsoid.center_W - objects.Find(1)->ellipsoid.center_W).norm() < 1e-12);

  // A damaged object section (valid framing, bad payload) is an error naming it.
  REQUIRE(loaded->SetSection(kObjectMapSectionTag, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}).ok());
  const auto damaged = LoadObjectMap(*loaded);
  REQUIRE_FALSE(damaged.ok());
  CHECK_THAT(damaged.message(), Catch::Contains("OBJM"));
}

}  // namespace
}  // namespace vireloc
