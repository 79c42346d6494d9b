#include "mapping/earlier_objects.hpp"

#include <algorithm>
#include <cmath>

#include "objects/undistortion.hpp"
#include "vireloc/ellipsoid.hpp"

namespace vireloc::internal {
namespace {

// The robot's own footprint around the camera holds no wall between it and anything.
constexpr double kCameraClearanceM = 0.3;

bool Overlap(const MapObject& a, const MapObject& b) {
  return a.label == b.label &&
         (a.ellipsoid.Contains(b.ellipsoid.center_W) || b.ellipsoid.Contains(a.ellipsoid.center_W));
}

bool InsideImage(const BoxPx& box, const CameraIntrinsics& intrinsics, double margin_px) {
  return box.x_min_px >= margin_px - 0.5 && box.y_min_px >= margin_px - 0.5 &&
         box.x_max_px <= intrinsics.width_px - 0.5 - margin_px &&
         box.y_max_px <= intrinsics.height_px - 0.5 - margin_px;
}

}  // namespace

EarlierObjects::EarlierObjects(ObjectMap objects, const ObjectUpdateOptions& options,
                               double min_confidence, double border_margin_px)
    : objects_(std::move(objects)),
      options_(options),
      min_confidence_(min_confidence),
      border_margin_px_(border_margin_px),
      expected_(objects_.size(), 0),
      seen_(objects_.size(), 0) {}

bool EarlierObjects::InLineOfSight(const MapObject& object, const Pose& X_WC) const {
  if (!grid_) return true;
  const Eigen::Vector2d from = X_WC.translation().head<2>();
  const Eigen::Vector2d to = object.ellipsoid.center_W.head<2>();
  const double length = (to - from).norm();
  // The object's own cells (a chair is an obstacle in the LiDAR's grid) are no wall.
  const double own_m = object.ellipsoid.semi_axes_m.maxCoeff() + 2 * grid_->resolution_m();
  const double step = 0.5 * grid_->resolution_m();
  for (double t = kCameraClearanceM; t < length - own_m; t += step) {
    const auto cell = grid_->WorldToCell(from + (to - from) * (t / length));
    if (cell && grid_->State(*cell) == CellState::kOccupied) return false;
  }
  return true;
}

bool EarlierObjects::Expected(const MapObject& object, const CameraInfo& camera, const Pose& X_WC,
                              BoxPx* projected) const {
  if ((object.ellipsoid.center_W - X_WC.translation()).norm() > options_.max_range_m) return false;
  auto image = ProjectEllipsoid(object.ellipsoid, camera.intrinsics, X_WC);
  if (!image.ok()) return false;  // behind the camera, or the camera inside it
  const BoxPx& box = image->box;
  if (!InsideImage(box, camera.intrinsics, border_margin_px_)) return false;
  if (box.width_px() < options_.min_box_px || box.height_px() < options_.min_box_px) return false;
  if (!InLineOfSight(object, X_WC)) return false;
  *projected = box;
  return true;
}

void EarlierObjects::Observe(const CameraInfo& camera, const Pose& X_WB,
                             const std::vector<Detection>& detections) {
  if (!options_.enabled || objects_.empty()) return;
  std::vector<Detection> undistorted;
  for (const Detection& d : detections) {
    if (d.confidence >= min_confidence_ && d.box.valid()) undistorted.push_back(d);
  }
  UndistortDetections(camera.intrinsics, border_margin_px_, &undistorted, nullptr);
  const Pose X_WC = X_WB * camera.X_BC;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const MapObject& object = objects_.objects()[i];
    BoxPx projected;
    if (!Expected(object, camera, X_WC, &projected)) continue;
    ++expected_[i];
    const bool seen = std::any_of(undistorted.begin(), undistorted.end(), [&](const Detection& d) {
      return d.label == object.label && IoU(d.box, projected) >= options_.min_seen_iou;
    });
    if (seen) ++seen_[i];
  }
}

ObjectMap EarlierObjects::Merge(const ObjectMap& added,
                                std::vector<EarlierObjectUpdate>* updates) const {
  ObjectMap merged;
  std::vector<bool> taken(added.size(), false);
  int next_id = 0;
  for (const MapObject& object : objects_.objects()) next_id = std::max(next_id, object.id + 1);
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    MapObject object = objects_.objects()[i];
    EarlierObjectUpdate update{
        object.id, object.label, expected_[i], seen_[i], EarlierObjectUpdate::Outcome::kKept, 0.0};
    // The best-observed untaken object of this session standing where this one does.
    int match = -1;
    for (std::size_t j = 0; j < added.size(); ++j) {
      const MapObject& candidate = added.objects()[j];
      if (taken[j] || !Overlap(object, candidate)) continue;
      if (match < 0 || candidate.observation_count > added.objects()[match].observation_count)
        match = static_cast<int>(j);
    }
    if (match >= 0) {
      taken[match] = true;
      const MapObject& now = added.objects()[match];
      if (options_.enabled) {
        update.outcome = EarlierObjectUpdate::Outcome::kReestimated;
        update.moved_m = (now.ellipsoid.center_W - object.ellipsoid.center_W).norm();
        object.ellipsoid = now.ellipsoid;
        object.observation_count += now.observation_count;
      }
    } else if (options_.enabled && expected_[i] >= options_.min_expected_views &&
               seen_[i] <= options_.max_seen_share * expected_[i]) {
      update.outcome = EarlierObjectUpdate::Outcome::kRetired;
    }
    if (updates) updates->push_back(update);
    if (update.outcome != EarlierObjectUpdate::Outcome::kRetired) merged.Add(object);
  }
  for (std::size_t j = 0; j < added.size(); ++j) {
    if (taken[j]) continue;
    MapObject object = added.objects()[j];
    object.id = next_id + object.id;  // the tracker's ids are unique and >= 0
    merged.Add(object);
  }
  return merged;
}

}  // namespace vireloc::internal
