// ObjectRelocalizer: label matching -> candidate triples -> P3P (OpenCV, up to four
// solutions) -> behind-camera and own-triple IoU checks -> IoU score over all
// detections -> de-duplication -> box-bound refinement of the best -> ranking.
#include "vireloc/object_relocalizer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "objects/camera_pose_refiner.hpp"
#include "objects/triple_candidates.hpp"

namespace vireloc {
namespace {

Status RangeError(const std::string& field, double value, const std::string& rule) {
  std::ostringstream m;
  m << "ObjectRelocalizerOptions." << field << " = " << value << ": " << rule;
  return Status::Error(m.str());
}

// Projected, image-clipped boxes of map objects for one camera pose, computed on
// first use: a hypothesis usually needs only the objects of a few labels.
class ProjectionCache {
 public:
  ProjectionCache(const ObjectMap& map, const CameraIntrinsics& k, const Pose& X_WC)
      : map_(map), k_(k), X_WC_(X_WC), boxes_(map.size()), done_(map.size(), false) {}

  const std::optional<BoxPx>& Box(int object_index) {
    if (!done_[object_index]) {
      done_[object_index] = true;
      const auto p = ProjectEllipsoid(map_.objects()[object_index].ellipsoid, k_, X_WC_);
      if (p.ok()) {
        const BoxPx clipped = ClipToImage(p->box, k_.width_px, k_.height_px);
        if (clipped.valid()) boxes_[object_index] = clipped;
      }
    }
    return boxes_[object_index];
  }

 private:
  const ObjectMap& map_;
  const CameraIntrinsics& k_;
  Pose X_WC_;
  std::vector<std::optional<BoxPx>> boxes_;
  std::vector<bool> done_;
};

}  // namespace

Status Validate(const ObjectRelocalizerOptions& o) {
  if (!(o.min_confidence >= 0 && o.min_confidence <= 1))
    return RangeError("min_confidence", o.min_confidence, "must be in [0, 1]");
  if (!(o.inlier_iou > 0 && o.inlier_iou <= 1))
    return RangeError("inlier_iou", o.inlier_iou, "must be in (0, 1]");
  if (!(o.max_depth_m > 0)) return RangeError("max_depth_m", o.max_depth_m, "must be > 0");
  if (!(o.depth_tolerance >= 0 && o.depth_tolerance < 1))
    return RangeError("depth_tolerance", o.depth_tolerance, "must be in [0, 1)");
  if (o.max_triples < 1) return RangeError("max_triples", o.max_triples, "must be >= 1");
  if (o.refine_top < 0) return RangeError("refine_top", o.refine_top, "must be >= 0");
  if (o.max_hypotheses < 1) return RangeError("max_hypotheses", o.max_hypotheses, "must be >= 1");
  if (!(o.duplicate_distance_m >= 0))
    return RangeError("duplicate_distance_m", o.duplicate_distance_m, "must be >= 0");
  if (!(o.duplicate_angle_deg >= 0))
    return RangeError("duplicate_angle_deg", o.duplicate_angle_deg, "must be >= 0");
  if (!(o.border_margin_px >= 0))
    return RangeError("border_margin_px", o.border_margin_px, "must be >= 0");
  return Status::Ok();
}

struct ObjectRelocalizer::Impl {
  ObjectMap map;
  ObjectRelocalizerOptions options;
  std::map<std::string, std::vector<int>> objects_by_label;  // indices into map.objects()

