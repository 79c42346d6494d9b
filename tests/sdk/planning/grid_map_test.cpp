#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "vireloc/grid_map.hpp"

namespace {

using vireloc::GridCell;
using vireloc::GridMap;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("vireloc_grid_map_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

const char* kYaml =
    "image: map.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

}  // namespace

TEST_CASE("GridMap converts between world points and cells, with a rotated origin") {
  GridMap map(10, 4, 0.5, 1.0, 2.0, M_PI / 2.0, GridMap::kFree);
  REQUIRE(map.Validate().ok());
  // Cell (0,0) covers G [0,0.5)^2; G x maps to W +y with yaw 90 deg.
  const Eigen::Vector2d center = map.CellCenter(GridCell{0, 0});
  CHECK(center.x() == Approx(1.0 - 0.25));
  CHECK(center.y() == Approx(2.0 + 0.25));
  for (int col = 0; col < 10; ++col) {
    for (int row = 0; row < 4; ++row) {
      const auto cell = map.WorldToCell(map.CellCenter(GridCell{col, row}));
      REQUIRE(cell.has_value());
      CHECK(*cell == GridCell{col, row});
    }
  }
  CHECK_FALSE(map.WorldToCell(Eigen::Vector2d(1.5, 1.9)).has_value());
  CHECK_FALSE(map.WorldToCell(Eigen::Vector2d(NAN, 0.0)).has_value());
}

TEST_CASE("GridMap classifies cells with its thresholds") {
  GridMap map(3, 1, 1.0);
  map.set_value(GridCell{0, 0}, 10);
  map.set_value(GridCell{1, 0}, 90);
  map.set_value(GridCell{2, 0}, 40);
  CHECK(map.State(GridCell{0, 0}) == vireloc::CellState::kFree);
  CHECK(map.State(GridCell{1, 0}) == vireloc::CellState::kOccupied);
  CHECK(map.State(GridCell{2, 0}) == vireloc::CellState::kUnknown);
  CHECK_FALSE(GridMap(0, 3, 1.0).Validate().ok());
  CHECK_FALSE(GridMap(3, 3, -1.0).Validate().ok());
}

TEST_CASE("SaveGridMap and LoadGridMap round-trip a map_server map") {
  const auto dir = TempDir("roundtrip");
  GridMap map(7, 5, 0.05, -3.5, 1.25, 0.1, GridMap::kFree);
  map.set_value(GridCell{0, 0}, GridMap::kOccupied);
  map.set_value(GridCell{6, 4}, GridMap::kUnknown);
  map.set_value(GridCell{3, 2}, GridMap::kOccupied);
  const std::string yaml = (dir / "room.yaml").string();
  REQUIRE(vireloc::SaveGridMap(map, yaml).ok());
  REQUIRE(std::filesystem::exists(dir / "room.pgm"));
  auto loaded = vireloc::LoadGridMap(yaml);
  REQUIRE(loaded.ok());
  CHECK(loaded->width_cells() == 7);
  CHECK(loaded->height_cells() == 5);
  CHECK(loaded->resolution_m() == Approx(0.05));
  CHECK(loaded->origin_x_m() == Approx(-3.5));
  CHECK(loaded->origin_y_m() == Approx(1.25));
  CHECK(loaded->origin_yaw_rad() == Approx(0.1));
  CHECK(loaded->values() == map.values());

  // Raw mode keeps probabilities exactly.
  map.set_value(GridCell{1, 1}, 42);
  REQUIRE(vireloc::SaveGridMap(map, yaml, {vireloc::MapMode::kRaw}).ok());
  auto raw = vireloc::LoadGridMap(yaml);
  REQUIRE(raw.ok());
  CHECK(raw->values() == map.values());
}

TEST_CASE("LoadGridMap flips image rows: the PGM's first row is the map's top row") {
  const auto dir = TempDir("flip");
  WriteText(dir / "map.yaml", kYaml);
  // 2 x 2: top row black (occupied), bottom row white (free).
  WriteText(dir / "map.pgm", std::string("P5\n# made by a test\n2 2\n255\n") +
                                 std::string("\x00\x00\xfe\xfe", 4));
  auto map = vireloc::LoadGridMap((dir / "map.yaml").string());
  REQUIRE(map.ok());
  CHECK(map->value(GridCell{0, 0}) == GridMap::kFree);
  CHECK(map->value(GridCell{1, 1}) == GridMap::kOccupied);
}

TEST_CASE("LoadGridMap rejects bad files with messages naming file and field") {
  const auto dir = TempDir("bad");
  const std::string yaml = (dir / "map.yaml").string();
  const std::string pixels4("\xfe\xfe\xfe\xfe", 4);

  SECTION("missing YAML") {
    auto map = vireloc::LoadGridMap((dir / "nope.yaml").string());
    REQUIRE_FALSE(map.ok());
    CHECK_THAT(map.message(), Catch::Contains("nope.yaml"));
  }
  SECTION("missing image") {
    WriteText(yaml, kYaml);
    auto map = vireloc::LoadGridMap(yaml);
    REQUIRE_FALSE(map.ok());
    CHECK_THAT(map.message(), Catch::Contains("map.pgm") && Catch::Contains("does not exist"));
  }
  SECTION("truncated PGM") {
    WriteText(yaml, kYaml);
    WriteText(dir / "map.pgm", "P5\n2 2\n255\n" + pixels4.substr(0, 3));
    auto map = vireloc::LoadGridMap(yaml);
    REQUIRE_FALSE(map.ok());
    CHECK_THAT(map.message(), Catch::Contains("truncated") && Catch::Contains("2 x 2"));
  }
  SECTION("PGM with extra bytes") {
    WriteText(yaml, kYaml);
    WriteText(dir / "map.pgm", "P5\n2 2\n255\n" + pixels4 + "xx");
    CHECK_FALSE(vireloc::LoadGridMap(yaml).ok());
  }
  SECTION("bad YAML fields") {
    WriteText(dir / "map.pgm", "P5\n2 2\n255\n" + pixels4);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"resolution: 0.5", "resolution: -1"},
        {"resolution: 0.5", "resolution: abc"},
        {"origin: [-1.0, 2.0, 0.0]", "origin: [1, 2]"},
        {"negate: 0", "negate: 2"},
        {"free_thresh: 0.196", "free_thresh: 0.9"},
        {"occupied_thresh: 0.65", "occupied_thresh: 0.65\nfoo: 1"},
        {"negate: 0", "negate: 0\nnegate: 1"},
        {"image: map.pgm\n", ""},
    };
    for (const auto& [from, to] : cases) {
      std::string text = kYaml;
      text.replace(text.find(from), from.size(), to);
      WriteText(yaml, text);
      auto map = vireloc::LoadGridMap(yaml);
      INFO(to);
      REQUIRE_FALSE(map.ok());
      CHECK_THAT(map.message(), Catch::Contains("map.yaml"));
    }
  }
  SECTION("good files load") {
    WriteText(yaml, kYaml);
    WriteText(dir / "map.pgm", "P5\n2 2\n255\n" + pixels4);
    CHECK(vireloc::LoadGridMap(yaml).ok());
  }
}
