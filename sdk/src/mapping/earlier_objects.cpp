#include "mapping/earlier_objects.hpp"

#include <algorithm>
#include <cmath>

#include "objects/undistortion.hpp"
#include "vireloc/ellipsoid.hpp"

namespace vireloc::internal {
namespace {

// The robot's own footprint around the camera holds no wall between it and anything.
constexpr double kCameraClearanceM = 0.3;
// Views in which a track's detection fell on an earlier object before it counts as that
// object: one view can be a coincidence of two like objects in line, three are not.
constexpr int kMinVotes = 3;

// One object seen in two sessions: same label, and one centre inside the other's
// ellipsoid or the centres closer than the larger mean semi-axis (fits of a thin desk
// from other views differ by more than its thickness; a chair moved by more than its
// size is another object).
bool SameObject(const MapObject& a, const MapObject& b) {
  if (a.label != b.label) return false;
  if (a.ellipsoid.Contains(b.ellipsoid.center_W) || b.ellipsoid.Contains(a.ellipsoid.center_W))
    return true;
  const double size_m = std::max(a.ellipsoid.semi_axes_m.mean(), b.ellipsoid.semi_axes_m.mean());
  return (a.ellipsoid.center_W - b.ellipsoid.center_W).norm() <= size_m;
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
                             const std::vector<Detection>& detections,
                             const std::vector<int>& track_ids) {
  if (!options_.enabled || objects_.empty()) return;
  std::vector<Detection> undistorted;
  std::vector<int> tracks;  // per undistorted detection
  for (std::size_t d = 0; d < detections.size(); ++d) {
    if (detections[d].confidence < min_confidence_ || !detections[d].box.valid()) continue;
    undistorted.push_back(detections[d]);
    tracks.push_back(d < track_ids.size() ? track_ids[d] : -1);
  }
  UndistortDetections(camera.intrinsics, border_margin_px_, &undistorted, nullptr);
  const Pose X_WC = X_WB * camera.X_BC;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const MapObject& object = objects_.objects()[i];
    BoxPx projected;
    if (!Expected(object, camera, X_WC, &projected)) continue;
    ++expected_[i];
    bool seen = false;
    for (std::size_t d = 0; d < undistorted.size(); ++d) {
      if (undistorted[d].label != object.label ||
          IoU(undistorted[d].box, projected) < options_.min_seen_iou) {
        continue;
      }
      seen = true;
      if (tracks[d] >= 0) ++votes_[tracks[d]][static_cast<int>(i)];
    }
    if (seen) ++seen_[i];
  }
}

int EarlierObjects::VotedFor(const MapObject& added) const {
  const auto track = votes_.find(added.id);  // BuildMap's ids are the track ids
  if (track == votes_.end()) return -1;
  int best = -1, best_votes = 0, second_votes = 0;
  for (const auto& [index, count] : track->second) {
    if (count > best_votes) {
      second_votes = best_votes;
      best = index, best_votes = count;
    } else {
      second_votes = std::max(second_votes, count);
    }
  }
  // Several views agree, and clearly on one earlier object (a track that took the boxes
  // of two like neighbours is none of them).
  return best_votes >= kMinVotes && best_votes >= 2 * second_votes ? best : -1;
}

ObjectMap EarlierObjects::Merge(const ObjectMap& added,
                                std::vector<EarlierObjectUpdate>* updates) const {
  ObjectMap merged;
  std::vector<bool> taken(added.size(), false);
  std::vector<int> voted(added.size());  // per new object: the earlier one by votes, or -1
  for (std::size_t j = 0; j < added.size(); ++j) voted[j] = VotedFor(added.objects()[j]);
  int next_id = 0;
  for (const MapObject& object : objects_.objects()) next_id = std::max(next_id, object.id + 1);
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    MapObject object = objects_.objects()[i];
    EarlierObjectUpdate update{
        object.id, object.label, expected_[i], seen_[i], EarlierObjectUpdate::Outcome::kKept, 0.0};
    // The best-observed untaken object of this session that is this one: by its
    // detections, or standing where this one does.
    int match = -1;
    for (std::size_t j = 0; j < added.size(); ++j) {
      const MapObject& candidate = added.objects()[j];
      const bool same =
          voted[j] >= 0 ? voted[j] == static_cast<int>(i) : SameObject(object, candidate);
      if (taken[j] || !same) continue;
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
  // Against the earlier objects only: this session's own ObjectMapper kept its objects
  // apart.
  const std::vector<MapObject> earlier_kept = merged.objects();
  for (std::size_t j = 0; j < added.size(); ++j) {
    if (taken[j]) continue;
    MapObject object = added.objects()[j];
    // A second fit of an object the map holds (the tracker split it) is not new.
    if (voted[j] >= 0) continue;
    if (std::any_of(earlier_kept.begin(), earlier_kept.end(),
                    [&](const MapObject& m) { return SameObject(m, object); })) {
      continue;
    }
    object.id = next_id + object.id;  // the tracker's ids are unique and >= 0
    merged.Add(object);
  }
  return merged;
}

}  // namespace vireloc::internal
