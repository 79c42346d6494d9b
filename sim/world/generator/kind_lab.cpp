// A laboratory: benches along the long walls with stools at them, broken by fridges,
// cabinets and shelves; island columns of back-to-back benches in both halves of a main
// aisle through the origin; shelves and cabinets on the end walls; often a prep room
// behind a partition at one end, its doorway at the aisle's end; few plants.
#include <algorithm>
#include <cmath>

#include "sim/world/generator/kind_layouts.hpp"
#include "sim/world/generator/layout_parts.hpp"

namespace vireloc::sim {
namespace {

constexpr double kPartition_m = 0.12;
constexpr double kAisleHalf_m = 0.9;
constexpr double kPassage_m = 1.3;  // free floor between a stool and the next piece

struct LabModels {
  std::vector<ModelChoice> benches, stools, storage, plants;
  ModelChoice door;
  std::optional<ModelChoice> fridge, whiteboard, water_cooler;
};

Result<LabModels> PickLabModels(LayoutContext& ctx) {
  LabModels m;
  auto benches = ctx.catalog.Pick(ModelRole::kLabBench, 2, ctx.rng);
  auto stools = ctx.catalog.Pick(ModelRole::kStool, 1, ctx.rng);
  if (!stools) stools = ctx.catalog.Pick(ModelRole::kChair, 1, ctx.rng);
  auto cabinets = ctx.catalog.Pick(ModelRole::kCabinet, 2, ctx.rng);
  auto shelves = ctx.catalog.Pick(ModelRole::kShelf, 2, ctx.rng);
  auto plants = ctx.catalog.Pick(ModelRole::kPlant, 1, ctx.rng);
  auto door = ctx.catalog.PickOne(ModelRole::kDoor, ctx.rng);
  for (const Status& s : {benches.status(), stools.status(), cabinets.status(), shelves.status(),
                          plants.status(), door.status()}) {
    if (!s.ok()) return s;
  }
  m.benches = *benches;
  m.stools = *stools;
  m.storage = *cabinets;
  m.storage.insert(m.storage.end(), shelves->begin(), shelves->end());
  m.plants = *plants;
  m.door = *door;
  m.fridge = OptionalModel(ctx, ModelRole::kFridge);
  m.whiteboard = OptionalModel(ctx, ModelRole::kWhiteboard);
  m.water_cooler = OptionalModel(ctx, ModelRole::kWaterCooler);
  return m;
}

double MaxDepth(const std::vector<ModelChoice>& models) {
  double depth_m = 0.0;
  for (const ModelChoice& model : models) depth_m = std::max(depth_m, model.depth_m);
  return depth_m;
}

// A stool in front of every bench placed since object `first`, two at a long one.
void StoolsAtBenches(LayoutContext& ctx, const LabModels& m, std::size_t first) {
  LayoutCanvas& canvas = ctx.canvas;
  const std::size_t end = canvas.scene().objects.size();
  for (std::size_t i = first; i < end; ++i) {
    const PlacedObject bench = canvas.scene().objects[i];
    const auto model = std::find_if(m.benches.begin(), m.benches.end(), [&](const ModelChoice& b) {
      return b.reference == bench.asset;
    });
    if (model == m.benches.end()) continue;
    const double yaw_rad = bench.yaw_deg * 3.14159265358979323846 / 180.0;
    const Eigen::Vector2d front(std::cos(yaw_rad), std::sin(yaw_rad));
    const Eigen::Vector2d along(-front.y(), front.x());
    const ModelChoice& stool = m.stools.front();
    const int count = model->width_m >= 1.5 ? 2 : 1;
    for (int k = 0; k < count; ++k) {
      if (ctx.rng.Chance(0.15)) continue;
      const double offset_m = count == 1 ? 0.0 : (k == 0 ? -0.25 : 0.25) * model->width_m;
      const Eigen::Vector2d p = bench.position_m +
                                front * (0.5 * model->depth_m + kChairGap_m + 0.5 * stool.depth_m) +
                                along * (offset_m + ctx.rng.Uniform(-0.1, 0.1));
      canvas.Place(stool, p, bench.yaw_deg + 180.0 + ctx.rng.Uniform(-30, 30));
    }
  }
}

// The hall without the prep room: [x_min, x_max].
struct LabHall {
  double x_min = 0.0, x_max = 0.0;
  bool prep_room = false;
  double prep_side = 1.0;  // +1: the prep room is at the east end
};

LabHall BuildPrepRoom(LayoutContext& ctx, const std::string& material) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  LabHall hall{-half.x(), half.x(), false, 1.0};
  if (half.x() < 8.0 || !ctx.rng.Chance(0.7)) return hall;
  hall.prep_room = true;
  hall.prep_side = ctx.rng.Chance(0.5) ? 1.0 : -1.0;
  const double x_m = hall.prep_side * (half.x() - ctx.rng.UniformStep(3.5, 4.5, 0.5));
  Wall wall = PartitionWall(canvas, {x_m, -half.y()}, {x_m, half.y()}, kPartition_m, material);
  // The doorway at the main aisle's end, so the aisle leads into the room.
  AddDoorway(canvas, wall, RoundToMillimetre(half.y() + ctx.rng.Uniform(-0.5, 0.5)), 1.1, 1.2);
  canvas.AddWall(wall, WallSides::kBoth);
  (hall.prep_side > 0 ? hall.x_max : hall.x_min) = x_m;
  return hall;
}

// Benches (mostly) and storage along both long walls, stools at the benches.
int LineLongWalls(LayoutContext& ctx, const LabModels& m) {
  // Mostly benches, now and then a cabinet or a fridge.
  std::vector<ModelChoice> mix;
  for (int copies = 0; copies < 3; ++copies)
    mix.insert(mix.end(), m.benches.begin(), m.benches.end());
  mix.push_back(ctx.rng.Pick(m.storage));
  if (m.fridge) mix.push_back(*m.fridge);
  const std::size_t first = ctx.canvas.scene().objects.size();
  int placed = 0;
  for (const int side : {0, 2}) {
    const WallFace& face = OuterFace(ctx.canvas, side);
    placed += LineAlongFace(ctx.canvas, face, 0.3, face.length_m() - 0.3, mix, 0.05, 0.1, ctx.rng);
  }
  StoolsAtBenches(ctx, m, first);
  return placed;
}

// Island columns along y in both halves, back-to-back benches with stools on both sides.
int PlaceIslands(LayoutContext& ctx, const LabModels& m, const LabHall& hall) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const ModelChoice& bench = m.benches.front();
  const ModelChoice& stool = m.stools.front();
  const double stool_m = kChairGap_m + stool.depth_m;
  const double island_m = 2.0 * (bench.depth_m + 0.01 + stool_m);
  const double wall_zone_m = 0.1 + MaxDepth(m.benches) + stool_m + kPassage_m;
  // From an end wall: its storage and a passage; from the prep room's partition: a passage.
  const double storage_m = std::max(MaxDepth(m.storage), m.fridge ? m.fridge->depth_m : 0.0);
  const auto end_zone = [&](double side) {
    return hall.prep_room && hall.prep_side == side ? 0.5 * kPartition_m + kPassage_m
                                                    : 0.1 + storage_m + kPassage_m;
  };
  const double x0 = hall.x_min + end_zone(-1.0);
  const double x1 = hall.x_max - end_zone(1.0);
  int islands = 0;
  for (double x = x0 + 0.5 * island_m; x + 0.5 * island_m <= x1; x += island_m + kPassage_m) {
    for (const double side : {1.0, -1.0}) {
      const double y_near = kAisleHalf_m + 0.1, y_far = half.y() - wall_zone_m;
      const int count = static_cast<int>((y_far - y_near) / (bench.width_m + 0.02));
      if (count < 1) continue;
      const std::size_t first = canvas.scene().objects.size();
      for (int k = 0; k < count; ++k) {
        const double y = side * (y_near + (k + 0.5) * (bench.width_m + 0.02));
        for (const double facing : {1.0, -1.0}) {
          canvas.Place(bench, {x + facing * (0.5 * bench.depth_m + 0.01), y},
                       facing > 0 ? 0.0 : 180.0, WithMargin(0.005));
        }
      }
      StoolsAtBenches(ctx, m, first);
      ++islands;
    }
  }
  return islands;
}

