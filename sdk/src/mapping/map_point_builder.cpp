#include "mapping/map_point_builder.hpp"

#include <algorithm>
#include <cmath>

#include "common/camera_checks.hpp"
#include "common/pixel_undistortion.hpp"
#include "vireloc/units.hpp"

namespace vireloc::internal {

Result<MapPointBuilder> MapPointBuilder::Open(const VisualMap& map,
                                              const MapPointOptions& options) {
  MapPointBuilder builder;
  builder.options_ = options;
  auto loaded = LoadPointLandmarks(map);
  if (!loaded.ok()) return loaded.status();
  builder.landmarks_ = std::move(*loaded);
  for (std::uint32_t id = 0; id < map.keyframe_count(); ++id) {
    const auto info = map.keyframe(id);
    if (!info.ok()) return info.status();
    builder.keyframes_by_camera_[info->camera_id].push_back({id, info->X_WB * info->X_BC});
  }
  return builder;
}

std::vector<std::uint32_t> MapPointBuilder::Partners(const Pose& X_WC, int camera_id) const {
  std::vector<std::uint32_t> partners;
  const auto found = keyframes_by_camera_.find(camera_id);
  if (found == keyframes_by_camera_.end()) return partners;
  const std::vector<KeyframeCamera>& earlier = found->second;
  const double max_angle_rad = DegToRad(options_.max_view_angle_deg);
  int looked = 0;
  double next_baseline = options_.min_baseline_m;
  for (auto it = earlier.rbegin(); it != earlier.rend() && looked < options_.look_back; ++it) {
    ++looked;
    const double baseline = (it->X_WC.translation() - X_WC.translation()).norm();
    const double axes =
        std::acos(std::clamp(it->X_WC.linear().col(2).dot(X_WC.linear().col(2)), -1.0, 1.0));
    if (baseline < next_baseline || baseline > options_.max_baseline_m || axes > max_angle_rad) {
      continue;
    }
    partners.push_back(it->id);
    next_baseline = 2 * baseline;
    if (static_cast<int>(partners.size()) >= options_.partners) break;
  }
  return partners;
}

Result<PosedFeatures> MapPointBuilder::Posed(const VisualMap& map, std::uint32_t id,
                                             const Pose& X_WC, const CameraIntrinsics& intrinsics,
                                             OrbFeatures* storage) const {
  auto features = map.keyframe_features(id);
  if (!features.ok()) return features.status();
  *storage = std::move(*features);
  PosedFeatures posed;
  posed.features = storage;
  posed.normalized = UndistortToNormalized(storage->keypoints, intrinsics);
  posed.X_WC = X_WC;
  posed.focal_px = FocalPx(intrinsics);
  posed.scale_factor = map.options().orb.scale_factor;
  return posed;
}

Status MapPointBuilder::AddKeyframe(const VisualMap& map, std::uint32_t id,
                                    const CameraInfo& camera) {
  const auto info = map.keyframe(id);
  if (!info.ok()) return info.status();
  const Pose X_WC = info->X_WB * info->X_BC;
  const std::vector<std::uint32_t> partners = Partners(X_WC, camera.camera_id);
  keyframes_by_camera_[camera.camera_id].push_back({id, X_WC});
  // A camera handed over without intrinsics maps keyframes but no points.
  if (!options_.enabled || !HasPinhole(camera.intrinsics)) return Status::Ok();
  landmarks_.SetCamera(camera.camera_id, camera.intrinsics);
  if (partners.empty()) return Status::Ok();
  OrbFeatures new_storage;
  auto fresh = Posed(map, id, X_WC, camera.intrinsics, &new_storage);
  if (!fresh.ok()) return fresh.status();
  // A camera id keeps its intrinsics across sessions (the robot's calibration).
  std::vector<OrbFeatures> partner_storage(partners.size());
  std::vector<PosedFeatures> posed;
  for (std::size_t p = 0; p < partners.size(); ++p) {
    const auto partner_info = map.keyframe(partners[p]);
    if (!partner_info.ok()) return partner_info.status();
    auto old = Posed(map, partners[p], partner_info->X_WB * partner_info->X_BC, camera.intrinsics,
                     &partner_storage[p]);
    if (!old.ok()) return old.status();
    posed.push_back(std::move(*old));
  }
  for (const TriangulatedTrack& track : TriangulateTracks(*fresh, posed, triangulation_)) {
    landmarks_.Add(id, track.feature, track.p_W, track.sigma_m);
    for (const auto& [p, feature] : track.partner_features)
      landmarks_.Add(partners[p], feature, track.p_W, track.sigma_m);
  }
  return Status::Ok();
}

Status MapPointBuilder::Store(VisualMap& map) const {
  return map.SetSection(kPointLandmarksSectionTag, landmarks_.Serialize());
}

}  // namespace vireloc::internal
