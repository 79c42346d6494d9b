#include "objects/object_association.hpp"

#include <algorithm>
#include <cassert>

#include "objects/hungarian.hpp"

namespace vireloc::internal {

std::vector<int> AssociateDetections(const std::vector<Detection>& detections,
                                     const std::vector<AssociationCandidate>& candidates,
                                     double min_last_box_iou, double min_projected_iou,
                                     const std::vector<std::vector<bool>>& compatible) {
  assert(compatible.empty() || compatible.size() == detections.size());
  constexpr double kForbidden = 1e9;
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(
      static_cast<Eigen::Index>(detections.size()), static_cast<Eigen::Index>(candidates.size()),
      kForbidden);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      const AssociationCandidate& c = candidates[j];
      if (c.label != detections[i].label) continue;
      if (!compatible.empty() && !compatible[i].at(j)) continue;
      const double projected = c.projected_box ? IoU(*c.projected_box, detections[i].box) : 0.0;
      const bool agrees_with_3d = projected >= min_projected_iou;
      if (c.has_3d_estimate && !agrees_with_3d) continue;
      double iou = agrees_with_3d ? projected : 0.0;
      if (c.last_box) {
        const double last = IoU(*c.last_box, detections[i].box);
        if (last >= min_last_box_iou) iou = std::max(iou, last);
      }
      if (iou > 0.0) cost(i, j) = 1.0 - iou;
    }
  }
  return SolveAssignment(cost, kForbidden);
}

}  // namespace vireloc::internal
