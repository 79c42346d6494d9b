// ObjectMap validation and its byte format: round trip, truncation, corruption,
// wrong version and wrong magic all give clear errors.
#include <catch2/catch.hpp>

#include <cstring>

#include "common/binary_io.hpp"
#include "synthetic_objects.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc {
namespace {

ObjectMap TwoObjects() {
  ObjectMap map;
  REQUIRE(map.Add(MapObject{3, "chair", test::MakeEllipsoid({1, 2, 0.4}, {0.3, 0.2, 0.45}, 0.7, 0.1), 17}).ok());
  REQUIRE(map.Add(MapObject{9, "potted plant", test::MakeEllipsoid({-4, 0.5, 0.6}, {0.2, 0.2, 0.6}, -2.0), 40}).ok());
  return map;
}

// Rewrites the trailing CRC so a deliberate edit is seen by the later checks.
void FixCrc(std::vector<std::uint8_t>* bytes) {
  const std::uint32_t crc = internal::Crc32(bytes->data(), bytes->size() - 4);
  std::memcpy(bytes->data() + bytes->size() - 4, &crc, 4);
}

TEST_CASE("object map round-trips through bytes") {
  const ObjectMap map = TwoObjects();
  const auto bytes = map.Serialize();
  const auto back = ObjectMap::Deserialize(bytes.data(), bytes.size());
  REQUIRE(back.ok());
  REQUIRE(back->size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const MapObject& a = map.objects()[i];
    const MapObject& b = back->objects()[i];
    CHECK(a.id == b.id);
    CHECK(a.label == b.label);
    CHECK(a.observation_count == b.observation_count);
    CHECK((a.ellipsoid.center_W - b.ellipsoid.center_W).norm() < 1e-12);
    CHECK((a.ellipsoid.semi_axes_m - b.ellipsoid.semi_axes_m).norm() < 1e-12);
    CHECK((a.ellipsoid.R_WO - b.ellipsoid.R_WO).norm() < 1e-12);
  }
  CHECK(back->Find(9)->label == "potted plant");
  CHECK(back->Find(4) == nullptr);
  const auto empty_bytes = ObjectMap{}.Serialize();
  const auto empty = ObjectMap::Deserialize(empty_bytes.data(), empty_bytes.size());
  REQUIRE(empty.ok());
  CHECK(empty->empty());
}

TEST_CASE("damaged object map bytes give clear errors") {
  auto bytes = TwoObjects().Serialize();
  SECTION("truncated") {
    for (std::size_t size : {std::size_t{0}, std::size_t{10}, bytes.size() / 2, bytes.size() - 1}) {
      const auto r = ObjectMap::Deserialize(bytes.data(), size, "map.vmap");
      REQUIRE_FALSE(r.ok());
      CHECK_THAT(r.message(), Catch::StartsWith("map.vmap"));
    }
  }
  SECTION("a flipped byte") {
    bytes[bytes.size() / 2] ^= 0x40;
    const auto r = ObjectMap::Deserialize(bytes.data(), bytes.size());
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.message(), Catch::Contains("checksum"));
  }
  SECTION("a newer version") {
    bytes[4] = 2;
    FixCrc(&bytes);
    const auto r = ObjectMap::Deserialize(bytes.data(), bytes.size());
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.message(), Catch::Contains("version 2"));
  }
  SECTION("wrong magic") {
    bytes[0] = 'X';
    FixCrc(&bytes);
    const auto r = ObjectMap::Deserialize(bytes.data(), bytes.size());
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.message(), Catch::Contains("magic"));
  }
  SECTION("an object count larger than the data") {
    bytes[8] = 200;
    FixCrc(&bytes);
    const auto r = ObjectMap::Deserialize(bytes.data(), bytes.size());
    REQUIRE_FALSE(r.ok());
  }
}

TEST_CASE("object map rejects invalid objects") {
  ObjectMap map = TwoObjects();
  MapObject o{3, "chair", Ellipsoid{}, 1};
  CHECK_THAT(map.Add(o).message(), Catch::Contains("already"));
  o.id = 4;
  o.label = "";
  CHECK_THAT(map.Add(o).message(), Catch::Contains("label"));
  o.label = "chair";
  o.ellipsoid.semi_axes_m.y() = 0.0;
  CHECK_THAT(map.Add(o).message(), Catch::Contains("semi_axes_m"));
  o.ellipsoid.semi_axes_m.y() = 0.3;
  o.ellipsoid.R_WO(0, 0) = 2.0;
  CHECK_THAT(map.Add(o).message(), Catch::Contains("rotation"));
  CHECK(map.size() == 2);
}

}  // namespace
}  // namespace vireloc
