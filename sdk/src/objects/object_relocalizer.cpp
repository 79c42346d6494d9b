// ObjectRelocalizer: label matching -> candidate triples -> P3P (OpenCV, up to four
// solutions) -> behind-camera and own-triple IoU checks -> IoU score over all
// detections -> de-duplication -> box-bound refinement of the best -> ranking.
#include "vireloc/object_relocalizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "objects/camera_pose_refiner.hpp"
#include "objects/conic_projection.hpp"
#include "objects/occluded_edges.hpp"
#include "objects/p3p.hpp"
#include "objects/planar_pair_pose.hpp"
#include "objects/triple_candidates.hpp"
#include "objects/undistortion.hpp"

namespace vireloc {
namespace {

Status RangeError(const std::string& field, double value, const std::string& rule) {
  std::ostringstream m;
  m << "ObjectRelocalizerOptions." << field << " = " << value << ": " << rule;
  return Status::Error(m.str());
}

// Projected, image-clipped boxes of map objects for one camera pose, computed on
// first use: a hypothesis usually needs only the objects of a few labels. Uses the
// precomputed dual quadrics; a camera inside an ellipsoid needs no own test, since the
// principal plane then cuts it (C*(2,2) >= 0).
class ProjectionCache {
 public:
  ProjectionCache(const std::vector<Eigen::Matrix4d>& quadrics_W,
                  const std::vector<Eigen::Vector4d>& centers_W, const CameraIntrinsics& k,
                  const Pose& X_WC)
      : quadrics_W_(quadrics_W), centers_W_(centers_W), k_(k),
        boxes_(quadrics_W.size()), done_(quadrics_W.size(), false) {
    const Pose X_CW = X_WC.inverse();
    P_ = internal::ProjectionMatrix(k.fx_px, k.fy_px, k.cx_px, k.cy_px, X_CW.linear(),
                                    X_CW.translation());
  }

  const std::optional<BoxPx>& Box(int object_index) {
    if (!done_[object_index]) {
      done_[object_index] = true;
      if (P_.row(2).dot(centers_W_[object_index]) > 0.0) {  // centre in front
        const Eigen::Matrix3d C = P_ * quadrics_W_[object_index] * P_.transpose();
        double b[4];
        if (internal::BoxOfDualConic<double>(C, b)) {
          const BoxPx clipped = ClipToImage(BoxPx{b[0], b[1], b[2], b[3]}, k_.width_px, k_.height_px);
          if (clipped.valid()) boxes_[object_index] = clipped;
        }
      }
    }
    return boxes_[object_index];
  }

 private:
  const std::vector<Eigen::Matrix4d>& quadrics_W_;
  const std::vector<Eigen::Vector4d>& centers_W_;
  const CameraIntrinsics& k_;
  Eigen::Matrix<double, 3, 4> P_;
  std::vector<std::optional<BoxPx>> boxes_;
  std::vector<bool> done_;
};

// Cheap early reject of a minimal solve (a triple's P3P, a pair's planar pose): its
// own N objects must explain their own detections.
template <std::size_t N>
bool ExplainsOwn(ProjectionCache& cache, const std::array<int, N>& objects,
                 const std::array<int, N>& detections, const std::vector<Detection>& usable,
                 double inlier_iou) {
  for (std::size_t c = 0; c < N; ++c) {
    const auto& box = cache.Box(objects[c]);
    if (!box || IoU(*box, usable[detections[c]].box) < inlier_iou) return false;
  }
  return true;
}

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
  if (!(o.good_score >= 0 && o.good_score <= 1))
    return RangeError("good_score", o.good_score, "must be in [0, 1]");
  if (!(o.good_inlier_fraction >= 0 && o.good_inlier_fraction <= 1))
    return RangeError("good_inlier_fraction", o.good_inlier_fraction, "must be in [0, 1]");
  if (o.triples_after_good < 0)
    return RangeError("triples_after_good", o.triples_after_good, "must be >= 0");
  if (o.refine_top < 0) return RangeError("refine_top", o.refine_top, "must be >= 0");
  if (o.max_hypotheses < 1) return RangeError("max_hypotheses", o.max_hypotheses, "must be >= 1");
  if (!(o.duplicate_distance_m >= 0))
    return RangeError("duplicate_distance_m", o.duplicate_distance_m, "must be >= 0");
  if (!(o.duplicate_angle_deg >= 0))
    return RangeError("duplicate_angle_deg", o.duplicate_angle_deg, "must be >= 0");
  if (!(o.border_margin_px >= 0))
    return RangeError("border_margin_px", o.border_margin_px, "must be >= 0");
  if (!(o.max_base_height_m >= 0))
    return RangeError("max_base_height_m", o.max_base_height_m, "must be >= 0");
  if (!(o.max_base_tilt_deg >= 0 && o.max_base_tilt_deg <= 90))
    return RangeError("max_base_tilt_deg", o.max_base_tilt_deg, "must be in [0, 90]");
  return Status::Ok();
}

struct ObjectRelocalizer::Impl {
  ObjectMap map;
  ObjectRelocalizerOptions options;
  std::map<std::string, std::vector<int>> objects_by_label;  // indices into map.objects()
  std::vector<Eigen::Matrix4d> quadrics_W;                  // Q* per object
  std::vector<Eigen::Vector4d> centers_W;                   // homogeneous centres

