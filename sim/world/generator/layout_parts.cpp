#include "sim/world/generator/layout_parts.hpp"

#include <cmath>

namespace vireloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector2d Rotated(const Eigen::Vector2d& v, double yaw_deg) {
  const double c = std::cos(yaw_deg * kPi / 180.0), s = std::sin(yaw_deg * kPi / 180.0);
  return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace

std::optional<ModelChoice> OptionalModel(LayoutContext& ctx, ModelRole role) {
  auto model = ctx.catalog.PickOne(role, ctx.rng);
  if (model) return *model;
  ctx.notes.push_back(model.message() + ": none placed");
  return std::nullopt;
}

int LineAlongFace(LayoutCanvas& canvas, const WallFace& face, double from_m, double to_m,
                  const std::vector<ModelChoice>& models, double gap_m, double skip_chance,
                  SeededRandom& rng) {
  int placed = 0;
  double cursor_m = from_m;
  PlaceOptions options;
  options.margin_m = kWallMargin_m;
  while (cursor_m < to_m) {
    const ModelChoice& model = rng.Pick(models);
    if (cursor_m + model.width_m > to_m) break;
    const double along_m = cursor_m + 0.5 * model.width_m;
    if (rng.Chance(skip_chance)) {
      cursor_m += model.width_m + gap_m;
      continue;
    }
    if (canvas.PlaceAgainst(face, along_m, kWallGap_m, model, options)) {
      ++placed;
      cursor_m += model.width_m + gap_m;
    } else {
      cursor_m += 0.25;  // something is in the way: look a little further on
    }
  }
  return placed;
}

int PlaceInOrder(LayoutCanvas& canvas, const WallFace& face, double from_m,
                 const std::vector<ModelChoice>& models, double gap_m) {
  int placed = 0;
  double cursor_m = from_m;
  PlaceOptions options;
  options.margin_m = kWallMargin_m;
  for (const ModelChoice& model : models) {
    if (canvas.PlaceAgainst(face, cursor_m + 0.5 * model.width_m, kWallGap_m, model, options)) {
      ++placed;
      cursor_m += model.width_m + gap_m;
    }
  }
  return placed;
}

double AlongOf(const WallFace& face, const Eigen::Vector2d& p_m) {
  return (p_m - face.a_m).dot(face.direction());
}

int TableWithChairs(LayoutCanvas& canvas, const ModelChoice& table, const ModelChoice& chair,
                    const Eigen::Vector2d& center_m, double yaw_deg, SeededRandom& rng) {
  if (!canvas.Place(table, center_m, yaw_deg)) return 0;
  const int per_side = std::max(1, static_cast<int>(table.width_m / 0.7));
  const double spacing_m = table.width_m / per_side;
  int chairs = 0;
  for (const double side : {1.0, -1.0}) {
    for (int k = 0; k < per_side; ++k) {
      if (rng.Chance(0.1)) continue;  // a chair taken away
      const Eigen::Vector2d p_T(side * (0.5 * table.depth_m + 0.08 + 0.5 * chair.depth_m),
                                (k - 0.5 * (per_side - 1)) * spacing_m + rng.Uniform(-0.05, 0.05));
      const double chair_yaw = yaw_deg + (side > 0 ? 180.0 : 0.0) + rng.Uniform(-6.0, 6.0);
      if (canvas.Place(chair, center_m + Rotated(p_T, yaw_deg), chair_yaw)) ++chairs;
    }
  }
  return chairs;
}

void FurnishSmallOffice(LayoutCanvas& canvas, const ModelChoice& desk, const ModelChoice& chair,
                        const ModelChoice& cabinet, const WallFace& back,
                        const Eigen::Vector2d& center_m, double width_m, SeededRandom& rng) {
  PlaceOptions against;
  against.margin_m = kWallMargin_m;
  const double center_along_m = AlongOf(back, center_m);
  if (canvas.PlaceAgainst(back, center_along_m, kWallGap_m, desk, against)) {
    const Eigen::Vector2d chair_p =
        back.At(center_along_m) +
        back.normal * (kWallGap_m + desk.depth_m + kChairGap_m + 0.5 * chair.depth_m);
    canvas.Place(chair, chair_p, back.facing_deg() + 180.0 + rng.Uniform(-20, 20));
  }
  const double side = rng.Chance(0.5) ? 1.0 : -1.0;
  canvas.PlaceAgainst(back, center_along_m + side * (0.5 * width_m - 0.15 - 0.5 * cabinet.width_m),
                      kWallGap_m, cabinet, against);
}

bool PlaceNear(LayoutCanvas& canvas, const ModelChoice& model, const Eigen::Vector2d& center_m,
               double yaw_deg, double reach_m, SeededRandom& rng, const PlaceOptions& options) {
  if (canvas.Place(model, center_m, yaw_deg, options)) return true;
  for (int attempt = 0; attempt < 12; ++attempt) {
    const Eigen::Vector2d shift(rng.Uniform(-reach_m, reach_m), rng.Uniform(-reach_m, reach_m));
    if (canvas.Place(model, center_m + shift, yaw_deg, options)) return true;
  }
  return false;
}

void AddDoorway(LayoutCanvas& canvas, Wall& wall, double along_m, double width_m, double depth_m) {
  wall.openings.push_back({along_m, width_m, std::min(2.1, wall.height_m)});
  const Eigen::Vector2d direction = (wall.to_m - wall.from_m).normalized();
  const double yaw_deg = std::atan2(direction.y(), direction.x()) * 180.0 / kPi;
  canvas.KeepClear(wall.from_m + direction * along_m,
                   Eigen::Vector2d(width_m + 0.4, 2.0 * depth_m + wall.thickness_m), yaw_deg);
}

bool AddDoorModel(LayoutCanvas& canvas, const WallFace& face, double along_m,
                  const ModelChoice& door, double approach_m) {
  PlaceOptions options;
  options.margin_m = 0.005;  // flush with the wall: the door stands in its plane
  if (!canvas.PlaceAgainst(face, along_m, 0.01, door, options)) return false;
  const Eigen::Vector2d front =
      face.At(along_m) + face.normal * (door.depth_m + 0.05 + 0.5 * approach_m);
  canvas.KeepClear(front, Eigen::Vector2d(approach_m, door.width_m + 0.4), face.facing_deg());
  return true;
}

Wall PartitionWall(const LayoutCanvas& canvas, const Eigen::Vector2d& from_m,
                   const Eigen::Vector2d& to_m, double thickness_m, const std::string& material) {
  Wall wall;
  wall.from_m = Eigen::Vector2d(RoundToMillimetre(from_m.x()), RoundToMillimetre(from_m.y()));
  wall.to_m = Eigen::Vector2d(RoundToMillimetre(to_m.x()), RoundToMillimetre(to_m.y()));
  wall.height_m = canvas.ceiling_m();
  wall.thickness_m = thickness_m;
  wall.material = material;
  return wall;
}

std::vector<WallFace> NewestFaces(const LayoutCanvas& canvas, std::size_t count) {
  const auto& faces = canvas.faces();
  return std::vector<WallFace>(faces.end() - static_cast<std::ptrdiff_t>(count), faces.end());
}

const WallFace& OuterFace(const LayoutCanvas& canvas, int side) { return canvas.faces()[side]; }

std::string Count(int count, const std::string& singular, const std::string& plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

}  // namespace vireloc::sim
