#include "sim/world/generator/layout_canvas.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/world/floor_plan_mesh.hpp"

namespace vireloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

std::array<Eigen::Vector2d, 2> Axes(const OrientedBox& box) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  return {Eigen::Vector2d(c, s), Eigen::Vector2d(-s, c)};
}

// Half the extent of the box's footprint projected on `axis`.
double ProjectedHalf(const OrientedBox& box, const Eigen::Vector2d& axis, double grow_m) {
  const auto axes = Axes(box);
  return (0.5 * box.size_m.x() + grow_m) * std::abs(axes[0].dot(axis)) +
         (0.5 * box.size_m.y() + grow_m) * std::abs(axes[1].dot(axis));
}

std::array<Eigen::Vector2d, 4> Corners(const OrientedBox& box, double grow_m) {
  const auto axes = Axes(box);
  const Eigen::Vector2d hx = (0.5 * box.size_m.x() + grow_m) * axes[0];
  const Eigen::Vector2d hy = (0.5 * box.size_m.y() + grow_m) * axes[1];
  return {box.center_m + hx + hy, box.center_m + hx - hy, box.center_m - hx - hy,
          box.center_m - hx + hy};
}

}  // namespace

double RoundToMillimetre(double value) {
  const double rounded = std::round(value * 1000.0) / 1000.0;
  return rounded == 0.0 ? 0.0 : rounded;  // no "-0" in the file
}

double WallFace::facing_deg() const { return std::atan2(normal.y(), normal.x()) / kDegToRad; }

bool WallFace::InOpening(double from_m, double to_m) const {
  return std::any_of(openings_m.begin(), openings_m.end(), [&](const auto& opening) {
    return from_m < opening.second && to_m > opening.first;
  });
}

bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b, double margin_m) {
  if (a.z_min_m >= b.z_max_m() || b.z_min_m >= a.z_max_m()) return false;
  const Eigen::Vector2d d = b.center_m - a.center_m;
  for (const OrientedBox* box : {&a, &b}) {
    for (const Eigen::Vector2d& axis : Axes(*box)) {
      const double reach = ProjectedHalf(a, axis, 0.0) + ProjectedHalf(b, axis, margin_m);
      if (std::abs(d.dot(axis)) >= reach) return false;
    }
  }
  return true;
}

OrientedBox ObjectBox(const ModelChoice& model, const Eigen::Vector2d& p_m, double yaw_deg,
                      double elevation_m, double scale) {
  OrientedBox box;
  box.center_m = p_m;
  box.yaw_rad = yaw_deg * kDegToRad;
  box.size_m = scale * Eigen::Vector3d(model.depth_m, model.width_m, model.height_m);
  box.z_min_m = elevation_m;
  return box;
}

LayoutCanvas::LayoutCanvas(const Eigen::Vector2d& size_m, double ceiling_m,
                           const std::string& floor_material, const std::string& ceiling_material)
    : half_size_m_(0.5 * size_m), ceiling_m_(ceiling_m) {
  const double x = half_size_m_.x(), y = half_size_m_.y();
  const std::vector<Eigen::Vector2d> outline = {{-x, -y}, {x, -y}, {x, y}, {-x, y}};
  scene_.floors.push_back(FloorArea{outline, 0.0, floor_material});
  scene_.ceilings.push_back(FloorArea{outline, ceiling_m, ceiling_material});
}

void LayoutCanvas::AddWall(const Wall& wall, WallSides sides) {
  scene_.walls.push_back(wall);
  const std::vector<OrientedBox> boxes = WallBoxes(wall);
  structure_boxes_.insert(structure_boxes_.end(), boxes.begin(), boxes.end());
  if (sides == WallSides::kNone) return;
  const Eigen::Vector2d along = (wall.to_m - wall.from_m).normalized();
  const Eigen::Vector2d left(-along.y(), along.x());
  const double length_m = (wall.to_m - wall.from_m).norm();
  for (const double side : {1.0, -1.0}) {
    if (side < 0 && sides == WallSides::kLeft) continue;
    WallFace face;
    const Eigen::Vector2d offset = side * 0.5 * wall.thickness_m * left;
    // The right face runs the other way, so the room stays on the face's left.
    face.a_m = (side > 0 ? wall.from_m : wall.to_m) + offset;
    face.b_m = (side > 0 ? wall.to_m : wall.from_m) + offset;
    face.normal = side * left;
    face.height_m = wall.height_m;
    for (const WallOpening& opening : wall.openings) {
      const double centre_m = side > 0 ? opening.along_m : length_m - opening.along_m;
      face.openings_m.emplace_back(centre_m - 0.5 * opening.width_m,
                                   centre_m + 0.5 * opening.width_m);
    }
    faces_.push_back(face);
  }
}

