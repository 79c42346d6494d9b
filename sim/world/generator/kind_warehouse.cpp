// A warehouse: a high hall with a staging zone along the dock wall (dock doors, pallets
// of goods on the floor, forklifts, a van, a small office room) and a storage zone of
// pallet-rack rows, back-to-back pairs with forklift aisles between them, in both halves
// of a main aisle through the origin, a perimeter aisle round them. Strong repetition:
// every bay looks like the next.
//
// A rack is built from what the scene format has: its posts are pillars, and beams are
// walls whose doorway spans their whole length (a wall's lintel is the format's only box
// that floats). Loads are a pallet model with a crate model on it, scaled to the pallet.
#include <cmath>

#include "sim/world/generator/kind_layouts.hpp"
#include "sim/world/generator/layout_parts.hpp"

namespace vireloc::sim {
namespace {

constexpr double kMainAisleHalf_m = 2.0;
constexpr double kPerimeterAisle_m = 3.0;
constexpr double kRackDepth_m = 1.1;
constexpr double kBayLength_m = 2.9;  // two pallets side by side
constexpr double kUpright_m = 0.1;
constexpr double kBeamHeight_m = 0.12;
constexpr double kBeamThickness_m = 0.06;
constexpr double kFlue_m = 0.2;  // between the two rows of a back-to-back pair

struct WarehouseModels {
  ModelChoice pallet, desk, chair, cabinet, door;
  std::vector<ModelChoice> crates, forklifts;
  std::optional<ModelChoice> dock_door, van, plant;
};

Result<WarehouseModels> PickWarehouseModels(LayoutContext& ctx) {
  WarehouseModels m;
  auto pallet = ctx.catalog.PickOne(ModelRole::kPallet, ctx.rng);
  auto crates = ctx.catalog.Pick(ModelRole::kCrate, 3, ctx.rng);
  auto desk = ctx.catalog.PickOne(ModelRole::kDesk, ctx.rng);
  auto chair = ctx.catalog.PickOne(ModelRole::kDeskChair, ctx.rng);
  auto cabinet = ctx.catalog.PickOne(ModelRole::kCabinet, ctx.rng);
  auto door = ctx.catalog.PickOne(ModelRole::kDoor, ctx.rng);
  for (const Status& s : {pallet.status(), crates.status(), desk.status(), chair.status(),
                          cabinet.status(), door.status()}) {
    if (!s.ok()) return s;
  }
  m.pallet = *pallet;
  m.crates = *crates;
  m.desk = *desk;
  m.chair = *chair;
  m.cabinet = *cabinet;
  m.door = *door;
  m.forklifts = ctx.catalog.Candidates(ModelRole::kForklift);
  if (m.forklifts.empty())
    ctx.notes.push_back("the furniture catalog has no forklift: none placed");
  m.dock_door = OptionalModel(ctx, ModelRole::kDockDoor);
  m.van = OptionalModel(ctx, ModelRole::kVan);
  m.plant = OptionalModel(ctx, ModelRole::kPlant);
  return m;
}

// A pallet at p_m with one crate on it, scaled to the pallet's footprint and at most
// max_load_m tall. Only loads at the floor are reported by the detector: a camera at a
// robot's height sees the upper levels steeply from below, and a few hundred look-alike
// boxes of one label would be most of what a warehouse's object map holds.
bool PalletWithLoad(LayoutCanvas& canvas, const ModelChoice& pallet, const ModelChoice& crate,
                    const Eigen::Vector2d& p_m, double yaw_deg, double elevation_m,
                    double max_load_m, SeededRandom& rng) {
  PlaceOptions base;
  base.margin_m = 0.01;
  base.elevation_m = elevation_m;
  base.detectable = false;
  if (!canvas.Place(pallet, p_m, yaw_deg, base)) return false;
  PlaceOptions load = base;
  load.elevation_m = elevation_m + pallet.height_m + 0.002;
  load.detectable = elevation_m < 0.01;
  const double footprint_m = std::min(pallet.depth_m, pallet.width_m) - 0.1;
  load.scale = std::min(
      {footprint_m / std::max(crate.depth_m, crate.width_m), max_load_m / crate.height_m, 2.2});
  load.scale = std::floor(load.scale * rng.Uniform(0.85, 1.0) * 100.0) / 100.0;
  canvas.Place(crate, p_m, yaw_deg + (rng.Chance(0.5) ? 0.0 : 90.0), load);
  return true;
}

// The first beams are above a robot's height (FreeSpace's 1.8 m), so an empty floor slot
// is a bay the robot can drive into, not a pocket walled in by beams.
constexpr double kFirstBeam_m = 1.9;

struct RackPlan {
  int levels = 3;        // beam levels above the floor
  double level_m = 1.6;  // from one beam level to the next
  double fill = 0.8;     // share of pallet slots holding a pallet
  double BeamZ(int level) const { return kFirstBeam_m + (level - 1) * level_m; }
  double height_m() const { return BeamZ(levels) + level_m; }
};

// Whole bays centred between y0 and y1 (y0 < y1).
struct RackSpan {
  int bays = 0;
  double start_m = 0.0;
  double length_m = 0.0;
};

RackSpan SpanOf(double y0, double y1) {
  RackSpan span;
  span.bays = static_cast<int>((y1 - y0) / kBayLength_m);
  span.length_m = span.bays * kBayLength_m;
  span.start_m = RoundToMillimetre(0.5 * (y0 + y1) - 0.5 * span.length_m);
  return span;
}

// One rack row along y at x_m over `span`: posts, beams and loads.
int BuildRackRow(LayoutContext& ctx, const WarehouseModels& m, const RackPlan& plan, double x_m,
                 const RackSpan& span, const std::string& upright_material,
                 const std::string& beam_material) {
  LayoutCanvas& canvas = ctx.canvas;
  const int bays = span.bays;
  if (bays < 1) return 0;
  const double length_m = span.length_m;
  const double start_m = span.start_m;
  // An upright frame is two posts, front and back: the rack stays see-through across.
  for (int k = 0; k <= bays; ++k) {
    for (const double side : {-1.0, 1.0}) {
      Block post;
      post.name = canvas.UniqueName("rack_post");
      post.center_m = Eigen::Vector2d(x_m + side * 0.5 * (kRackDepth_m - kUpright_m),
                                      start_m + k * kBayLength_m);
      post.size_m = Eigen::Vector3d(kUpright_m, kUpright_m, RoundToMillimetre(plan.height_m()));
      post.material = post.roof_material = upright_material;
      canvas.AddPillar(post);
    }
  }
  for (int level = 1; level <= plan.levels; ++level) {
    const double z_m = RoundToMillimetre(plan.BeamZ(level));
    for (const double side : {-1.0, 1.0}) {
      const double beam_x = x_m + side * (0.5 * kRackDepth_m - 0.5 * kBeamThickness_m);
      Wall beam = PartitionWall(canvas, {beam_x, start_m}, {beam_x, start_m + length_m},
                                kBeamThickness_m, beam_material);
      beam.height_m = z_m + kBeamHeight_m;
      // A millimetre short of the length: an opening must lie inside its wall, and the
      // half-millimetre stubs left at the ends are below what WallBoxes builds.
      beam.openings.push_back({0.5 * length_m, length_m - 0.001, z_m});
      canvas.AddWall(beam, WallSides::kNone);
    }
  }
  int loads = 0;
  const double slot_m = 0.5 * (kBayLength_m - kUpright_m);
  for (int bay = 0; bay < bays; ++bay) {
    for (int slot = 0; slot < 2; ++slot) {
      const double y = start_m + bay * kBayLength_m + 0.5 * kUpright_m + (slot + 0.5) * slot_m;
      for (int level = 0; level <= plan.levels; ++level) {
        if (!ctx.rng.Chance(plan.fill)) continue;
        const double z_m = level == 0 ? 0.0 : plan.BeamZ(level) + kBeamHeight_m + 0.005;
        const double clear_m = level == 0 ? kFirstBeam_m : plan.level_m - kBeamHeight_m;
        const double max_load_m = clear_m - m.pallet.height_m - 0.25;
        loads += PalletWithLoad(canvas, m.pallet, ctx.rng.Pick(m.crates), {x_m, y}, 0.0, z_m,
                                max_load_m, ctx.rng);
      }
    }
  }
  return loads;
}

struct Zones {
  double dock_side = -1.0;  // -1: the dock wall is the west wall
  double staging_m = 9.0;   // depth of the staging zone from the dock wall
  double room_side = 1.0;   // +1: the office room is in the north corner of the staging zone
};

int BuildStorage(LayoutContext& ctx, const WarehouseModels& m, const Zones& zones, int* rows) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const std::string upright =
      AddPlainMaterial(canvas.scene(), "rack_upright", {0.15f, 0.3f, 0.62f}, 0.2f);
  const std::string beam =
      AddPlainMaterial(canvas.scene(), "rack_beam", {0.92f, 0.48f, 0.1f}, 0.2f);
  RackPlan plan;
  plan.levels = ctx.rng.Between(2, 3);
  plan.level_m = ctx.rng.UniformStep(1.5, 1.8, 0.1);
  // The top load stays 1.5 m under the ceiling, clear of the lamps.
  while (plan.levels > 1 && plan.height_m() > canvas.ceiling_m() - 1.5) --plan.levels;
  plan.fill = ctx.rng.UniformStep(0.6, 0.9, 0.05);
  const double aisle_m = ctx.rng.UniformStep(3.2, 3.6, 0.1);
  // x measured from the staging zone's edge into the storage zone.
  const double u0 = zones.staging_m + 1.5, u1 = 2.0 * half.x() - kPerimeterAisle_m;
  const double pair_m = 2.0 * kRackDepth_m + kFlue_m;
  int loads = 0;
  for (double u = u0; u + pair_m <= u1; u += pair_m + aisle_m) {
    for (const double side : {1.0, -1.0}) {
      const double near_m = kMainAisleHalf_m + 0.2, far_m = half.y() - kPerimeterAisle_m;
      const RackSpan span = SpanOf(side > 0 ? near_m : -far_m, side > 0 ? far_m : -near_m);
      if (span.bays < 1) continue;
      for (const double row_u : {u + 0.5 * kRackDepth_m, u + pair_m - 0.5 * kRackDepth_m}) {
        const double x_m = RoundToMillimetre(zones.dock_side * (half.x() - row_u));
        loads += BuildRackRow(ctx, m, plan, x_m, span, upright, beam);
        ++*rows;
      }
      // A low guard down the flue: without it two empty back-to-back bays would be a way
      // through the rack, for the robot's planner and its 2D LiDAR (0.3 m up) alike.
      const double flue_x = RoundToMillimetre(zones.dock_side * (half.x() - u - 0.5 * pair_m));
      Wall guard = PartitionWall(canvas, {flue_x, span.start_m},
                                 {flue_x, span.start_m + span.length_m}, 0.04, upright);
      guard.height_m = 0.5;
      canvas.AddWall(guard, WallSides::kNone);
    }
  }
  ctx.summary.push_back(std::to_string(plan.levels + 1) + " levels of pallets");
  return loads;
}

// Dock doors on the dock wall, spread over its length clear of the main aisle.
void AddDockDoors(LayoutContext& ctx, const WarehouseModels& m, const Zones& zones) {
  if (!m.dock_door) return;
  LayoutCanvas& canvas = ctx.canvas;
  const WallFace& dock = OuterFace(canvas, zones.dock_side < 0 ? 3 : 1);
  const int doors = ctx.rng.Between(1, 3);
  for (int i = 0; i < doors; ++i) {
    const double along_m = (i + 0.5) * dock.length_m() / doors + ctx.rng.Uniform(-1.0, 1.0);
    // The apron in front of a dock door: where a truck is unloaded.
    AddDoorModel(canvas, dock, along_m, *m.dock_door, 4.0);
  }
  const WallFace& side = OuterFace(canvas, zones.room_side > 0 ? 0 : 2);  // away from the room
  AddDoorModel(canvas, side,
               AlongOf(side, {zones.dock_side * (canvas.half_size_m().x() - 2.0), 0.0}), m.door);
}

// A small office room in the corner of the staging zone: partitions 3 m high.
void BuildOfficeRoom(LayoutContext& ctx, const WarehouseModels& m, const Zones& zones,
                     const std::string& material) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const double width_m = std::min(zones.staging_m - 2.0, ctx.rng.UniformStep(4.5, 6.0, 0.5));
  const double depth_m = ctx.rng.UniformStep(4.0, 5.0, 0.5);
  const double wall_x = zones.dock_side * half.x(),
               inner_x = zones.dock_side * (half.x() - width_m);
  const double wall_y = zones.room_side * half.y(),
               inner_y = zones.room_side * (half.y() - depth_m);
  Wall front = PartitionWall(canvas, {wall_x, inner_y}, {inner_x, inner_y}, 0.12, material);
  front.height_m = 3.0;
  AddDoorway(canvas, front, RoundToMillimetre(0.5 * width_m + ctx.rng.Uniform(-0.5, 0.5)), 1.0,
             1.0);
  canvas.AddWall(front, WallSides::kBoth);
  Wall side = PartitionWall(canvas, {inner_x, inner_y}, {inner_x, wall_y}, 0.12, material);
  side.height_m = 3.0;
  canvas.AddWall(side, WallSides::kBoth);
  const WallFace& back = OuterFace(canvas, zones.room_side > 0 ? 2 : 0);
  const Eigen::Vector2d center(0.5 * (wall_x + inner_x), 0.5 * (wall_y + inner_y));
  FurnishSmallOffice(canvas, m.desk, m.chair, m.cabinet, back, center, width_m - 0.2, ctx.rng);
  if (m.plant) {
    PlaceNear(canvas, *m.plant, {inner_x - zones.dock_side * 0.5, inner_y + zones.room_side * 0.5},
              0.0, 0.3, ctx.rng);
  }
}