void LineEndWalls(LayoutContext& ctx, const LabModels& m) {
  LayoutCanvas& canvas = ctx.canvas;
  std::vector<ModelChoice> storage = m.storage;
  if (m.fridge) storage.push_back(*m.fridge);
  for (const int side : {1, 3}) {
    const WallFace& face = OuterFace(canvas, side);
    LineAlongFace(canvas, face, 0.3, face.length_m() - 0.3, storage, 0.1, 0.25, ctx.rng);
  }
  if (m.whiteboard) {
    const WallFace& face = OuterFace(canvas, ctx.rng.Chance(0.5) ? 1 : 3);
    PlaceOptions options;
    options.margin_m = kWallMargin_m;
    canvas.PlaceAgainst(face, ctx.rng.Uniform(1.0, face.length_m() - 1.0), kWallGap_m,
                        *m.whiteboard, options);
  }
}

void AddLabExtras(LayoutContext& ctx, const LabModels& m, const LabHall& hall) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  if (m.water_cooler) {
    PlaceNear(canvas, *m.water_cooler, {hall.prep_side * (-half.x() + 0.5), half.y() - 0.5},
              hall.prep_side > 0 ? 0.0 : 180.0, 0.5, ctx.rng);
  }
  for (int i = 0; i < ctx.rng.Between(1, 2); ++i) {
    const Eigen::Vector2d corner(ctx.rng.Chance(0.5) ? -half.x() + 0.5 : half.x() - 0.5,
                                 ctx.rng.Chance(0.5) ? -half.y() + 0.5 : half.y() - 0.5);
    PlaceNear(canvas, m.plants.front(), corner, ctx.rng.Uniform(-180, 180), 0.5, ctx.rng);
  }
}