void LayoutCanvas::AddOuterWalls(double thickness_m, const std::string& material) {
  const double x = half_size_m_.x(), y = half_size_m_.y();
  const std::vector<Eigen::Vector2d> corners = {{-x, -y}, {x, -y}, {x, y}, {-x, y}};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    Wall wall;
    wall.from_m = corners[i];
    wall.to_m = corners[(i + 1) % corners.size()];
    wall.height_m = ceiling_m_;
    wall.thickness_m = thickness_m;
    wall.material = material;
    AddWall(wall, WallSides::kLeft);
  }
}

void LayoutCanvas::AddPillar(const Block& pillar) {
  scene_.pillars.push_back(pillar);
  structure_boxes_.push_back(BlockBox(pillar));
}

void LayoutCanvas::KeepClear(const Eigen::Vector2d& center_m, const Eigen::Vector2d& size_m,
                             double yaw_deg) {
  OrientedBox box;
  box.center_m = center_m;
  box.yaw_rad = yaw_deg * kDegToRad;
  box.size_m = Eigen::Vector3d(size_m.x(), size_m.y(), ceiling_m_);
  clear_boxes_.push_back(box);
}

bool LayoutCanvas::OnFloor(const OrientedBox& box, double margin_m) const {
  const std::vector<Eigen::Vector2d>& floor = scene_.floors.front().polygon_m;
  for (const Eigen::Vector2d& corner : Corners(box, margin_m)) {
    if (!PolygonContains(floor, corner)) return false;
  }
  return true;
}

bool LayoutCanvas::Fits(const OrientedBox& box, double margin_m) const {
  if (!OnFloor(box, 0.0)) return false;
  for (const auto* boxes : {&structure_boxes_, &object_boxes_, &clear_boxes_}) {
    for (const OrientedBox& other : *boxes) {
      if (BoxesOverlap(other, box, margin_m)) return false;
    }
  }
  return true;
}

bool LayoutCanvas::Blocked(const OrientedBox& box) const {
  for (const auto* boxes : {&structure_boxes_, &object_boxes_}) {
    for (const OrientedBox& other : *boxes) {
      if (BoxesOverlap(other, box, 0.0)) return true;
    }
  }
  return false;
}

bool LayoutCanvas::Place(const ModelChoice& model, const Eigen::Vector2d& p_m, double yaw_deg,
                         const PlaceOptions& options) {
  const Eigen::Vector2d p(RoundToMillimetre(p_m.x()), RoundToMillimetre(p_m.y()));
  double yaw = std::remainder(yaw_deg, 360.0);
  yaw = RoundToMillimetre(yaw);
  const double elevation_m = RoundToMillimetre(options.elevation_m.value_or(model.elevation_m));
  const double scale = RoundToMillimetre(options.scale);
  const OrientedBox box = ObjectBox(model, p, yaw, elevation_m, scale);
  if (!Fits(box, options.margin_m)) return false;
  PlacedObject object;
  object.label = options.label.value_or(model.label);
  object.name = UniqueName(object.label);
  object.asset = model.reference;
  object.position_m = p;
  object.yaw_deg = yaw;
  if (options.elevation_m) object.elevation_m = elevation_m;
  object.scale = scale;
  object.detectable = options.detectable;
  object.obstacle = options.obstacle;
  scene_.objects.push_back(object);
  object_boxes_.push_back(box);
  return true;
}

bool LayoutCanvas::PlaceAgainst(const WallFace& face, double along_m, double gap_m,
                                const ModelChoice& model, const PlaceOptions& options) {
  if (face.InOpening(along_m - 0.5 * model.width_m - 0.3, along_m + 0.5 * model.width_m + 0.3)) {
    return false;
  }
  const Eigen::Vector2d p = face.At(along_m) + face.normal * (gap_m + 0.5 * model.depth_m);
  return Place(model, p, face.facing_deg(), options);
}

void LayoutCanvas::RemoveObject(std::size_t index) {
  scene_.objects.erase(scene_.objects.begin() + static_cast<std::ptrdiff_t>(index));
  object_boxes_.erase(object_boxes_.begin() + static_cast<std::ptrdiff_t>(index));
}

std::vector<OrientedBox> LayoutCanvas::ObstacleBoxes() const {
  std::vector<OrientedBox> boxes = structure_boxes_;
  for (std::size_t i = 0; i < object_boxes_.size(); ++i) {
    if (scene_.objects[i].obstacle) boxes.push_back(object_boxes_[i]);
  }
  return boxes;
}

std::string LayoutCanvas::UniqueName(const std::string& stem) {
  for (auto& [name, count] : name_counts_) {
    if (name == stem) return stem + "_" + std::to_string(++count);
  }
  name_counts_.emplace_back(stem, 1);
  return stem + "_1";
}

}  // namespace vireloc::sim