// Pallet blocks on the staging floor, forklifts and a van.
int FillStaging(LayoutContext& ctx, const WarehouseModels& m, const Zones& zones) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const auto random_spot = [&](double inset_m) {
    const double u = ctx.rng.Uniform(2.5 + inset_m, zones.staging_m - inset_m);
    return Eigen::Vector2d(zones.dock_side * (half.x() - u),
                           ctx.rng.Uniform(-half.y() + 1.0 + inset_m, half.y() - 1.0 - inset_m));
  };
  int pallets = 0;
  const int blocks = ctx.rng.Between(2, 4);
  const double pitch_m = std::max(m.pallet.depth_m, m.pallet.width_m) + 0.15;
  for (int b = 0; b < blocks; ++b) {
    // Measured from the dock wall (u) and the south wall, so a block stays in the zone.
    const int columns = ctx.rng.Between(1, 3), rows = ctx.rng.Between(1, 3);
    const double u0 =
        ctx.rng.Uniform(3.2, std::max(3.2, zones.staging_m - 0.8 - columns * pitch_m));
    const double y0 = ctx.rng.Uniform(-half.y() + 1.0, half.y() - 1.0 - rows * pitch_m);
    for (int i = 0; i < columns; ++i) {
      for (int j = 0; j < rows; ++j) {
        const Eigen::Vector2d p(zones.dock_side * (half.x() - u0 - (i + 0.5) * pitch_m),
                                y0 + (j + 0.5) * pitch_m);
        pallets +=
            PalletWithLoad(canvas, m.pallet, ctx.rng.Pick(m.crates), p, 0.0, 0.0, 1.3, ctx.rng);
      }
    }
  }
  for (int i = 0; i < (m.forklifts.empty() ? 0 : ctx.rng.Between(1, 3)); ++i) {
    const double yaw_deg = 90.0 * ctx.rng.Between(0, 3) + ctx.rng.Uniform(-10, 10);
    PlaceNear(canvas, ctx.rng.Pick(m.forklifts), random_spot(2.0), yaw_deg, 1.5, ctx.rng);
  }
  if (m.van && ctx.rng.Chance(0.6)) {
    const double yaw_deg = (zones.dock_side < 0 ? 0.0 : 180.0) + ctx.rng.Uniform(-5, 5);
    PlaceNear(canvas, *m.van,
              {zones.dock_side * (half.x() - 6.3), -zones.room_side * 0.5 * half.y()}, yaw_deg, 2.0,
              ctx.rng);
  }
  return pallets;
}

