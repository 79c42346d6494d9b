#include "objects/occluded_edges.hpp"

namespace vireloc::internal {
namespace {

bool Within(double v, double lo, double hi, double margin) {
  return v >= lo - margin && v <= hi + margin;
}

// Which of `far`'s edges the nearer box `near` may have drawn.
void MaskEdgesBehind(const BoxPx& near, const BoxPx& far, double m, EdgeMask* mask) {
  const bool spans_height = near.y_min_px <= far.y_min_px + m && near.y_max_px >= far.y_max_px - m;
  const bool spans_width = near.x_min_px <= far.x_min_px + m && near.x_max_px >= far.x_max_px - m;
  if (spans_height) {
    // The near box holds the far one's left edge and ends inside it: the far object
    // may go on behind to the left. Mirrored on the right.
    if (Within(far.x_min_px, near.x_min_px, near.x_max_px, m) && near.x_max_px < far.x_max_px)
      mask->use[0] = false;
    if (Within(far.x_max_px, near.x_min_px, near.x_max_px, m) && near.x_min_px > far.x_min_px)
      mask->use[2] = false;
  }
  if (spans_width) {
    if (Within(far.y_max_px, near.y_min_px, near.y_max_px, m) && near.y_min_px > far.y_min_px)
      mask->use[3] = false;
    if (Within(far.y_min_px, near.y_min_px, near.y_max_px, m) && near.y_max_px < far.y_max_px)
      mask->use[1] = false;
  }
}

}  // namespace

std::vector<EdgeMask> UnoccludedEdges(const std::vector<BoxPx>& boxes, double margin_px) {
  std::vector<EdgeMask> masks(boxes.size());
  for (std::size_t far = 0; far < boxes.size(); ++far) {
    for (std::size_t near = 0; near < boxes.size(); ++near) {
      // Nearer: its floor contact (lower edge) is lower in the image by more than noise.
      if (near == far || !(boxes[near].y_max_px > boxes[far].y_max_px + margin_px)) continue;
      MaskEdgesBehind(boxes[near], boxes[far], margin_px, &masks[far]);
    }
  }
  return masks;
}

std::vector<EdgeMask> UnoccludedEdges(const std::vector<Detection>& detections, double margin_px) {
  std::vector<BoxPx> boxes;
  for (const Detection& d : detections) boxes.push_back(d.box);
  return UnoccludedEdges(boxes, margin_px);
}

}  // namespace vireloc::internal