  ProjectionCache Cache(const CameraIntrinsics& k, const Pose& X_WC) const {
    return ProjectionCache(quadrics_W, centers_W, k, X_WC);
  }

  // Confident, a valid box, and a label the map knows.
  bool Usable(const Detection& d) const {
    return d.confidence >= options.min_confidence && d.box.valid() &&
           objects_by_label.count(d.label) > 0;
  }

  // Scores X_WC against all `detections`; fills score, inliers and matches.
  ObjectPoseHypothesis Score(const std::vector<Detection>& detections,
                             const std::vector<int>& original_index, const CameraIntrinsics& k,
                             const Pose& X_WC, ProjectionCache& cache) const;
  void RemoveDuplicates(std::vector<ObjectPoseHypothesis>* hypotheses) const;
  // Refines h on the box bounds of its matched objects; keeps it when not better.
  // `unoccluded`: per detection (all of them), the edges no nearer detection drew.
  void Refine(const std::vector<Detection>& usable, const std::vector<int>& original_index,
              const std::vector<Detection>& detections,
              const std::vector<internal::EdgeMask>& unoccluded, const CameraInfo& camera,
              ObjectPoseHypothesis* h) const;
  // For a planar base: the camera pose with the base set upright on the floor, or
  // nothing when the base is too far off the floor or too tilted. Otherwise X_WC.
  std::optional<Pose> OnFloor(const Pose& X_WC, const Pose& X_BC) const;
  // Planar base: the scored poses of every label-consistent pair of detections and
  // objects (planar_pair_pose.hpp), at most options.max_triples solves.
  std::vector<ObjectPoseHypothesis> PairHypotheses(const std::vector<Detection>& usable,
                                                   const std::vector<int>& original_index,
                                                   const CameraInfo& camera,
                                                   ObjectRelocalization* out) const;
};

std::optional<Pose> ObjectRelocalizer::Impl::OnFloor(const Pose& X_WC, const Pose& X_BC) const {
  if (!options.planar_base) return X_WC;
  const Pose X_WB = X_WC * X_BC.inverse();
  const double tilt_rad = std::acos(std::clamp(X_WB.linear()(2, 2), -1.0, 1.0));
  if (std::abs(X_WB.translation().z()) > options.max_base_height_m ||
      tilt_rad > options.max_base_tilt_deg * M_PI / 180.0) {
    return std::nullopt;
  }
  return PlanarPose(X_WB.translation().x(), X_WB.translation().y(), YawOf(X_WB)) * X_BC;
}

std::vector<ObjectPoseHypothesis> ObjectRelocalizer::Impl::PairHypotheses(
    const std::vector<Detection>& usable, const std::vector<int>& original_index,
    const CameraInfo& camera, ObjectRelocalization* out) const {
  const CameraIntrinsics& k = camera.intrinsics;
  std::vector<ObjectPoseHypothesis> hypotheses;
  const int n = static_cast<int>(usable.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const std::array<int, 2> detection = {i, j};
      std::array<Eigen::Vector2d, 2> pixels;
      for (int c = 0; c < 2; ++c) {
        const BoxPx& b = usable[detection[c]].box;
        pixels[c] = Eigen::Vector2d(b.center_x_px(), b.center_y_px());
      }
      for (int a : objects_by_label.at(usable[i].label)) {
        for (int b : objects_by_label.at(usable[j].label)) {
          if (a == b) continue;
          if (out->pairs_tried >= options.max_triples) return hypotheses;
          ++out->pairs_tried;
          const std::array<int, 2> object = {a, b};
          const std::array<Eigen::Vector3d, 2> centers_W = {map.objects()[a].ellipsoid.center_W,
                                                            map.objects()[b].ellipsoid.center_W};
          for (const Pose& X_WB :
               internal::PlanarPosesFromPair(centers_W, pixels, k, camera.X_BC)) {
            const Pose X_WC = X_WB * camera.X_BC;
            ProjectionCache cache = Cache(k, X_WC);
            if (!ExplainsOwn(cache, object, detection, usable, options.inlier_iou)) continue;
            ++out->poses_scored;
            hypotheses.push_back(Score(usable, original_index, k, X_WC, cache));
          }
        }
      }
    }
  }
  return hypotheses;
}

