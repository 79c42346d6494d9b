// An open-plan office: a band of enclosed rooms (meeting rooms, private offices) along
// one long wall, each with a doorway onto a corridor; the open floor beyond it with
// back-to-back desk pairs on both sides of a main aisle through the origin and a cross
// aisle; cabinets and shelves along the walls; a lounge corner with fridge, water
// cooler and sofa; exterior doors; plants.
#include <cmath>

#include "sim/world/generator/kind_layouts.hpp"
#include "sim/world/generator/layout_parts.hpp"

namespace vireloc::sim {
namespace {

constexpr double kPartition_m = 0.12;
constexpr double kAisleHalf_m = 1.0;   // the main aisle through the origin is 2 m wide
constexpr double kWallZone_m = 2.05;   // wall centre to desk block: cabinets and a passage
constexpr double kBlockAisle_m = 1.2;  // between two desk pairs

struct OfficeModels {
  ModelChoice desk, door;
  std::vector<ModelChoice> chairs, desk_chairs, cabinets, plants;
  std::optional<ModelChoice> meeting_table, whiteboard, sofa, fridge, water_cooler;
};

Result<OfficeModels> PickOfficeModels(LayoutContext& ctx) {
  OfficeModels m;
  auto desk = ctx.catalog.PickOne(ModelRole::kDesk, ctx.rng);
  // Desk chairs at the desks, any chair (the first) round the meeting tables.
  auto chairs = ctx.catalog.Pick(ModelRole::kChair, 1, ctx.rng);
  auto desk_chairs = ctx.catalog.Pick(ModelRole::kDeskChair, 2, ctx.rng);
  auto door = ctx.catalog.PickOne(ModelRole::kDoor, ctx.rng);
  auto cabinets = ctx.catalog.Pick(ModelRole::kCabinet, 2, ctx.rng);
  auto shelves = ctx.catalog.Pick(ModelRole::kShelf, 1, ctx.rng);
  auto plants = ctx.catalog.Pick(ModelRole::kPlant, 2, ctx.rng);
  for (const Status& s : {desk.status(), chairs.status(), desk_chairs.status(), door.status(),
                          cabinets.status(), shelves.status(), plants.status()}) {
    if (!s.ok()) return s;
  }
  m.desk = *desk;
  m.chairs = *chairs;
  m.desk_chairs = *desk_chairs;
  m.door = *door;
  m.cabinets = *cabinets;
  m.cabinets.insert(m.cabinets.end(), shelves->begin(), shelves->end());
  m.plants = *plants;
  m.meeting_table = OptionalModel(ctx, ModelRole::kMeetingTable);
  m.whiteboard = OptionalModel(ctx, ModelRole::kWhiteboard);
  m.sofa = OptionalModel(ctx, ModelRole::kSofa);
  m.fridge = OptionalModel(ctx, ModelRole::kFridge);
  m.water_cooler = OptionalModel(ctx, ModelRole::kWaterCooler);
  return m;
}

// The rooms band: rooms side by side from one end wall, `u` metres from it.
struct RoomsBand {
  double side = 1.0;       // +1: along the north wall, -1: the south wall
  double direction = 1.0;  // +1: rooms run from the west wall east, -1: the other way
  double partition_y_m = 0.0;
  std::vector<double> edges_u_m = {0.0};  // room boundaries
  std::vector<bool> meeting;              // per room
  double X(double u_m, const Eigen::Vector2d& half) const {
    return -direction * half.x() + direction * u_m;
  }
  double end_u_m() const { return edges_u_m.back(); }
};

RoomsBand PlanRooms(const LayoutContext& ctx, SeededRandom& rng) {
  const Eigen::Vector2d half = ctx.canvas.half_size_m();
  RoomsBand band;
  band.side = rng.Chance(0.5) ? 1.0 : -1.0;
  band.direction = rng.Chance(0.5) ? 1.0 : -1.0;
  // Room for the main aisle and a corridor between the band and the origin.
  const double depth_m = std::min(rng.UniformStep(4.0, 5.0, 0.5), half.y() - 2.5);
  band.partition_y_m = band.side * (half.y() - depth_m);
  if (depth_m < 3.0) return band;  // too shallow a hall: no rooms
  std::vector<int> kinds(rng.Between(1, half.x() >= 12.0 ? 2 : 1), 1);  // 1: meeting room
  kinds.resize(kinds.size() + rng.Between(0, 3), 0);
  for (std::size_t i = kinds.size(); i > 1; --i) std::swap(kinds[i - 1], kinds[rng.Index(i)]);
  for (const int meeting : kinds) {
    const double width_m =
        meeting ? rng.UniformStep(5.0, 7.0, 0.5) : rng.UniformStep(3.0, 3.5, 0.5);
    // Leave at least 6 m of the band open for the lounge corner.
    if (band.end_u_m() + width_m > 2.0 * half.x() - 6.0) break;
    band.edges_u_m.push_back(band.end_u_m() + width_m);
    band.meeting.push_back(meeting == 1);
  }
  return band;
}

void BuildRoomWalls(LayoutContext& ctx, const RoomsBand& band, const std::string& material) {
  if (band.meeting.empty()) return;
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  Wall partition =
      PartitionWall(canvas, {band.X(0.0, half), band.partition_y_m},
                    {band.X(band.end_u_m(), half), band.partition_y_m}, kPartition_m, material);
  for (std::size_t i = 0; i < band.meeting.size(); ++i) {
    const double door_u_m = ctx.rng.Uniform(band.edges_u_m[i] + 1.0, band.edges_u_m[i + 1] - 1.0);
    AddDoorway(canvas, partition, RoundToMillimetre(door_u_m), 0.95, 1.0);
  }
  canvas.AddWall(partition, WallSides::kBoth);
  for (std::size_t i = 1; i < band.edges_u_m.size(); ++i) {
    const double x_m = band.X(band.edges_u_m[i], half);
    canvas.AddWall(PartitionWall(canvas, {x_m, band.partition_y_m}, {x_m, band.side * half.y()},
                                 kPartition_m, material),
                   WallSides::kBoth);
  }
}

// The inner face of the outer wall behind the rooms band.
const WallFace& BandWallFace(const LayoutCanvas& canvas, const RoomsBand& band) {
  return OuterFace(canvas, band.side > 0 ? 2 : 0);
}

void FurnishMeetingRoom(LayoutContext& ctx, const OfficeModels& m, const Eigen::Vector2d& low,
                        const Eigen::Vector2d& high, const WallFace& back) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d center = 0.5 * (low + high);
  const Eigen::Vector2d extent = high - low;
  if (m.meeting_table) {
    // The table's length (its O y axis) along the room's longer side.
    const double yaw_deg = extent.x() >= extent.y() ? 90.0 : 0.0;
    TableWithChairs(canvas, *m.meeting_table, m.chairs.front(), center, yaw_deg, ctx.rng);
  }
  if (m.whiteboard) {
    PlaceOptions options;
    options.margin_m = kWallMargin_m;
    canvas.PlaceAgainst(back, AlongOf(back, center), kWallGap_m, *m.whiteboard, options);
  }
  const Eigen::Vector2d corner(
      ctx.rng.Chance(0.5) ? low.x() + 0.5 : high.x() - 0.5,
      std::abs(low.y()) > std::abs(high.y()) ? low.y() + 0.5 : high.y() - 0.5);
  PlaceNear(canvas, ctx.rng.Pick(m.plants), corner, ctx.rng.Uniform(-180, 180), 0.3, ctx.rng);
}

int FurnishRooms(LayoutContext& ctx, const RoomsBand& band, const OfficeModels& m) {
  const Eigen::Vector2d half = ctx.canvas.half_size_m();
  int meeting_rooms = 0;
  for (std::size_t i = 0; i < band.meeting.size(); ++i) {
    const double x0 = band.X(band.edges_u_m[i], half), x1 = band.X(band.edges_u_m[i + 1], half);
    const double inner_y = band.partition_y_m + band.side * 0.5 * kPartition_m;
    const double outer_y = band.side * (half.y() - 0.1);
    const Eigen::Vector2d low(std::min(x0, x1) + 0.06, std::min(inner_y, outer_y));
    const Eigen::Vector2d high(std::max(x0, x1) - 0.06, std::max(inner_y, outer_y));
    if (band.meeting[i]) {
      FurnishMeetingRoom(ctx, m, low, high, BandWallFace(ctx.canvas, band));
      ++meeting_rooms;
    } else {
      const double width_m = std::abs(high.x() - low.x());
      FurnishSmallOffice(ctx.canvas, m.desk, ctx.rng.Pick(m.desk_chairs), ctx.rng.Pick(m.cabinets),
                         BandWallFace(ctx.canvas, band), 0.5 * (low + high), width_m, ctx.rng);
    }
  }
  return meeting_rooms;
}

// One row of desks along x at y_m, fronts (and chairs) towards `facing` (+1: +y).
int DeskRow(LayoutContext& ctx, const OfficeModels& m, double x0, double x1, double y_m,
            double facing) {
  const double pitch_m = m.desk.width_m + 0.04;
  const int count = static_cast<int>((x1 - x0) / pitch_m);
  const double start_m = 0.5 * (x0 + x1) - 0.5 * (count - 1) * pitch_m;
  int desks = 0;
  for (int k = 0; k < count; ++k) {
    if (ctx.rng.Chance(0.08)) continue;  // a gap in the row: a desk moved away
    const Eigen::Vector2d desk_p(start_m + k * pitch_m, y_m);
    const double yaw_deg = facing > 0 ? 90.0 : -90.0;
    if (!ctx.canvas.Place(m.desk, desk_p, yaw_deg, WithMargin(0.01))) continue;
    ++desks;
    if (ctx.rng.Chance(0.07)) continue;  // nobody's chair
    const ModelChoice& chair = ctx.rng.Chance(0.8) ? m.desk_chairs.front() : m.desk_chairs.back();
    const Eigen::Vector2d chair_p(
        desk_p.x() + ctx.rng.Uniform(-0.12, 0.12),
        y_m + facing * (0.5 * m.desk.depth_m + kChairGap_m + 0.5 * chair.depth_m));
    ctx.canvas.Place(chair, chair_p, yaw_deg + 180.0 + ctx.rng.Uniform(-20, 20));
  }
  return desks;
}

// Back-to-back desk pairs (chairs outside) filling y_near..y_far (|y_near| < |y_far|),
// the first pair at the aisle edge, a single row where a pair no longer fits.
int DeskBlock(LayoutContext& ctx, const OfficeModels& m, double x0, double x1, double y_near,
              double y_far) {
  const double chair_m =
      std::max(m.desk_chairs.front().depth_m, m.desk_chairs.back().depth_m) + kChairGap_m;
  const double pair_m = 2.0 * (m.desk.depth_m + chair_m) + 0.02;
  const double single_m = m.desk.depth_m + chair_m;
  const double away = y_far > y_near ? 1.0 : -1.0;
  double cursor_m = 0.0;
  const double depth_m = std::abs(y_far - y_near);
  int desks = 0;
  while (cursor_m + single_m <= depth_m) {
    if (cursor_m + pair_m <= depth_m) {
      const double back_y = y_near + away * (cursor_m + chair_m + m.desk.depth_m + 0.01);
      desks += DeskRow(ctx, m, x0, x1, back_y - away * (0.5 * m.desk.depth_m + 0.01), -away);
      desks += DeskRow(ctx, m, x0, x1, back_y + away * (0.5 * m.desk.depth_m + 0.01), away);
      cursor_m += pair_m + kBlockAisle_m;
    } else {
      desks += DeskRow(ctx, m, x0, x1, y_near + away * (cursor_m + chair_m + 0.5 * m.desk.depth_m),
                       -away);
      cursor_m += single_m + kBlockAisle_m;
    }
  }
  return desks;
}

int FurnishOpenFloor(LayoutContext& ctx, const RoomsBand& band, const OfficeModels& m,
                     double cross_x) {
  const Eigen::Vector2d half = ctx.canvas.half_size_m();
  const double x0 = -half.x() + kWallZone_m, x1 = half.x() - kWallZone_m;
  const double corridor_edge = band.meeting.empty()
                                   ? band.side * (half.y() - kWallZone_m)
                                   : band.partition_y_m - band.side * (0.5 * kPartition_m + 1.3);
  int desks = 0;
  // Rows start a little off the aisle's edge: a chair turned on its castors still clears it.
  const double aisle_edge = kAisleHalf_m + 0.15;
  for (const auto& [y_near, y_far] :
       {std::make_pair(-band.side * aisle_edge, -band.side * (half.y() - kWallZone_m)),
        std::make_pair(band.side * aisle_edge, corridor_edge)}) {
    if ((y_far - y_near) * (y_near > 0 ? 1.0 : -1.0) <= 0.0) continue;
    desks += DeskBlock(ctx, m, x0, cross_x - 0.8, y_near, y_far);
    desks += DeskBlock(ctx, m, cross_x + 0.8, x1, y_near, y_far);
  }
  return desks;
}

// Fridge, water cooler and a cabinet along the end wall past the rooms, a sofa against
// the band's outer wall.
bool FurnishLounge(LayoutContext& ctx, const RoomsBand& band, const OfficeModels& m) {
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const WallFace& end = OuterFace(canvas, band.direction > 0 ? 1 : 3);
  const double corner_along_m = AlongOf(end, {band.direction * half.x(), band.side * half.y()});
  std::vector<ModelChoice> kitchen;
  for (const auto& model : {m.fridge, m.water_cooler}) {
    if (model) kitchen.push_back(*model);
  }
  kitchen.push_back(m.cabinets.front());
  double total_m = 0.0;
  for (const ModelChoice& model : kitchen) total_m += model.width_m + 0.1;
  const double from_m = corner_along_m < 1.0 ? 0.3 : corner_along_m - 0.3 - total_m;
  const int placed = PlaceInOrder(canvas, end, from_m, kitchen, 0.1);
  if (m.sofa && !band.meeting.empty()) {
    const WallFace& back = BandWallFace(canvas, band);
    const double lounge_x = band.X(0.5 * (band.end_u_m() + 2.0 * half.x()), half);
    PlaceOptions options;
    options.margin_m = kWallMargin_m;
    canvas.PlaceAgainst(back, AlongOf(back, {lounge_x, 0.0}), kWallGap_m, *m.sofa, options);
  }
  return placed > 0;
}

void AddExteriorDoors(LayoutContext& ctx, const RoomsBand& band, const OfficeModels& m) {
  const WallFace& front = OuterFace(ctx.canvas, band.side > 0 ? 0 : 2);
  const int doors = ctx.rng.Between(1, 2);
  for (int i = 0; i < doors; ++i) {
    const double along_m = ctx.rng.Uniform(1.5, front.length_m() - 1.5);
    AddDoorModel(ctx.canvas, front, along_m, m.door);
  }
  // The end wall behind the rooms' first room gets one too, on the open floor's side.
  const WallFace& start = OuterFace(ctx.canvas, band.direction > 0 ? 3 : 1);
  AddDoorModel(ctx.canvas, start,
               AlongOf(start, {0.0, -band.side * 0.5 * ctx.canvas.half_size_m().y()}), m.door);
}

void LineTheWalls(LayoutContext& ctx, const OfficeModels& m) {
  for (int side = 0; side < 4; ++side) {
    const WallFace& face = OuterFace(ctx.canvas, side);
    LineAlongFace(ctx.canvas, face, 0.4, face.length_m() - 0.4, m.cabinets,
                  ctx.rng.Uniform(0.2, 1.0), 0.4, ctx.rng);
  }
  const Eigen::Vector2d half = ctx.canvas.half_size_m();
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      if (ctx.rng.Chance(0.3)) continue;
      const Eigen::Vector2d corner(sx * (half.x() - 0.55), sy * (half.y() - 0.55));
      PlaceNear(ctx.canvas, ctx.rng.Pick(m.plants), corner, ctx.rng.Uniform(-180, 180), 0.4,
                ctx.rng);
    }
  }
}

