#include "relocalization/visual_pose_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/pixel_undistortion.hpp"
#include "points/hamming.hpp"
#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

// ORB describes a patch: from farther than twice (or nearer than half) the keyframe's
// distance, or more than 60 deg around it, the same point has another descriptor and
// its absence says nothing.
constexpr double kMaxScaleChange = 2.0;
constexpr double kMaxViewingAngleDeg = 60.0;
// A projected point's uncertainty counts at two standard deviations, up to this.
constexpr double kMaxSearchRadiusPx = 40.0;
constexpr double kMinDepthM = 0.1;

struct NearbyKeyframe {
  std::uint32_t id = 0;
  Pose X_WK = Pose::Identity();
  double distance_m = 0;
};

// The keyframes of the view's camera whose camera centre lies near the candidate's and
// whose optical axis points the same way, nearest first.
std::vector<NearbyKeyframe> NearbyKeyframes(const VisualMap& map, int camera_id, const Pose& X_WC,
                                            const VisualCheckOptions& options) {
  const double min_axis_cos = std::cos(DegToRad(options.max_axis_angle_deg));
  std::vector<NearbyKeyframe> nearby;
  for (std::uint32_t id = 0; id < map.keyframe_count(); ++id) {
    const auto info = map.keyframe(id);
    if (!info.ok() || info->camera_id != camera_id) continue;
    const Pose X_WK = info->X_WB * info->X_BC;
    const double distance_m = (X_WK.translation() - X_WC.translation()).norm();
    if (distance_m > options.max_keyframe_distance_m) continue;
    if (X_WK.linear().col(2).dot(X_WC.linear().col(2)) < min_axis_cos) continue;
    nearby.push_back({id, X_WK, distance_m});
  }
  std::sort(nearby.begin(), nearby.end(),
            [](const auto& a, const auto& b) { return a.distance_m < b.distance_m; });
  if (static_cast<int>(nearby.size()) > options.max_keyframes) nearby.resize(options.max_keyframes);
  return nearby;
}

