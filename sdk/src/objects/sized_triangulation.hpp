// A sphere's centre and radius from box-centre rays and box sizes. Each view i
// (camera at t_i, unit centre ray b_i, angular radius a_i of its box) says the centre
// c lies on its ray, (I - b_i b_i^T)(c - t_i) = 0, at the distance its size implies,
// b_i^T (c - t_i) = r / sin(a_i). Both are linear in (c, r). Rays alone cannot place
// an object the robot drives straight at (every ray is the same line); the growth of
// its box as the robot comes closer (looming) can. The linear solution seeds a Ceres
// fit of angles and log distances, which is not biased towards the cameras the way
// distances across the rays are.
#pragma once

#include <vector>

#include "objects/object_observation.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

// How well one box gives its object's direction and its distance (through its size):
// these weight the two kinds of constraint and yield the centre's uncertainty.
struct SizeTriangulationNoise {
  double bearing_sigma_rad = 0.008;  // box centre (~2 px) and the SLAM heading (~0.3 deg)
  double relative_size_sigma = 0.1;  // box size; shape and occlusion make it loose
};

struct SizedSphere {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  double radius_m = 0;
  double center_sigma_m = 0;  // largest standard deviation of the centre (linear model)
};

// Uses the whole boxes' sizes (a box edge within `border_margin_px` of the image
// border may be the border cutting the object off: such a box gives no size) and every
// view's ray. Fails with fewer than 2 whole boxes, or when rays and sizes leave the
// centre undetermined or the radius non-positive.
Result<SizedSphere> TriangulateWithSizes(const std::vector<ObjectObservation>& views,
                                         const SizeTriangulationNoise& noise,
                                         double border_margin_px = 2.0);

}  // namespace vireloc::internal