Status LayOutOffice(LayoutContext& ctx) {
  auto models = PickOfficeModels(ctx);
  if (!models) return models.status();
  const OfficeModels& m = *models;
  LayoutCanvas& canvas = ctx.canvas;
  const Eigen::Vector2d half = canvas.half_size_m();
  const std::string partition = AddVariedMaterial(
      canvas.scene(), "partition",
      SurfaceStyle{
          ProceduralPattern::kPlanks, {{0.85f, 0.8f, 0.72f}, {0.8f, 0.82f, 0.85f}}, 2.0, 0.05f},
      ctx.rng);
  const RoomsBand band = PlanRooms(ctx, ctx.rng);
  canvas.KeepClear({0.0, 0.0}, {2.0 * half.x(), 2.0 * kAisleHalf_m});
  const double cross_x = ctx.rng.UniformStep(-half.x() / 3.0, half.x() / 3.0, 0.5);
  const double band_edge = band.meeting.empty() ? band.side * half.y() : band.partition_y_m;
  canvas.KeepClear({cross_x, 0.5 * (band_edge - band.side * half.y())},
                   {1.6, std::abs(band_edge + band.side * half.y())});
  BuildRoomWalls(ctx, band, partition);
  AddExteriorDoors(ctx, band, m);
  const int meeting_rooms = FurnishRooms(ctx, band, m);
  const int offices = static_cast<int>(band.meeting.size()) - meeting_rooms;
  const int desks = FurnishOpenFloor(ctx, band, m, cross_x);
  const bool lounge = FurnishLounge(ctx, band, m);
  LineTheWalls(ctx, m);
  if (m.whiteboard && ctx.rng.Chance(0.6)) {
    const WallFace& front = OuterFace(canvas, band.side > 0 ? 0 : 2);
    PlaceOptions options;
    options.margin_m = kWallMargin_m;
    canvas.PlaceAgainst(front, ctx.rng.Uniform(2.0, front.length_m() - 2.0), kWallGap_m,
                        *m.whiteboard, options);
  }
  ctx.summary.push_back(Count(meeting_rooms, "meeting room", "meeting rooms"));
  ctx.summary.push_back(Count(offices, "private office", "private offices"));
  ctx.summary.push_back(Count(desks, "open-plan desk", "open-plan desks"));
  if (lounge) ctx.summary.push_back("a lounge corner");
  return Status::Ok();
}

}  // namespace