Status LayOutLab(LayoutContext& ctx) {
  auto models = PickLabModels(ctx);
  if (!models) return models.status();
  const LabModels& m = *models;
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const std::string partition = AddVariedMaterial(
      canvas.scene(), "partition",
      SurfaceStyle{
          ProceduralPattern::kNoise, {{0.9f, 0.92f, 0.94f}, {0.88f, 0.9f, 0.86f}}, 2.5, 0.05f},
      ctx.rng);
  const LabHall hall = BuildPrepRoom(ctx, partition);
  // The entrance at the main aisle's end away from the prep room (before the aisle is
  // kept clear: the door stands at its end).
  const WallFace& entrance = OuterFace(canvas, hall.prep_side > 0 ? 3 : 1);
  AddDoorModel(canvas, entrance, AlongOf(entrance, {0.0, ctx.rng.Uniform(-0.4, 0.4)}), m.door);
  canvas.KeepClear({0.0, 0.0}, {2.0 * half.x(), 2.0 * kAisleHalf_m});
  AddLabExtras(ctx, m, hall);
  const int islands = PlaceIslands(ctx, m, hall);
  const int wall_pieces = LineLongWalls(ctx, m);
  LineEndWalls(ctx, m);
  ctx.summary.push_back(Count(islands, "bench island", "bench islands"));
  ctx.summary.push_back(Count(wall_pieces, "wall bench or cabinet", "wall benches and cabinets"));
  if (hall.prep_room) ctx.summary.push_back("a prep room");
  return Status::Ok();
}

}  // namespace

KindProfile LabProfile() {
  KindProfile profile;
  profile.min_size_m = {10.0, 8.0};
  profile.max_size_m = {60.0, 40.0};
  profile.typical_min_m = {14.0, 10.0};
  profile.typical_max_m = {22.0, 16.0};
  profile.min_ceiling_m = 3.0;
  profile.max_ceiling_m = 3.4;
  profile.wall_thickness_m = 0.2;
  profile.floor = {ProceduralPattern::kTiles,
                   {{0.78f, 0.8f, 0.82f}, {0.72f, 0.78f, 0.74f}, {0.8f, 0.78f, 0.72f}},
                   0.6,
                   0.1f};
  profile.ceiling = {ProceduralPattern::kTiles, {{0.95f, 0.95f, 0.94f}}, 1.2, 0.0f};
  profile.wall = {ProceduralPattern::kNoise,
                  {{0.93f, 0.93f, 0.92f}, {0.88f, 0.92f, 0.9f}, {0.92f, 0.9f, 0.86f}},
                  3.0,
                  0.05f};
  profile.lamps = LampGridOptions{3.5, 0.1, 3.2, 7.0, {1.0f, 0.98f, 0.95f}};
  profile.lay_out = LayOutLab;
  return profile;
}

}  // namespace vireloc::sim
