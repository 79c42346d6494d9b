#include "points/point_landmarks.hpp"

#include <algorithm>
#include <cmath>

#include "common/binary_io.hpp"
#include "common/camera_checks.hpp"

namespace vireloc::internal {
namespace {

constexpr std::uint32_t kVersion = 1;
// Coordinates beyond this are not a building's (the scene reader's bound too).
constexpr float kMaxCoordinateM = 1e5f;
constexpr std::uint32_t kMaxCameras = 1024;
constexpr std::uint32_t kMaxPointsPerKeyframe = 1u << 20;

bool ValidIntrinsics(const CameraIntrinsics& k) {
  return HasPinhole(k) && k.width_px >= 0 && k.height_px >= 0 &&
         std::all_of(k.distortion.begin(), k.distortion.end(),
                     [](double v) { return std::isfinite(v); });
}

Status ReadCamera(ByteReader* r, int* id, CameraIntrinsics* k) {
  std::int32_t camera_id = 0, width = 0, height = 0;
  std::uint8_t model = 0;
  for (Status s : {r->Get(&camera_id), r->Get(&width), r->Get(&height), r->Get(&k->fx_px),
                   r->Get(&k->fy_px), r->Get(&k->cx_px), r->Get(&k->cy_px), r->Get(&model),
                   r->GetArray(k->distortion.data(), k->distortion.size())}) {
    if (!s.ok()) return s;
  }
  k->width_px = width;
  k->height_px = height;
  if (model > static_cast<std::uint8_t>(DistortionModel::kEquidistant) || !ValidIntrinsics(*k)) {
    return Status::Error(r->what() + ": camera " + std::to_string(camera_id) +
                         ": invalid intrinsics or distortion model");
  }
  k->distortion_model = static_cast<DistortionModel>(model);
  *id = camera_id;
  return Status::Ok();
}

Status ReadKeyframe(ByteReader* r, std::uint32_t keyframe_count,
                    std::map<std::uint32_t, std::vector<KeyframePoint>>* points) {
  std::uint32_t id = 0, count = 0;
  if (Status s = r->Get(&id); !s.ok()) return s;
  if (Status s = r->Get(&count); !s.ok()) return s;
  const std::string where = r->what() + ": keyframe " + std::to_string(id);
  if (id >= keyframe_count || points->count(id)) {
    return Status::Error(where + ": not a keyframe of the map, or listed twice");
  }
  if (count > kMaxPointsPerKeyframe || count * 20ull > r->remaining()) {
    return Status::Error(where + ": point_count " + std::to_string(count) + " out of range");
  }
  std::vector<KeyframePoint>& list = (*points)[id];
  list.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    KeyframePoint& p = list[i];
    for (Status s : {r->Get(&p.feature), r->GetArray(p.p_W.data(), 3), r->Get(&p.sigma_m)}) {
      if (!s.ok()) return s;
    }
    const bool finite = p.p_W.allFinite() && p.p_W.cwiseAbs().maxCoeff() <= kMaxCoordinateM &&
                        std::isfinite(p.sigma_m) && p.sigma_m >= 0;
    const bool ordered = i == 0 || p.feature > list[i - 1].feature;
    if (!finite || !ordered) {
      return Status::Error(where + ": point " + std::to_string(i) +
                           (finite ? ": features out of order" : ": position out of range"));
    }
  }
  return Status::Ok();
}

}  // namespace

void PointLandmarks::SetCamera(int camera_id, const CameraIntrinsics& intrinsics) {
  cameras_[camera_id] = intrinsics;
}

const CameraIntrinsics* PointLandmarks::Camera(int camera_id) const {
  const auto found = cameras_.find(camera_id);
  return found == cameras_.end() ? nullptr : &found->second;
}

void PointLandmarks::Add(std::uint32_t keyframe, std::uint32_t feature, const Eigen::Vector3d& p_W,
                         double sigma_m) {
  std::vector<KeyframePoint>& list = points_[keyframe];
  const auto at =
      std::lower_bound(list.begin(), list.end(), feature,
                       [](const KeyframePoint& p, std::uint32_t f) { return p.feature < f; });
  const KeyframePoint point{feature, p_W.cast<float>(), static_cast<float>(sigma_m)};
  if (at == list.end() || at->feature != feature) {
    list.insert(at, point);
  } else if (sigma_m < at->sigma_m) {
    *at = point;
  }
}