  // Scores X_WC against all `detections`; fills score, inliers and matches.
  ObjectPoseHypothesis Score(const std::vector<Detection>& detections,
                             const std::vector<int>& original_index, const CameraIntrinsics& k,
                             const Pose& X_WC, ProjectionCache& cache) const;
  void RemoveDuplicates(std::vector<ObjectPoseHypothesis>* hypotheses) const;
};

ObjectPoseHypothesis ObjectRelocalizer::Impl::Score(const std::vector<Detection>& detections,
                                                    const std::vector<int>& original_index,
                                                    const CameraIntrinsics& k, const Pose& X_WC,
                                                    ProjectionCache& cache) const {
  ObjectPoseHypothesis h;
  h.X_WC = X_WC;
  double sum = 0.0;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    double best_iou = 0.0;
    int best_object = -1;
    for (int a : objects_by_label.at(detections[i].label)) {
      const auto& box = cache.Box(a);
      if (!box) continue;
      const double iou = IoU(*box, detections[i].box);
      if (iou > best_iou) {
        best_iou = iou;
        best_object = a;
      }
    }
    sum += 1.0 - best_iou;
    if (best_iou >= options.inlier_iou) {
      ++h.inlier_count;
      h.matches.push_back(ObjectMatch{original_index[i], map.objects()[best_object].id, best_iou});
    }
  }
  h.score = sum / static_cast<double>(detections.size());
  return h;
}

void ObjectRelocalizer::Impl::RemoveDuplicates(std::vector<ObjectPoseHypothesis>* hs) const {
  std::stable_sort(hs->begin(), hs->end(), [](const auto& a, const auto& b) {
    return a.score < b.score;
  });
  const double max_angle_rad = options.duplicate_angle_deg * M_PI / 180.0;
  std::vector<ObjectPoseHypothesis> kept;
  for (auto& h : *hs) {
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const auto& k) {
      return (k.X_WC.translation() - h.X_WC.translation()).norm() <= options.duplicate_distance_m &&
             AngleBetween(k.X_WC, h.X_WC) <= max_angle_rad;
    });
    if (!duplicate) kept.push_back(std::move(h));
  }
  *hs = std::move(kept);
}

Result<std::unique_ptr<ObjectRelocalizer>> ObjectRelocalizer::Create(
    const ObjectMap& map, const ObjectRelocalizerOptions& options) {
  if (Status s = Validate(options); !s) return s;
  auto impl = std::make_unique<Impl>();
  impl->map = map;
  impl->options = options;
  for (int a = 0; a < static_cast<int>(map.size()); ++a) {
    impl->objects_by_label[map.objects()[a].label].push_back(a);
  }
  return std::unique_ptr<ObjectRelocalizer>(new ObjectRelocalizer(std::move(impl)));
}

ObjectRelocalizer::ObjectRelocalizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObjectRelocalizer::~ObjectRelocalizer() = default;