// Where the image's borders lie in normalized coordinates (exact for a pinhole; for a
// distorted lens the box of the undistorted border samples).
struct NormalizedBounds {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d max = Eigen::Vector2d::Constant(std::numeric_limits<double>::lowest());
  bool Contains(const Eigen::Vector2d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

NormalizedBounds ImageBounds(const CameraIntrinsics& k) {
  std::vector<Eigen::Vector2d> border;
  constexpr int kSteps = 8;
  for (int i = 0; i <= kSteps; ++i) {
    const double u = k.width_px * i / static_cast<double>(kSteps);
    const double v = k.height_px * i / static_cast<double>(kSteps);
    border.insert(border.end(),
                  {{u, 0.0}, {u, double(k.height_px)}, {0.0, v}, {double(k.width_px), v}});
  }
  // The box inside the border: its inner extent on every side.
  NormalizedBounds bounds;
  const std::vector<Eigen::Vector2d> rays = UndistortToNormalized(border, k);
  double left = std::numeric_limits<double>::lowest(), right = std::numeric_limits<double>::max();
  double top = left, bottom = right;
  for (std::size_t i = 0; i < rays.size(); i += 4) {
    top = std::max(top, rays[i].y());
    bottom = std::min(bottom, rays[i + 1].y());
    left = std::max(left, rays[i + 2].x());
    right = std::min(right, rays[i + 3].x());
  }
  bounds.min = {left, top};
  bounds.max = {right, bottom};
  return bounds;
}

struct KeyframeEvidence {
  int predicted = 0;
  int matched = 0;
};

class ProjectionMatcher {
 public:
  ProjectionMatcher(const CameraImage& view, const OrbFeatures& query, const Pose& X_WB,
                    const VisualCheckOptions& options)
      : query_(query),
        options_(options),
        X_WC_(X_WB * view.camera.X_BC),
        X_CW_(X_WC_.inverse()),
        focal_px_(FocalPx(view.camera.intrinsics)),
        bounds_(ImageBounds(view.camera.intrinsics)),
        rays_(UndistortToNormalized(query.keypoints, view.camera.intrinsics)) {}

  const Pose& X_WC() const { return X_WC_; }

  KeyframeEvidence Evidence(const NearbyKeyframe& keyframe, const PointLandmarks& landmarks,
                            const OrbFeatures& keyframe_features) const {
    KeyframeEvidence evidence;
    std::vector<bool> used(rays_.size(), false);
    for (const KeyframePoint& point : landmarks.Of(keyframe.id)) {
      if (point.feature >= keyframe_features.descriptors.size()) continue;
      const Eigen::Vector3d p_W = point.p_W.cast<double>();
      double radius_px = 0;
      Eigen::Vector2d projected;
      if (!Visible(p_W, point.sigma_m, keyframe.X_WK.translation(), &projected, &radius_px))
        continue;
      ++evidence.predicted;
      const int found = BestFeatureNear(projected, radius_px / focal_px_,
                                        keyframe_features.descriptors[point.feature]);
      if (found >= 0 && !used[found]) {
        used[found] = true;
        ++evidence.matched;
      }
    }
    return evidence;
  }

 private:
  // In front, inside the image, seen at a scale and an angle ORB describes alike; the
  // search radius grows with the point's uncertainty as seen from here.
  bool Visible(const Eigen::Vector3d& p_W, double sigma_m, const Eigen::Vector3d& keyframe_centre,
               Eigen::Vector2d* projected, double* radius_px) const {
    const Eigen::Vector3d p_C = X_CW_ * p_W;
    if (p_C.z() < kMinDepthM) return false;
    *projected = p_C.head<2>() / p_C.z();
    if (!bounds_.Contains(*projected)) return false;
    const Eigen::Vector3d to_here = p_W - X_WC_.translation();
    const Eigen::Vector3d to_keyframe = p_W - keyframe_centre;
    const double scale = to_here.norm() / std::max(to_keyframe.norm(), 1e-6);
    if (scale > kMaxScaleChange || scale < 1.0 / kMaxScaleChange) return false;
    const double cos_angle = to_here.normalized().dot(to_keyframe.normalized());
    if (cos_angle < std::cos(DegToRad(kMaxViewingAngleDeg))) return false;
    const double sin_angle = std::sqrt(std::max(0.0, 1.0 - cos_angle * cos_angle));
    const double blur_px = 2.0 * sigma_m * sin_angle / p_C.z() * focal_px_;
    *radius_px = std::min(kMaxSearchRadiusPx, options_.search_radius_px + blur_px);
    return true;
  }

  // The query feature nearest in descriptor among those within the radius (normalized
  // units), if it is close enough; -1 if none.
  VIRELOC_POPCNT_CLONES
  int BestFeatureNear(const Eigen::Vector2d& projected, double radius,
                      const OrbDescriptor& descriptor) const {
    int best = -1, best_distance = 257;
    const double radius_sq = radius * radius;
    for (std::size_t i = 0; i < rays_.size(); ++i) {
      if ((rays_[i] - projected).squaredNorm() > radius_sq) continue;
      const int distance = HammingDistance(descriptor, query_.descriptors[i]);
      if (distance < best_distance) {
        best_distance = distance;
        best = static_cast<int>(i);
      }
    }
    return best_distance <= options_.max_hamming_distance ? best : -1;
  }

  const OrbFeatures& query_;
  const VisualCheckOptions& options_;
  Pose X_WC_, X_CW_;
  double focal_px_;
  NormalizedBounds bounds_;
  std::vector<Eigen::Vector2d> rays_;
};

// Whether keyframe evidence `a` should judge the camera rather than `b`: one predicting
// enough points beats one that does not; of two that do, the larger matched share; of
// two that do not, the one predicting more.
bool BetterJudge(const KeyframeEvidence& a, const KeyframeEvidence& b, int min_predicted) {
  const bool a_enough = a.predicted >= min_predicted, b_enough = b.predicted >= min_predicted;
  if (a_enough != b_enough) return a_enough;
  if (a_enough) return a.matched * b.predicted > b.matched * a.predicted;
  return a.predicted > b.predicted;
}

bool Agrees(int matched, int predicted, const VisualCheckOptions& options) {
  return matched >= options.min_matched_fraction * predicted;
}

}  // namespace

CameraCheck CheckCameraPose(const VisualMap& map, const PointLandmarks& landmarks,
                            const CameraImage& view, const OrbFeatures& query, const Pose& X_WB,
                            const VisualCheckOptions& options) {
  CameraCheck check;
  check.camera_id = view.camera.camera_id;
  const ProjectionMatcher matcher(view, query, X_WB, options);
  std::optional<KeyframeEvidence> best;
  for (const NearbyKeyframe& keyframe :
       NearbyKeyframes(map, view.camera.camera_id, matcher.X_WC(), options)) {
    const auto features = map.keyframe_features(keyframe.id);
    if (!features.ok()) continue;
    const KeyframeEvidence evidence = matcher.Evidence(keyframe, landmarks, *features);
    check.keyframes += evidence.predicted >= options.min_predicted_points;
    if (!best || BetterJudge(evidence, *best, options.min_predicted_points)) {
      best = evidence;
      check.keyframe_id = keyframe.id;
    }
  }
  if (!best) return check;  // no keyframe near: unknown
  check.predicted_points = best->predicted;
  check.matched_points = best->matched;
  check.verdict = best->predicted < options.min_predicted_points ? PoseCheckVerdict::kUnknown
                  : Agrees(best->matched, best->predicted, options)
                      ? PoseCheckVerdict::kConsistent
                      : PoseCheckVerdict::kInconsistent;
  return check;
}

PooledEvidence Pool(const std::vector<CameraCheck>& cameras) {
  PooledEvidence pooled;
  for (const CameraCheck& camera : cameras) {
    if (camera.verdict == PoseCheckVerdict::kUnknown) continue;
    pooled.matched += camera.matched_points;
    pooled.predicted += camera.predicted_points;
  }
  return pooled;
}

PoseCheckVerdict CombineCameraChecks(const std::vector<CameraCheck>& cameras,
                                     const VisualCheckOptions& options) {
  const PooledEvidence pooled = Pool(cameras);
  if (pooled.predicted == 0) return PoseCheckVerdict::kUnknown;
  return Agrees(pooled.matched, pooled.predicted, options) ? PoseCheckVerdict::kConsistent
                                                           : PoseCheckVerdict::kInconsistent;
}

}  // namespace vireloc::internal
