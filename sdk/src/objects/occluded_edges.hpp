// Which edges of a frame's detection boxes are the object's own outline, and which a
// nearer detected object may have drawn. For objects standing on the floor seen from
// a level camera, the box whose lower edge is lower in the image stands nearer. A
// nearer box that spans another's whole height and holds its left (right) edge is
// where that object may go on behind it: the edge is the occluder's, not the object's.
// Likewise a nearer box spanning another's whole width hides its lower (upper) edge.
// Such edges are left out of fits exactly like edges the image border cuts: a row of
// desks seen along the row otherwise reads as a row of short desks.
#pragma once

#include <vector>

#include "objects/conic_projection.hpp"
#include "vireloc/detection.hpp"

namespace vireloc::internal {

// Slack of "nearer", "holds the edge" and "spans": a few times a detector's box noise.
constexpr double kOcclusionMarginPx = 4.0;

// For each box, the edges no nearer box of the frame explains (true = the object's own).
std::vector<EdgeMask> UnoccludedEdges(const std::vector<BoxPx>& boxes,
                                      double margin_px = kOcclusionMarginPx);
// The same for one frame's detections.
std::vector<EdgeMask> UnoccludedEdges(const std::vector<Detection>& detections,
                                      double margin_px = kOcclusionMarginPx);

}  // namespace vireloc::internal