Status LayOutWarehouse(LayoutContext& ctx) {
  auto models = PickWarehouseModels(ctx);
  if (!models) return models.status();
  const WarehouseModels& m = *models;
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  Zones zones;
  zones.dock_side = ctx.rng.Chance(0.5) ? 1.0 : -1.0;
  zones.staging_m = std::min(ctx.rng.UniformStep(8.0, 11.0, 0.5), half.x() - 3.0);
  zones.room_side = ctx.rng.Chance(0.5) ? 1.0 : -1.0;
  const std::string partition = AddVariedMaterial(
      canvas.scene(), "partition",
      SurfaceStyle{
          ProceduralPattern::kNoise, {{0.9f, 0.9f, 0.88f}, {0.85f, 0.88f, 0.9f}}, 2.5, 0.05f},
      ctx.rng);
  // Walls first: a door model placed before them could end up inside one.
  BuildOfficeRoom(ctx, m, zones, partition);
  AddDockDoors(ctx, m, zones);
  canvas.KeepClear({0.0, 0.0}, {2.0 * half.x(), 2.0 * kMainAisleHalf_m});
  int rows = 0;
  const int stored = BuildStorage(ctx, m, zones, &rows);
  const int staged = FillStaging(ctx, m, zones);
  ctx.summary.insert(ctx.summary.begin(), Count(rows, "rack row", "rack rows"));
  ctx.summary.push_back(Count(stored, "pallet in the racks", "pallets in the racks"));
  ctx.summary.push_back(
      Count(staged, "pallet on the staging floor", "pallets on the staging floor"));
  ctx.summary.push_back("an office room");
  return Status::Ok();
}

}  // namespace

