// Which meshes may skip their back faces. A mesh is "closed and outward" when, after
// welding vertices at identical positions, every directed edge (a -> b) of its
// triangles occurs exactly once and its reverse (b -> a) exactly once (a watertight,
// consistently wound surface), and its signed volume is positive (the winding is
// counter-clockwise seen from outside, as scene_geometry.hpp asks). Seen from a point
// outside such a surface, every back-facing point lies behind a front-facing point
// of the same surface, so not drawing back faces changes no pixel; the camera checks
// that it is outside (the mesh's box lies wholly beyond the near plane) per frame.
// Pure CPU, no GL, so it is testable.
#pragma once

#include "renderers/common/scene_geometry.hpp"

namespace vireloc::render {

// True if `mesh` is closed and outward as defined above; false for open, non-manifold,
// inconsistently wound, inside-out or degenerate (zero-volume) meshes.
bool IsClosedOutwardMesh(const Mesh& mesh);

}  // namespace vireloc::render