void ObjectRelocalizer::Impl::Refine(const std::vector<Detection>& usable,
                                     const std::vector<int>& original_index,
                                     const std::vector<Detection>& detections,
                                     const std::vector<internal::EdgeMask>& unoccluded,
                                     const CameraInfo& camera, ObjectPoseHypothesis* h) const {
  const CameraIntrinsics& k = camera.intrinsics;
  std::vector<internal::PoseRefineMatch> matches;
  for (const ObjectMatch& match : h->matches) {
    matches.push_back({&map.Find(match.object_id)->ellipsoid, detections[match.detection_index].box,
                       unoccluded[match.detection_index]});
  }
  internal::PoseRefineOptions refine_options;
  refine_options.border_margin_px = options.border_margin_px;
  Result<Pose> refined = Status::Error("not refined");
  if (options.planar_base) {
    const auto X_WB = internal::RefinePlanarBasePose(h->X_WC * camera.X_BC.inverse(), camera.X_BC,
                                                     k, matches, refine_options);
    if (X_WB.ok()) refined = Pose(*X_WB * camera.X_BC);
  } else {
    refined = internal::RefineCameraPose(h->X_WC, k, matches, refine_options);
  }
  h->refined = true;  // tried: not again
  if (!refined.ok()) return;
  ProjectionCache cache = Cache(k, *refined);
  ObjectPoseHypothesis better = Score(usable, original_index, k, *refined, cache);
  if (better.score <= h->score) {
    better.refined = true;
    *h = std::move(better);
  }
}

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
    const Ellipsoid& e = map.objects()[a].ellipsoid;
    impl->objects_by_label[map.objects()[a].label].push_back(a);
    impl->quadrics_W.push_back(e.DualQuadric_W());
    impl->centers_W.push_back(e.center_W.homogeneous());
  }
  return std::unique_ptr<ObjectRelocalizer>(new ObjectRelocalizer(std::move(impl)));
}

ObjectRelocalizer::ObjectRelocalizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObjectRelocalizer::~ObjectRelocalizer() = default;

int ObjectRelocalizer::CountUsable(const std::vector<Detection>& detections) const {
  return static_cast<int>(std::count_if(detections.begin(), detections.end(),
                                        [this](const Detection& d) { return impl_->Usable(d); }));
}