const KeyframePoint* PointLandmarks::Find(std::uint32_t keyframe, std::uint32_t feature) const {
  const std::vector<KeyframePoint>& list = Of(keyframe);
  const auto at =
      std::lower_bound(list.begin(), list.end(), feature,
                       [](const KeyframePoint& p, std::uint32_t f) { return p.feature < f; });
  return at != list.end() && at->feature == feature ? &*at : nullptr;
}

const std::vector<KeyframePoint>& PointLandmarks::Of(std::uint32_t keyframe) const {
  static const std::vector<KeyframePoint> kNone;
  const auto found = points_.find(keyframe);
  return found == points_.end() ? kNone : found->second;
}

std::size_t PointLandmarks::point_count() const {
  std::size_t count = 0;
  for (const auto& [keyframe, list] : points_) count += list.size();
  return count;
}

std::vector<std::uint8_t> PointLandmarks::Serialize() const {
  ByteWriter w;
  w.Put(kVersion);
  w.Put(static_cast<std::uint32_t>(cameras_.size()));
  for (const auto& [id, k] : cameras_) {
    w.Put(static_cast<std::int32_t>(id));
    w.Put(static_cast<std::int32_t>(k.width_px));
    w.Put(static_cast<std::int32_t>(k.height_px));
    for (double v : {k.fx_px, k.fy_px, k.cx_px, k.cy_px}) w.Put(v);
    w.Put(static_cast<std::uint8_t>(k.distortion_model));
    w.PutArray(k.distortion.data(), k.distortion.size());
  }
  w.Put(static_cast<std::uint32_t>(points_.size()));
  for (const auto& [keyframe, list] : points_) {
    w.Put(keyframe);
    w.Put(static_cast<std::uint32_t>(list.size()));
    for (const KeyframePoint& p : list) {
      w.Put(p.feature);
      w.PutArray(p.p_W.data(), 3);
      w.Put(p.sigma_m);
    }
  }
  return std::move(w.bytes());
}

Result<PointLandmarks> PointLandmarks::Deserialize(const std::uint8_t* data, std::size_t size,
                                                   std::uint32_t keyframe_count,
                                                   const std::string& what) {
  ByteReader r(data, size, what);
  std::uint32_t version = 0, cameras = 0, keyframes = 0;
  if (Status s = r.Get(&version); !s.ok()) return s;
  if (version != kVersion) {
    return Status::Error(what + ": version " + std::to_string(version) +
                         " is not supported (this build reads version 1)");
  }
  if (Status s = r.Get(&cameras); !s.ok()) return s;
  if (cameras > kMaxCameras) return Status::Error(what + ": camera_count out of range");
  PointLandmarks out;
  for (std::uint32_t i = 0; i < cameras; ++i) {
    int id = 0;
    CameraIntrinsics k;
    if (Status s = ReadCamera(&r, &id, &k); !s.ok()) return s;
    out.cameras_[id] = k;
  }
  if (Status s = r.Get(&keyframes); !s.ok()) return s;
  if (keyframes > keyframe_count) {
    return Status::Error(what + ": " + std::to_string(keyframes) +
                         " keyframes listed, the map has " + std::to_string(keyframe_count));
  }
  for (std::uint32_t i = 0; i < keyframes; ++i) {
    if (Status s = ReadKeyframe(&r, keyframe_count, &out.points_); !s.ok()) return s;
  }
  if (r.remaining() != 0) {
    return Status::Error(what + ": " + std::to_string(r.remaining()) + " bytes after the end");
  }
  return out;
}

Result<PointLandmarks> LoadPointLandmarks(const VisualMap& map) {
  const auto bytes = map.Section(kPointLandmarksSectionTag);
  if (!bytes) return PointLandmarks{};
  return PointLandmarks::Deserialize(
      bytes->data(), bytes->size(), static_cast<std::uint32_t>(map.keyframe_count()),
      std::string("visual map section ") + kPointLandmarksSectionTag);
}

}  // namespace vireloc::internal
