// Pieces every generated layout is made of: a run of furniture along a wall, a table
// with chairs round it, a doorway with its approach kept clear, a room of partitions.
// Each places through the canvas, so what does not fit is skipped, never forced.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/world/generator/kind_layouts.hpp"

namespace vireloc::sim {

constexpr double kWallGap_m = 0.05;     // between a piece and the wall behind it
constexpr double kWallMargin_m = 0.03;  // the placement margin for pieces against a wall

// A model of the role, or nullopt with a note when the catalog has none: for the
// pieces a layout can do without.
std::optional<ModelChoice> OptionalModel(LayoutContext& ctx, ModelRole role);

// Pieces back to the face from along from_m to to_m, each drawn from `models`, with
// gap_m between them; a slot is left empty with skip_chance. Returns how many went in.
int LineAlongFace(LayoutCanvas& canvas, const WallFace& face, double from_m, double to_m,
                  const std::vector<ModelChoice>& models, double gap_m, double skip_chance,
                  SeededRandom& rng);

// The models in the given order, back to the face from along from_m on, gap_m apart;
// one that does not fit is skipped. Returns how many went in.
int PlaceInOrder(LayoutCanvas& canvas, const WallFace& face, double from_m,
                 const std::vector<ModelChoice>& models, double gap_m);

// How far along the face the foot of p_m lies.
double AlongOf(const WallFace& face, const Eigen::Vector2d& p_m);

// A table at `center_m` turned to yaw_deg, chairs facing it along both long sides (the
// table's O y axis is its length). Returns the chairs placed; 0 chairs and no table
// when the table does not fit.
int TableWithChairs(LayoutCanvas& canvas, const ModelChoice& table, const ModelChoice& chair,
                    const Eigen::Vector2d& center_m, double yaw_deg, SeededRandom& rng);

constexpr double kChairGap_m = 0.1;  // a desk's or bench's edge to the chair at it

// A desk with its back to `back` at the room's centre (center_m projected on the face),
// a chair at it, a cabinet against the same wall in a corner of a room width_m wide.
void FurnishSmallOffice(LayoutCanvas& canvas, const ModelChoice& desk, const ModelChoice& chair,
                        const ModelChoice& cabinet, const WallFace& back,
                        const Eigen::Vector2d& center_m, double width_m, SeededRandom& rng);

// Tries the model at `center_m`, then at a few spots around it (within reach_m).
bool PlaceNear(LayoutCanvas& canvas, const ModelChoice& model, const Eigen::Vector2d& center_m,
               double yaw_deg, double reach_m, SeededRandom& rng, const PlaceOptions& options = {});

// An opening of width_m in `wall` at along_m, with its approach (depth_m each side)
// kept clear. Call before AddWall.
void AddDoorway(LayoutCanvas& canvas, Wall& wall, double along_m, double width_m, double depth_m);

// A door model flush against `face` at along_m (an exterior door: the scene has no
// outside), its approach (approach_m deep) kept clear. False when it does not fit there.
bool AddDoorModel(LayoutCanvas& canvas, const WallFace& face, double along_m,
                  const ModelChoice& door, double approach_m = 1.3);

// A wall segment of the layout's partition material and the canvas's height (or height_m).
Wall PartitionWall(const LayoutCanvas& canvas, const Eigen::Vector2d& from_m,
                   const Eigen::Vector2d& to_m, double thickness_m, const std::string& material);

// The faces AddWall added for the last wall: the indices of the newest `count` faces.
std::vector<WallFace> NewestFaces(const LayoutCanvas& canvas, std::size_t count);

// The inner face of an outer wall: 0 south (normal +y), 1 east, 2 north, 3 west.
const WallFace& OuterFace(const LayoutCanvas& canvas, int side);

// "3 meeting rooms" style counts for the description.
std::string Count(int count, const std::string& singular, const std::string& plural);

}  // namespace vireloc::sim
