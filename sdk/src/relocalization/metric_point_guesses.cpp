#include "relocalization/metric_point_guesses.hpp"

#include <map>

#include "common/pixel_undistortion.hpp"

namespace vireloc::internal {
namespace {

// Keyframes of one camera this close to the matched one show the same place.
constexpr double kLocalMapRadiusM = 3.0;

}  // namespace

struct MetricPointSolver::Query {
  const CameraImage* view = nullptr;
  std::vector<Eigen::Vector2d> rays;  // every query feature, normalized
};

MetricPointSolver::MetricPointSolver(const VisualMap& map, const PointLandmarks& landmarks,
                                     const MetricPointOptions& options)
    : map_(map), landmarks_(landmarks), options_(options) {
  pnp_.min_inliers = resection_.min_inliers = options.min_inliers;
  pnp_.max_reprojection_px = options.max_reprojection_px;
  pnp_.max_tilt_deg = options.max_tilt_deg;
  pnp_.max_height_offset_m = options.max_height_offset_m;
}

bool MetricPointSolver::SolvePnp(const Query& query, const std::vector<PointGuess>& found,
                                 std::size_t anchor, PoseGuess* guess) const {
  // The map points of every matched keyframe near the anchor (a local map, as ORB-SLAM
  // relocalizes against): neighbours triangulated other features of the same place. A
  // query feature matched in several keyframes keeps its best-known point.
  const auto anchor_info = map_.keyframe(found[anchor].keyframe_id);
  if (!anchor_info.ok()) return false;
  const Eigen::Vector3d anchor_centre = (anchor_info->X_WB * anchor_info->X_BC).translation();
  std::map<std::uint32_t, PointCorrespondence> best;  // by query feature
  for (const PointGuess& other : found) {
    const auto info = map_.keyframe(other.keyframe_id);
    if (!info.ok() || info->camera_id != anchor_info->camera_id) continue;
    const Eigen::Vector3d centre = (info->X_WB * info->X_BC).translation();
    if ((centre - anchor_centre).norm() > kLocalMapRadiusM) continue;
    for (const PointMatch& m : other.feature_matches) {
      const KeyframePoint* p = landmarks_.Find(other.keyframe_id, m.keyframe_feature);
      if (!p) continue;
      const auto kept = best.find(m.query_feature);
      if (kept != best.end() && kept->second.sigma_m <= p->sigma_m) continue;
      best[m.query_feature] = {query.rays[m.query_feature], p->p_W.cast<double>(), p->sigma_m,
                               centre};
    }
  }
  std::vector<PointCorrespondence> correspondences;
  for (const auto& [query_feature, c] : best) correspondences.push_back(c);
  if (static_cast<int>(correspondences.size()) < options_.min_inliers) return false;
  std::string why;
  const CameraInfo& camera = query.view->camera;
  const auto pose = SolveMetricPose(correspondences, camera.X_BC, FocalPx(camera.intrinsics),
                                    found[anchor].X_WB, pnp_, &why);
  if (!pose) return false;
  guess->X_WB = pose->X_WB;
  guess->inliers = pose->inliers;
  guess->covariance = pose->covariance;
  return true;
}

std::vector<std::optional<KeyframeBearing>> MetricPointSolver::Bearings(
    const Query& query, const std::vector<PointGuess>& found) const {
  std::vector<std::optional<KeyframeBearing>> bearings(found.size());
  const double focal_px = FocalPx(query.view->camera.intrinsics);
  // Rays meet only with a neighbour's: a keyframe alone in its place gets none (the
  // essential matrix costs ~1-15 ms a keyframe, most where the place is wrong).
  std::vector<Pose> X_WK(found.size());
  std::vector<int> camera(found.size(), -1);
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (const auto info = map_.keyframe(found[i].keyframe_id); info.ok()) {
      X_WK[i] = info->X_WB * info->X_BC;
      camera[i] = info->camera_id;
    }
  }
  auto has_neighbour = [&](std::size_t i) {
    for (std::size_t j = 0; j < found.size(); ++j) {
      if (j != i && camera[j] == camera[i] &&
          (X_WK[j].translation() - X_WK[i].translation()).norm() <= kLocalMapRadiusM)
        return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < found.size(); ++i) {
    const CameraIntrinsics* intrinsics = camera[i] >= 0 ? landmarks_.Camera(camera[i]) : nullptr;
    if (!intrinsics || !has_neighbour(i)) continue;  // no intrinsics in the map, or alone
    const auto features = map_.keyframe_features(found[i].keyframe_id);
    if (!features.ok()) continue;
    std::vector<Eigen::Vector2d> keyframe_pixels, query_rays;
    for (const PointMatch& m : found[i].feature_matches) {
      const Keypoint& k = features->keypoints[m.keyframe_feature];
      keyframe_pixels.emplace_back(k.x_px, k.y_px);
      query_rays.push_back(query.rays[m.query_feature]);
    }
    std::string why;
    bearings[i] = EstimateBearing(UndistortToNormalized(keyframe_pixels, *intrinsics), query_rays,
                                  X_WK[i], focal_px, resection_, &why);
  }
  return bearings;
}

void MetricPointSolver::Solve(const CameraImage& view, const OrbFeatures& features,
                              const std::vector<PointGuess>& found,
                              std::vector<PoseGuess>* guesses) const {
  if (found.empty()) return;
  Query query{&view, UndistortToNormalized(features.keypoints, view.camera.intrinsics)};
  const Pose C_B = view.camera.X_BC.inverse();
  std::vector<std::optional<KeyframeBearing>> bearings;  // computed when first needed
  std::vector<KeyframeBearing> valid;
  std::vector<int> valid_index(found.size(), -1);
  for (std::size_t i = 0; i < found.size(); ++i) {
    PoseGuess& guess = (*guesses)[i];
    PoseGuess solved = guess;
    // SolveMetricPose has checked its pose is a ground robot's.
    bool ok = SolvePnp(query, found, i, &solved);
    if (!ok && options_.resection) {
      if (bearings.empty()) {
        bearings = Bearings(query, found);
        for (std::size_t j = 0; j < bearings.size(); ++j) {
          if (!bearings[j]) continue;
          valid_index[j] = static_cast<int>(valid.size());
          valid.push_back(*bearings[j]);
        }
      }
      if (valid_index[i] < 0) continue;
      std::string why;
      const auto resection =
          Resect(valid, static_cast<std::size_t>(valid_index[i]), resection_, &why);
      if (!resection) continue;
      solved.X_WB = resection->X_WQ * C_B;
      solved.inliers = resection->inliers;
      ok = NotAGroundRobotPose(solved.X_WB, found[i].X_WB, options_.max_tilt_deg,
                               options_.max_height_offset_m)
               .empty();
    }
    if (!ok) continue;
    solved.metric = true;
    solved.score = solved.inliers;
    solved.heading_known = true;
    guess = solved;
  }
}

}  // namespace vireloc::internal
