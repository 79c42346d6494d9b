// Plane geometry of robot paths in W: the laterally offset relocalization path, evenly
// spaced poses along a polyline, and the check that a path stays inside the map.
// Pure functions; the world's free-space test comes in as a callback so this file does
// not depend on the world's classes.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

using Polyline2d = std::vector<Eigen::Vector2d>;

double PathLength(const Polyline2d& path_W);

// Distance from p_W to the nearest point of the polyline (a single vertex is a
// point; an empty path is infinitely far).
double DistanceToPath(const Polyline2d& path_W, const Eigen::Vector2d& p_W);

// The polyline shifted by `offset_m` to its left (negative: right), in pieces. At a
// turn of up to 90 deg the vertex moves along the bisector of the two segments'
// normals, mitred so both stay `offset_m` away; a sharper turn (an out-and-back
// path's U-turn) ends the piece there and starts the next on the new segment's side,
// because any connector between the two sides would pass closer to the path than
// `offset_m`. Fewer than two vertices are returned unchanged, as one piece.
std::vector<Polyline2d> OffsetPieces(const Polyline2d& path_W, double offset_m);

// `count` planar poses X_WB evenly spaced along the path (both ends included when
// count > 1), heading along the segment they lie on.
std::vector<Pose> SamplePosesAlong(const Polyline2d& path_W, int count);
// The same along pieces walked one after the other (nothing between them).
std::vector<Pose> SamplePosesAlong(const std::vector<Polyline2d>& pieces_W, int count);

// Poses every `spacing_m` along the path, heading along it (the mapping frames).
std::vector<Pose> PosesEvery(const Polyline2d& path_W, double spacing_m);

// Axis-aligned bounds of the map in W (metres).
struct MapBounds {
  Eigen::Vector2d min_W{0, 0};
  Eigen::Vector2d max_W{0, 0};
  bool Contains(const Eigen::Vector2d& p_W) const {
    return p_W.x() >= min_W.x() && p_W.y() >= min_W.y() && p_W.x() <= max_W.x() &&
           p_W.y() <= max_W.y();
  }
};

// Free-space test of the world: true when a disc of radius_m at (x, y) is free.
using FreeSpaceTest = std::function<bool(double x_m, double y_m, double radius_m)>;

// Checks every pose of the relocalization path: inside `bounds` and, when `is_free`
// is given, free with `clearance_m`. The error names the scenario file, the key
// (`relocalization.offset_m`), its value and the first pose that leaves the map.
Status CheckOffsetPathInsideMap(const std::string& scenario_file, double offset_m,
                                const std::vector<Pose>& poses_W, const MapBounds& bounds,
                                const FreeSpaceTest& is_free, double clearance_m);

}  // namespace vireloc::sim