Result<ObjectRelocalization> ObjectRelocalizer::Relocalize(
    const CameraInfo& camera, const std::vector<Detection>& detected) const {
  const Impl& m = *impl_;
  const CameraIntrinsics& k = camera.intrinsics;
  if (k.width_px <= 0 || k.height_px <= 0 || !(k.fx_px > 0) || !(k.fy_px > 0)) {
    return Status::Error("ObjectRelocalizer: camera " + std::to_string(camera.camera_id) +
                         ": intrinsics need width, height, fx, fy > 0");
  }
  // Boxes in pinhole pixels; the edges the image border cut, judged as detected.
  std::vector<Detection> undistorted;
  std::vector<internal::EdgeMask> border_uncut(detected.size());
  const bool distorted = internal::HasDistortion(k);
  if (distorted) {
    undistorted = detected;
    internal::UndistortDetections(k, m.options.border_margin_px, &undistorted, &border_uncut);
  }
  const std::vector<Detection>& detections = distorted ? undistorted : detected;
  std::vector<Detection> usable;
  std::vector<int> original_index;
  std::map<std::string, int> per_label;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    if (!m.Usable(d)) continue;
    usable.push_back(d);
    original_index.push_back(static_cast<int>(i));
    ++per_label[d.label];
  }
  // Three pairs need three distinct objects: a label contributes at most its count.
  int distinct = 0;
  for (const auto& [label, count] : per_label) {
    distinct += std::min<int>(count, static_cast<int>(m.objects_by_label.at(label).size()));
  }
  if (distinct < (m.options.planar_base ? 2 : 3)) {
    std::ostringstream msg;
    msg << "ObjectRelocalizer: " << usable.size() << " of " << detections.size()
        << " detections are usable (confident, with a map label), pairing with " << distinct
        << " distinct map objects; "
        << (m.options.planar_base ? "a planar base needs 2" : "P3P needs 3");
    return Status::Error(msg.str());
  }

  ObjectRelocalization out;
  out.usable_detections = static_cast<int>(usable.size());
  std::vector<internal::EdgeMask> unoccluded = border_uncut;
  if (m.options.objects_on_floor) {
    const std::vector<internal::EdgeMask> usable_masks = internal::UnoccludedEdges(usable);
    for (std::size_t u = 0; u < usable.size(); ++u) {
      unoccluded[original_index[u]] = Both(usable_masks[u], border_uncut[original_index[u]]);
    }
  }
  internal::TripleOptions triple_options;
  triple_options.max_depth_m = m.options.max_depth_m;
  triple_options.depth_tolerance = m.options.depth_tolerance;
  triple_options.border_margin_px = m.options.border_margin_px;
  triple_options.max_triples = m.options.max_triples;
  int feasible = 0;
  const auto triples = internal::CandidateTriples(usable, m.map, k, triple_options, &feasible);
  out.triples_feasible = feasible;
  const int good_inliers =
      std::max(3, static_cast<int>(std::ceil(m.options.good_inlier_fraction * usable.size())));
  int stop_after = static_cast<int>(triples.size());
  int refined_early = 0;

  std::vector<ObjectPoseHypothesis> hypotheses;
  for (int t_index = 0; t_index < stop_after; ++t_index) {
    const internal::Triple& t = triples[t_index];
    std::array<Eigen::Vector3d, 3> centers_W;
    std::array<Eigen::Vector2d, 3> pixels;
    for (int c = 0; c < 3; ++c) {
      centers_W[c] = m.map.objects()[t.object[c]].ellipsoid.center_W;
      const BoxPx& b = usable[t.detection[c]].box;
      pixels[c] = Eigen::Vector2d(b.center_x_px(), b.center_y_px());
    }
    ++out.triples_tried;
    // SolveP3P already dropped solutions with one of the three objects behind the camera.
    for (const Pose& X_WC_p3p : internal::SolveP3P(centers_W, pixels, k)) {
      const std::optional<Pose> on_floor = m.OnFloor(X_WC_p3p, camera.X_BC);
      if (!on_floor) continue;
      const Pose& X_WC = *on_floor;
      ProjectionCache cache = m.Cache(k, X_WC);
      if (!ExplainsOwn(cache, t.object, t.detection, usable, m.options.inlier_iou)) continue;
      ++out.poses_scored;
      ObjectPoseHypothesis h = m.Score(usable, original_index, k, X_WC, cache);
      // A pose explaining most detections is refined at once: P3P on box centres is
      // biased, so an unrefined right pose may still score poorly.
      if (h.inlier_count >= good_inliers && refined_early < m.options.refine_top) {
        ++refined_early;
        m.Refine(usable, original_index, detections, unoccluded, camera, &h);
      }
      if (h.score <= m.options.good_score && h.inlier_count >= good_inliers &&
          stop_after == static_cast<int>(triples.size())) {
        stop_after = std::min(stop_after, t_index + 1 + m.options.triples_after_good);
      }
      hypotheses.push_back(std::move(h));
    }
  }
  if (m.options.planar_base && hypotheses.empty())
    hypotheses = m.PairHypotheses(usable, original_index, camera, &out);
  m.RemoveDuplicates(&hypotheses);

  // Refine the best few not refined yet, then re-rank.
  int refined = 0;
  for (ObjectPoseHypothesis& h : hypotheses) {
    if (refined >= m.options.refine_top) break;
    if (h.refined) continue;
    m.Refine(usable, original_index, detections, unoccluded, camera, &h);
    ++refined;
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
         << " label-consistent triples passed the depth checks, " << out.pairs_tried
         << " object pairs were solved on the floor, " << out.poses_scored
         << " solutions passed the behind-camera and IoU checks";
    out.note = note.str();
  }
  out.hypotheses = std::move(hypotheses);
  return out;
}

}  // namespace vireloc
