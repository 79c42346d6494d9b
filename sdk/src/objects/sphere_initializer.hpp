// First 3D guess of an object: a sphere from the box-centre rays and box sizes of its
// views (sized_triangulation.hpp; the rays' DLT alone when no two boxes are whole).
// Refined later into an ellipsoid.
// Boxes cut by the image border are left out while enough whole ones remain (their
// centre is not the object's), and one robust pass drops views reprojecting beyond
// max_reprojection_px when at least two thirds agree.
#pragma once

#include <optional>
#include <vector>

#include "objects/object_observation.hpp"
#include "objects/sized_triangulation.hpp"
#include "vireloc/ellipsoid.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

struct SphereInitOptions {
  double min_view_span_deg = 10.0;  // widest angle between two views, at the centre,
  double max_center_sigma_m = 0.2;  // unless rays and sizes fix the centre this well
  SizeTriangulationNoise noise;
  double max_reprojection_px = 100.0;  // any view's box centre vs the projected centre
  double min_depth_m = 0.1;            // in front of every camera by at least this
  double border_margin_px = 2.0;       // box edges this close to the image border are cut
  // Objects stand on the floor (ObjectObservation::floor_z_m): where views span too
  // little for the rays, each whole box's lower edge is the floor contact's image,
  // which places the object along its ray (see FloorSphere); accepted when those
  // per-view centres agree to max_center_sigma_m.
  bool on_floor = false;
};

// Fails (saying which rule) with fewer than 2 views, a centre at infinity (parallel
// rays), behind or too close to a camera, reprojecting too far off, a camera inside
// the sphere, or too narrow a span of viewing directions unless the centre's standard
// deviation (sized_triangulation.hpp) is at most max_center_sigma_m.
// With options.on_floor, an object the rays cannot place (too narrow a span, parallel
// rays, a centre behind a camera) is placed by its boxes' floor contact instead when
// the whole boxes agree on it (FloorSphere in the .cpp).
// `too_narrow`, if given, is set to the sphere when the only rule it breaks is the
// span (it is in front of every camera and reprojects well), and reset otherwise: a
// track can predict from it where its object goes next, though it is no map object.
Result<Ellipsoid> InitializeSphere(const std::vector<ObjectObservation>& views,
                                   const SphereInitOptions& options,
                                   std::optional<Ellipsoid>* too_narrow = nullptr);

}  // namespace vireloc::internal