Result<ObjectRelocalization> ObjectRelocalizer::Relocalize(
    const CameraInfo& camera, const std::vector<Detection>& detections) const {
  const Impl& m = *impl_;
  const CameraIntrinsics& k = camera.intrinsics;
  if (k.width_px <= 0 || k.height_px <= 0 || !(k.fx_px > 0) || !(k.fy_px > 0)) {
    return Status::Error("ObjectRelocalizer: camera " + std::to_string(camera.camera_id) +
                         ": intrinsics need width, height, fx, fy > 0");
  }
  // Usable: confident, a valid box, and a label the map knows.
  std::vector<Detection> usable;
  std::vector<int> original_index;
  std::map<std::string, int> per_label;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    if (d.confidence < m.options.min_confidence || !d.box.valid()) continue;
    if (m.objects_by_label.count(d.label) == 0) continue;
    usable.push_back(d);
    original_index.push_back(static_cast<int>(i));
    ++per_label[d.label];
  }
  // Three pairs need three distinct objects: a label contributes at most its count.
  int distinct = 0;
  for (const auto& [label, count] : per_label) {
    distinct += std::min<int>(count, static_cast<int>(m.objects_by_label.at(label).size()));
  }
  if (distinct < 3) {
    std::ostringstream msg;
    msg << "ObjectRelocalizer: " << usable.size() << " of " << detections.size()
        << " detections are usable (confident, with a map label), pairing with " << distinct
        << " distinct map objects; P3P needs 3";
    return Status::Error(msg.str());
  }

  ObjectRelocalization out;
  out.usable_detections = static_cast<int>(usable.size());
  internal::TripleOptions triple_options;
  triple_options.max_depth_m = m.options.max_depth_m;
  triple_options.depth_tolerance = m.options.depth_tolerance;
  triple_options.border_margin_px = m.options.border_margin_px;
  triple_options.max_triples = m.options.max_triples;
  const auto triples = internal::CandidateTriples(usable, m.map, k, triple_options);

  const cv::Matx33d K(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  std::vector<ObjectPoseHypothesis> hypotheses;
  std::vector<cv::Point3d> object_points(3);
  std::vector<cv::Point2d> image_points(3);
  std::vector<cv::Mat> rvecs, tvecs;
  for (const internal::Triple& t : triples) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d& p = m.map.objects()[t.object[c]].ellipsoid.center_W;
      object_points[c] = cv::Point3d(p.x(), p.y(), p.z());
      const BoxPx& b = usable[t.detection[c]].box;
      image_points[c] = cv::Point2d(b.center_x_px(), b.center_y_px());
    }
    rvecs.clear();
    tvecs.clear();
    ++out.triples_tried;
    const int solutions = cv::solveP3P(object_points, image_points, K, cv::noArray(), rvecs,
                                       tvecs, cv::SOLVEPNP_AP3P);
    for (int s = 0; s < solutions; ++s) {
      cv::Matx33d R;
      cv::Rodrigues(rvecs[s], R);
      Pose X_CW = Pose::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) X_CW.linear()(r, c) = R(r, c);
        X_CW.translation()(r) = tvecs[s].at<double>(r);
      }
      if (!X_CW.matrix().allFinite()) continue;
      bool in_front = true;
      for (int c = 0; c < 3; ++c) {
        in_front &= (X_CW * m.map.objects()[t.object[c]].ellipsoid.center_W).z() > 0.0;
      }
      if (!in_front) continue;
      const Pose X_WC = X_CW.inverse();
      ProjectionCache cache(m.map, k, X_WC);
      // Cheap early reject: the triple's own objects must explain their detections.
      bool own_ok = true;
      for (int c = 0; c < 3 && own_ok; ++c) {
        const auto& box = cache.Box(t.object[c]);
        own_ok = box && IoU(*box, usable[t.detection[c]].box) >= m.options.inlier_iou;
      }
      if (!own_ok) continue;
      ++out.poses_scored;
      hypotheses.push_back(m.Score(usable, original_index, k, X_WC, cache));
    }
  }
  m.RemoveDuplicates(&hypotheses);

  // Refine the best few on the box bounds of their matched objects, then re-rank.
  internal::PoseRefineOptions refine_options;
  refine_options.border_margin_px = m.options.border_margin_px;
  const int to_refine = std::min<int>(m.options.refine_top, static_cast<int>(hypotheses.size()));
  for (int r = 0; r < to_refine; ++r) {
    ObjectPoseHypothesis& h = hypotheses[r];
    std::vector<internal::PoseRefineMatch> matches;
    for (const ObjectMatch& match : h.matches) {
      matches.push_back({&m.map.Find(match.object_id)->ellipsoid, detections[match.detection_index].box});
    }
    const auto refined = internal::RefineCameraPose(h.X_WC, k, matches, refine_options);
    if (!refined.ok()) continue;
    ProjectionCache cache(m.map, k, *refined);
    ObjectPoseHypothesis better = m.Score(usable, original_index, k, *refined, cache);
    if (better.score <= h.score) {
      better.refined = true;
      h = std::move(better);
    }
  }
  m.RemoveDuplicates(&hypotheses);
  if (static_cast<int>(hypotheses.size()) > m.options.max_hypotheses) {
    hypotheses.resize(m.options.max_hypotheses);
  }
  const Pose X_CB = camera.X_BC.inverse();
  for (ObjectPoseHypothesis& h : hypotheses) h.X_WB = h.X_WC * X_CB;
  if (hypotheses.empty()) {
    std::ostringstream note;
    note << "no pose explains the detections: " << triples.size()
         << " label-consistent triples passed the depth checks, " << out.poses_scored
         << " P3P solutions passed the behind-camera and IoU checks";
    out.note = note.str();
  }
  out.hypotheses = std::move(hypotheses);
  return out;
}

}  // namespace vireloc