KindProfile WarehouseProfile() {
  KindProfile profile;
  profile.min_size_m = {30.0, 18.0};
  profile.max_size_m = {150.0, 100.0};
  profile.typical_min_m = {36.0, 26.0};
  profile.typical_max_m = {56.0, 40.0};
  profile.min_ceiling_m = 7.5;
  profile.max_ceiling_m = 10.0;
  profile.wall_thickness_m = 0.3;
  profile.floor = {ProceduralPattern::kConcrete,
                   {{0.7f, 0.7f, 0.7f}, {0.66f, 0.68f, 0.7f}, {0.72f, 0.7f, 0.66f}},
                   4.0,
                   0.05f};
  profile.ceiling = {ProceduralPattern::kNoise, {{0.6f, 0.62f, 0.64f}}, 6.0, 0.05f};
  profile.wall = {ProceduralPattern::kConcrete,
                  {{0.82f, 0.82f, 0.8f}, {0.78f, 0.8f, 0.84f}, {0.85f, 0.82f, 0.76f}},
                  4.0,
                  0.05f};
  profile.lamps = LampGridOptions{7.0, 0.4, 10.0, 16.0, {0.95f, 0.97f, 1.0f}};
  profile.lay_out = LayOutWarehouse;
  return profile;
}

}  // namespace vireloc::sim
