// Refines an ellipsoid's nine parameters (centre, orientation, three semi-axes) on its
// observations with Ceres.
//
// Cost: the box-bounds residual (QuadricSLAM-style): for each view, the four edges of
// the tight box around the projected ellipse C* = P Q* P^T, in closed form, minus the
// detection box's edges, in pixels. Why this rather than an ellipse-to-ellipse
// distance (Wasserstein, Bhattacharyya) against the ellipse inscribed in the box: the
// detector measures a box, not an ellipse, and an object seen at an angle fills its
// box unlike its inscribed ellipse, so an inscribed-ellipse cost is biased by
// construction; box edges are also what the image border cuts, so a cut edge can
// simply be left out, which an ellipse distance cannot do. A Huber loss caps the pull
// of a bad box.
//
// Whose silhouette: the ellipsoid's own (C* = P Q* P^T), or that of the cuboid it is
// inscribed in (half extents = semi-axes). Desks, cabinets and cars are box-shaped:
// seen from one side over a narrow spread of views their boxes are bounded by a near
// and a far corner, which no ellipsoid's silhouette reproduces, and the ellipsoid fit
// then moves the centre towards the camera (0.22 m for a 1.4 x 0.7 m desk seen over
// 32 deg from 3.5 m, noise-free; the cuboid: 0). Plants and chairs are rounder. By
// default both are fitted and the one with the smaller residual is kept; the result
// is the ellipsoid either way (the map and relocalization use ellipsoids).
#pragma once

#include <limits>
#include <vector>

#include "objects/object_observation.hpp"
#include "vireloc/ellipsoid.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

enum class SilhouetteModel { kEllipsoid, kCuboid, kAuto };

struct EllipsoidRefineOptions {
  SilhouetteModel silhouette = SilhouetteModel::kAuto;
  double border_margin_px = 2.0;  // edges this close to the image border are left out
  double huber_px = 4.0;          // residuals above this count linearly
  int max_iterations = 40;
  double max_axis_m = 20.0;       // an ellipsoid growing beyond this is rejected
  // Weight (px per unit of log-axis change) of a weak pull of each semi-axis towards
  // the starting size. Views from one side leave the depth extent unobserved, and
  // without this the solver flattens that axis to zero, dragging the centre with it.
  double axis_prior_px = 2.0;
  // The size the prior pulls towards (e.g. the first sphere's radius, so refits do
  // not ratchet an axis down); 0 = the starting ellipsoid's own axes.
  double prior_radius_m = 0.0;
  // Objects stand upright (ground robots, furniture): only the yaw of the ellipsoid is
  // free, one of its axes stays vertical. Seven parameters instead of nine; the
  // starting rotation's tilt is dropped.
  bool upright = false;
  // Manhattan prior, upright fits only: the walls' direction in W (wall_direction.hpp)
  // or NaN for none. The yaw is pulled towards it or a right angle to it, with
  // residual wall_alignment_px * sin(2 * (yaw - wall_yaw_rad)) under a Cauchy loss of
  // kWallAlignmentScalePx: decisive where the boxes leave the yaw open (views from
  // one straight stretch fit a family of turned and resized footprints equally
  // well), negligible against boxes that turn an object to stand at an angle.
  double wall_yaw_rad = std::numeric_limits<double>::quiet_NaN();
  double wall_alignment_px = 50.0;
  // Upright fits only: the object stands on the floor, its lowest point at the mean
  // floor_z_m of its views, with residual floor_contact_px_per_m * gap under a Huber
  // loss of 20 px. The box's lower edge is then the floor contact's image, which gives
  // the depth that views from one direction leave open. Views without a floor height
  // do not count; none: no residual.
  bool on_floor = false;
  double floor_contact_px_per_m = 100.0;
};

struct EllipsoidRefineSummary {
  int views_used = 0;
  int iterations = 0;
  double initial_rms_px = 0.0;
  double final_rms_px = 0.0;
  bool cuboid = false;  // the cuboid's silhouette explained the boxes better
};

// Starts from `initial` (a sphere from InitializeSphere, or the last refinement).
// Views where `initial` does not project to an ellipse are left out. Fails with
// fewer than 3 usable views, when Ceres finds no usable solution, or when the result
// is implausible (an axis above max_axis_m, or a camera inside it).
Result<Ellipsoid> RefineEllipsoid(const Ellipsoid& initial,
                                  const std::vector<ObjectObservation>& views,
                                  const EllipsoidRefineOptions& options,
                                  EllipsoidRefineSummary* summary = nullptr);

}  // namespace vireloc::internal
