// Which detection/object triples are worth a P3P call. Every label-consistent triple
// is a candidate; cheap checks drop most before P3P: a detection's box size and an
// object's semi-axes bound the object's depth, and two pairs are only compatible when
// the distance between the two objects can be reached by points on the two box-centre
// rays within those depth ranges. Survivors are ordered by how well their distances
// fit, so capping the count keeps the most plausible ones.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "vireloc/detection.hpp"
#include "vireloc/image.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc::internal {

struct TripleOptions {
  double max_depth_m = 30.0;
  double depth_tolerance = 0.5;  // depth ranges widened by this fraction
  double border_margin_px = 2.0; // a cut box side gives no lower depth bound
  int max_triples = 400;
};

struct Triple {
  std::array<int, 3> detection;  // indices into the detections given
  std::array<int, 3> object;     // indices into map.objects()
  double misfit = 0.0;           // lower is more plausible
};

// `detections` are the usable ones (label present in the map); the result is capped
// at options.max_triples, most plausible first, in a deterministic order. `feasible`
// receives the count before the cap.
std::vector<Triple> CandidateTriples(const std::vector<Detection>& detections,
                                     const ObjectMap& map, const CameraIntrinsics& intrinsics,
                                     const TripleOptions& options, int* feasible = nullptr);

}  // namespace vireloc::internal
