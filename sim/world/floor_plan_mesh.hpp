// Meshes for the parts of a scene that are generated from its description rather
// than loaded: walls (with doorway openings), floors and ceilings (polygons),
// pillars and buildings (boxes), posters (quads) and lanes (road strips).
// Texture coordinates run in metres divided by the material's tile size, so a
// texture keeps its real-world scale however big the surface is.
#pragma once

#include <vector>

#include "renderers/common/scene_geometry.hpp"
#include "sim/world/oriented_box.hpp"
#include "sim/world/scene_description.hpp"

namespace vireloc::sim {

// The solid pieces of a wall: one box, or the pieces left and right of each opening
// plus the lintel above it.
std::vector<OrientedBox> WallBoxes(const Wall& wall);

OrientedBox BlockBox(const Block& block);

// Five faces (no bottom) of each box, outward normals, appended to one mesh.
// material and instance_id are left for the caller.
render::Mesh BoxesMesh(const std::vector<OrientedBox>& boxes, double tile_m, bool with_top);
// Only the top face of a box (a roof in its own material).
render::Mesh BoxTopMesh(const OrientedBox& box, double tile_m);

// A horizontal polygon at z_m, facing up (floors) or down (ceilings). Triangulated by
// ear clipping; fails (empty mesh) only for degenerate polygons.
render::Mesh PolygonMesh(const std::vector<Eigen::Vector2d>& polygon_m, double z_m, bool facing_up,
                         double tile_m);

// A flat picture: u from 0 (left, seen from the front) to 1, v from 0 (bottom) to 1.
render::Mesh PosterMesh(const Poster& poster);

// A road strip along the lane's centre line, just above the ground.
render::Mesh LaneMesh(const Lane& lane, double tile_m);

// Ear-clipping triangulation of a simple polygon: index triples, counter-clockwise.
std::vector<std::uint32_t> TriangulatePolygon(const std::vector<Eigen::Vector2d>& polygon_m);

// Twice the signed area (> 0 for counter-clockwise).
double SignedArea2(const std::vector<Eigen::Vector2d>& polygon_m);

bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon_m, const Eigen::Vector2d& p_m);

}  // namespace vireloc::sim
