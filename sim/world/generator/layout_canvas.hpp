// The scene a generator is laying out, with what it has to respect: the walls and
// pillars built so far, the objects placed so far and the areas kept clear (aisles,
// door approaches, the origin). A model goes in only where its box touches none of
// them, so a generated scene never has furniture inside a wall or inside another
// piece. Boxes are the ones the World builds (the catalog size, centred on the
// object's position, from its elevation up), so what the canvas accepts the World's
// free space agrees with.
//
// Positions are rounded to the millimetre as they are placed: the scene file holds
// millimetres, and the checks here must see the values the World will read.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/world/generator/model_catalog.hpp"
#include "sim/world/oriented_box.hpp"
#include "sim/world/scene_description.hpp"

namespace vireloc::sim {

// The visible surface of a wall, `a_m` to `b_m`, the room on its left: `normal` points
// into the room. Openings, as ranges along the face, take neither furniture nor posters.
struct WallFace {
  Eigen::Vector2d a_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d b_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
  double height_m = 3.0;
  std::vector<std::pair<double, double>> openings_m;  // [from, to] along the face

  double length_m() const { return (b_m - a_m).norm(); }
  Eigen::Vector2d direction() const { return (b_m - a_m) / length_m(); }
  Eigen::Vector2d At(double along_m) const { return a_m + direction() * along_m; }
  double facing_deg() const;  // the direction of `normal`
  bool InOpening(double from_m, double to_m) const;
};

// Which faces of a wall the layout may use: the left one only (outer walls, listed
// counter-clockwise), both (partitions) or none (rack beams).
enum class WallSides { kLeft, kBoth, kNone };

struct PlaceOptions {
  double margin_m = 0.04;             // free gap to everything already there (< a wall gap)
  std::optional<std::string> label;   // instead of the model's
  std::optional<double> elevation_m;  // instead of the catalog's
  double scale = 1.0;                 // uniform, on top of the catalog size
  bool detectable = true;
  bool obstacle = true;
};

// Default options with another margin (rows of desks stand closer than free pieces).
inline PlaceOptions WithMargin(double margin_m) {
  PlaceOptions options;
  options.margin_m = margin_m;
  return options;
}

class LayoutCanvas {
 public:
  // A rectangular hall [-size/2, size/2] around the origin, floor and ceiling included.
  LayoutCanvas(const Eigen::Vector2d& size_m, double ceiling_m, const std::string& floor_material,
               const std::string& ceiling_material);

  SceneDescription& scene() { return scene_; }
  const SceneDescription& scene() const { return scene_; }
  Eigen::Vector2d half_size_m() const { return half_size_m_; }
  double ceiling_m() const { return ceiling_m_; }

  void AddWall(const Wall& wall, WallSides sides);
  // The four outer walls on the floor's edge, counter-clockwise (inside on the left).
  void AddOuterWalls(double thickness_m, const std::string& material);
  void AddPillar(const Block& pillar);
  // Floor area no object may overlap, from the floor to the ceiling.
  void KeepClear(const Eigen::Vector2d& center_m, const Eigen::Vector2d& size_m,
                 double yaw_deg = 0.0);

  // True when `box` grown by margin_m lies on the floor and touches nothing built,
  // placed or kept clear.
  bool Fits(const OrientedBox& box, double margin_m) const;
  // Places the model with its footprint centre at p_m and its front towards yaw_deg
  // when it fits; false (and nothing placed) when it does not.
  bool Place(const ModelChoice& model, const Eigen::Vector2d& p_m, double yaw_deg,
             const PlaceOptions& options = {});
  // Places the model with its back to `face`, `along_m` from the face's start (its
  // centre), `gap_m` off the surface, its front into the room; not across an opening.
  bool PlaceAgainst(const WallFace& face, double along_m, double gap_m, const ModelChoice& model,
                    const PlaceOptions& options = {});
  // Removes a placed object (the reachability repair uses it).
  void RemoveObject(std::size_t index);

  const std::vector<WallFace>& faces() const { return faces_; }
  // Every box the free space is made of: walls, pillars and obstacle objects.
  std::vector<OrientedBox> ObstacleBoxes() const;
  const std::vector<OrientedBox>& object_boxes() const { return object_boxes_; }
  // Walls, pillars and objects: what may hide a poster.
  bool Blocked(const OrientedBox& box) const;

  std::string UniqueName(const std::string& stem);

 private:
  bool OnFloor(const OrientedBox& box, double margin_m) const;

  SceneDescription scene_;
  Eigen::Vector2d half_size_m_;
  double ceiling_m_;
  std::vector<OrientedBox> structure_boxes_;  // walls and pillars
  std::vector<OrientedBox> object_boxes_;     // aligned with scene_.objects
  std::vector<OrientedBox> clear_boxes_;
  std::vector<WallFace> faces_;
  std::vector<std::pair<std::string, int>> name_counts_;
};

// Separating-axis test of two upright boxes: true when their volumes overlap (touching
// faces do not), the second grown by margin_m in x and y.
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b, double margin_m);

// The box the World gives an object: catalog size times scale, centred on its position,
// from its elevation up.
OrientedBox ObjectBox(const ModelChoice& model, const Eigen::Vector2d& p_m, double yaw_deg,
                      double elevation_m, double scale = 1.0);

double RoundToMillimetre(double value);

}  // namespace vireloc::sim