KindProfile OfficeProfile() {
  KindProfile profile;
  profile.min_size_m = {14.0, 10.0};
  profile.max_size_m = {80.0, 60.0};
  profile.typical_min_m = {20.0, 14.0};
  profile.typical_max_m = {30.0, 20.0};
  profile.min_ceiling_m = 2.8;
  profile.max_ceiling_m = 3.2;
  profile.wall_thickness_m = 0.2;
  // Carpet and mineral-fibre tiles are close to Lambertian: no highlight.
  profile.floor = {
      ProceduralPattern::kCarpet,
      {{0.55f, 0.6f, 0.7f}, {0.55f, 0.62f, 0.55f}, {0.7f, 0.65f, 0.55f}, {0.45f, 0.46f, 0.5f}},
      1.5,
      0.0f};
  profile.ceiling = {ProceduralPattern::kTiles, {{0.95f, 0.95f, 0.93f}}, 2.4, 0.0f};
  profile.wall = {
      ProceduralPattern::kNoise,
      {{0.92f, 0.9f, 0.84f}, {0.88f, 0.9f, 0.92f}, {0.86f, 0.9f, 0.84f}, {0.93f, 0.91f, 0.88f}},
      3.0,
      0.05f};
  profile.lamps = LampGridOptions{4.0, 0.1, 3.0, 7.0};
  profile.lay_out = LayOutOffice;
  return profile;
}

}  // namespace vireloc::sim
