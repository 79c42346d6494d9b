// ObjectMapper: association per camera, then per object candidate the life cycle
// "track -> sphere -> ellipsoid", refitted every few observations.
#include "vireloc/object_mapper.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "objects/conic_projection.hpp"
#include "objects/ellipsoid_refiner.hpp"
#include "objects/floor_contact.hpp"
#include "objects/object_association.hpp"
#include "objects/object_observation.hpp"
#include "objects/occluded_edges.hpp"
#include "objects/sphere_initializer.hpp"
#include "objects/undistortion.hpp"

namespace vireloc {
namespace {

using internal::EdgeMask;
using internal::ObjectObservation;

struct LastSeen {
  BoxPx box;
  long frame_index = 0;
};

struct Landmark {
  int id = 0;
  std::string label;
  std::vector<ObjectObservation> views;
  std::map<int, LastSeen> last_seen;  // by camera id
  std::set<std::pair<int, long>> frames;  // (camera id, frame index) of every view
  double init_radius_m = 0.0;             // the first sphere's: the refiner's size prior
  bool reconstructed = false;
  Ellipsoid ellipsoid;
  bool cuboid = false;  // the cuboid's silhouette explained its boxes better (the refiner's kAuto)
  // Before it is reconstructed: a sphere from views too close in direction to map
  // it, still good enough to say where the object will be in the next image.
  std::optional<Ellipsoid> provisional;
  // Objects on the floor, by camera id: where its last box with a usable lower edge
  // in that camera says it stands (the near foot depends on the viewpoint).
  std::map<int, internal::FloorContact> last_foot;
  std::size_t views_at_last_fit = 0;
  std::string last_fit_error;
  int merged_into = -1;  // folded into that landmark; kept so ids stay stable
  bool merged() const { return merged_into >= 0; }
};

Status RangeError(const std::string& field, double value, const std::string& rule) {
  std::ostringstream m;
  m << "ObjectMapperOptions." << field << " = " << value << ": " << rule;
  return Status::Error(m.str());
}

Status CheckCamera(const CameraInfo& camera, const Pose& X_WB) {
  const CameraIntrinsics& k = camera.intrinsics;
  if (k.width_px <= 0 || k.height_px <= 0 || !(k.fx_px > 0) || !(k.fy_px > 0) ||
      !std::isfinite(k.cx_px) || !std::isfinite(k.cy_px)) {
    return Status::Error("ObjectMapper::AddFrame: camera " + std::to_string(camera.camera_id) +
                         ": intrinsics need width, height, fx, fy > 0 and finite cx, cy");
  }
  if (!X_WB.matrix().allFinite() || !camera.X_BC.matrix().allFinite()) {
    return Status::Error("ObjectMapper::AddFrame: X_WB or X_BC has non-finite numbers");
  }
  return Status::Ok();
}

bool Usable(const Detection& d, double min_confidence) {
  return d.confidence >= min_confidence && d.box.valid() && std::isfinite(d.box.x_min_px) &&
         std::isfinite(d.box.x_max_px) && std::isfinite(d.box.y_min_px) &&
         std::isfinite(d.box.y_max_px);
}

// At most `max_views` views, evenly spread over the whole history.
std::vector<ObjectObservation> Subsample(const std::vector<ObjectObservation>& views,
                                         int max_views) {
  if (static_cast<int>(views.size()) <= max_views) return views;
  std::vector<ObjectObservation> out;
  out.reserve(max_views);
  for (int i = 0; i < max_views; ++i) {
    out.push_back(views[(i * (views.size() - 1)) / (max_views - 1)]);
  }
  return out;
}

}  // namespace

Status Validate(const ObjectMapperOptions& o) {
  if (!(o.min_confidence >= 0 && o.min_confidence <= 1))
    return RangeError("min_confidence", o.min_confidence, "must be in [0, 1]");
  if (!(o.min_association_iou > 0 && o.min_association_iou <= 1))
    return RangeError("min_association_iou", o.min_association_iou, "must be in (0, 1]");
  if (!(o.min_track_iou > 0 && o.min_track_iou <= 1))
    return RangeError("min_track_iou", o.min_track_iou, "must be in (0, 1]");
  if (o.max_missed_frames < 0)
    return RangeError("max_missed_frames", o.max_missed_frames, "must be >= 0");
  if (o.min_init_observations < 3)
    return RangeError("min_init_observations", o.min_init_observations, "must be >= 3");
  if (!(o.min_view_span_deg >= 0 && o.min_view_span_deg < 180))
    return RangeError("min_view_span_deg", o.min_view_span_deg, "must be in [0, 180)");
  if (!(o.max_init_center_sigma_m >= 0))
    return RangeError("max_init_center_sigma_m", o.max_init_center_sigma_m, "must be >= 0");
  if (!(o.max_init_reprojection_px > 0))
    return RangeError("max_init_reprojection_px", o.max_init_reprojection_px, "must be > 0");
  if (!(o.min_init_depth_m > 0))
    return RangeError("min_init_depth_m", o.min_init_depth_m, "must be > 0");
  if (!(o.min_refit_view_iou >= 0 && o.min_refit_view_iou < 1))
    return RangeError("min_refit_view_iou", o.min_refit_view_iou, "must be in [0, 1)");
  if (o.refine_every_observations < 1)
    return RangeError("refine_every_observations", o.refine_every_observations, "must be >= 1");
  if (o.max_refine_observations < 3)
    return RangeError("max_refine_observations", o.max_refine_observations, "must be >= 3");
  if (!(o.border_margin_px >= 0))
    return RangeError("border_margin_px", o.border_margin_px, "must be >= 0");
  if (o.min_map_observations < 0)
    return RangeError("min_map_observations", o.min_map_observations, "must be >= 0");
  if (!(o.merge_center_ratio >= 0))
    return RangeError("merge_center_ratio", o.merge_center_ratio, "must be >= 0");
  if (std::isinf(o.wall_yaw_rad))
    return RangeError("wall_yaw_rad", o.wall_yaw_rad, "must be finite, or NaN for no wall prior");
  if (std::isfinite(o.wall_yaw_rad) && !o.upright_objects)
    return RangeError("wall_yaw_rad", o.wall_yaw_rad, "needs upright_objects (a yaw prior)");
  if (o.objects_on_floor && !o.upright_objects)
    return Status::Error(
        "ObjectMapperOptions.objects_on_floor = true: needs upright_objects (the vertical axis "
        "stands on the floor)");
  if (!(o.wall_alignment_px >= 0))
    return RangeError("wall_alignment_px", o.wall_alignment_px, "must be >= 0");
  if (!(o.floor_contact_px_per_m >= 0))
    return RangeError("floor_contact_px_per_m", o.floor_contact_px_per_m, "must be >= 0");
  if (!(o.min_join_iou > 0 && o.min_join_iou <= 1))
    return RangeError("min_join_iou", o.min_join_iou, "must be in (0, 1]");
  if (!(o.max_fit_growth >= 1))
    return RangeError("max_fit_growth", o.max_fit_growth, "must be >= 1");
  if (!(o.max_fit_flattening >= 1))
    return RangeError("max_fit_flattening", o.max_fit_flattening, "must be >= 1 (inf: no limit)");
  return Status::Ok();
}

struct ObjectMapper::Impl {
  ObjectMapperOptions options;
  std::vector<Landmark> landmarks;  // index == id
  std::map<int, long> frames_seen;  // by camera id

  std::vector<internal::AssociationCandidate> Candidates(const CameraInfo& camera,
                                                         const Pose& X_WC, long frame,
                                                         std::vector<int>* ids) const;
  std::vector<std::vector<bool>> FloorGate(
      int camera_id, const std::vector<std::optional<internal::FloorContact>>& feet,
      const std::vector<int>& candidate_ids) const;
  internal::SphereInitOptions InitOptions() const;
  internal::EllipsoidRefineOptions RefineOptions(double prior_radius_m) const;
  bool MayJoin(const Landmark& l, const Landmark& other) const;
  void Fit(Landmark& l);
  Status Plausible(double init_radius_m, const Ellipsoid& fit) const;
  void MergeDuplicates(Landmark& l);
  void Fold(Landmark& keep, Landmark& fold);
  int JoinCompatibleTrack(Landmark& l);
  void AbsorbOrphanTracks(Landmark& l);
  void JoinAndAbsorb(Landmark& l);
  void JoinEndedTracks(int camera_id, long frame);
};

namespace {

// Fewer boxes than this say too little to join a track with another in 3D.
constexpr std::size_t kMinJoinViews = 3;

// The floor gate's slack: how far a lower edge may be off (box noise, a pose error, a
// leg), and how far an object's near foot moves between views as the view turns.
constexpr double kFootEdgePx = 8.0;
constexpr double kFootDriftM = 0.3;

// Could landmark `l` stand where this box of camera `camera_id` puts its foot? A
// reconstructed object's near foot lies within its horizontal semi-axes of its centre
// (a cuboid's corner, at most); a track's foot is where its last box in this camera
// put it. Every fold leaves a reconstructed object, so folded feet are never needed.
bool StandsThere(const Landmark& l, int camera_id, const internal::FloorContact& foot) {
  if (l.reconstructed) {
    const double reach_m = l.ellipsoid.semi_axes_m.head<2>().norm() + foot.tolerance_m;
    return (foot.foot_W - l.ellipsoid.center_W).head<2>().norm() <= reach_m;
  }
  const auto last = l.last_foot.find(camera_id);
  if (last == l.last_foot.end()) return true;
  const double reach_m = kFootDriftM + foot.tolerance_m + last->second.tolerance_m;
  return (foot.foot_W - last->second.foot_W).head<2>().norm() <= reach_m;
}

// Two tracks seen in one image are two objects.
bool SeenTogether(const Landmark& a, const Landmark& b) {
  const auto& small = a.frames.size() < b.frames.size() ? a.frames : b.frames;
  const auto& large = a.frames.size() < b.frames.size() ? b.frames : a.frames;
  for (const auto& frame : small) {
    if (large.count(frame) > 0) return true;
  }
  return false;
}

// How well an ellipsoid explains a set of boxes: mean IoU of its clipped image box
// with each detection (0 for a view it does not project into).
double MeanProjectedIoU(const Ellipsoid& e, const std::vector<ObjectObservation>& views) {
  if (views.empty()) return 0.0;
  double sum = 0.0;
  for (const ObjectObservation& v : views) {
    const auto projected = ProjectEllipsoid(e, v.intrinsics, v.X_WC);
    if (!projected.ok()) continue;
    sum += IoU(ClipToImage(projected->box, v.intrinsics.width_px, v.intrinsics.height_px), v.box);
  }
  return sum / static_cast<double>(views.size());
}

std::vector<ObjectObservation> Concatenated(const std::vector<ObjectObservation>& a,
                                            const std::vector<ObjectObservation>& b) {
  std::vector<ObjectObservation> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

// The image box of the silhouette that was fitted: the ellipsoid's own, or that of the
// cuboid it is inscribed in (its eight corners), clipped to the image; nullopt when it
// does not project (a corner or the ellipsoid behind the camera).
std::optional<BoxPx> FittedBox(const Ellipsoid& e, bool cuboid, const ObjectObservation& v) {
  const CameraIntrinsics& k = v.intrinsics;
  if (!cuboid) {
    const auto projected = ProjectEllipsoid(e, k, v.X_WC);
    if (!projected.ok()) return std::nullopt;
    return ClipToImage(projected->box, k.width_px, k.height_px);
  }
  const Pose X_CW = v.X_WC.inverse();
  const Eigen::Matrix<double, 3, 4> P = internal::ProjectionMatrix(
      k.fx_px, k.fy_px, k.cx_px, k.cy_px, X_CW.linear(), X_CW.translation());
  double box[4];
  if (!internal::BoxOfCuboid<double>(P, e.center_W, e.R_WO, e.semi_axes_m, box))
    return std::nullopt;
  return ClipToImage(BoxPx{box[0], box[1], box[2], box[3]}, k.width_px, k.height_px);
}

// The views whose boxes the fit explains at IoU >= min_iou, or all views when fewer
// than `min_kept` would remain (then the fit itself is in doubt).
std::vector<ObjectObservation> ExplainedViews(const Ellipsoid& e, bool cuboid,
                                              const std::vector<ObjectObservation>& views,
                                              double min_iou, std::size_t min_kept) {
  std::vector<ObjectObservation> kept;
  for (const ObjectObservation& v : views) {
    const std::optional<BoxPx> box = FittedBox(e, cuboid, v);
    if (box && IoU(*box, v.box) >= min_iou) kept.push_back(v);
  }
  return kept.size() >= min_kept ? kept : views;
}

}  // namespace

std::vector<internal::AssociationCandidate> ObjectMapper::Impl::Candidates(
    const CameraInfo& camera, const Pose& X_WC, long frame, std::vector<int>* ids) const {
  std::vector<internal::AssociationCandidate> out;
  const CameraIntrinsics& k = camera.intrinsics;
  for (const Landmark& l : landmarks) {
    if (l.merged()) continue;
    internal::AssociationCandidate c;
    c.label = l.label;
    const auto seen = l.last_seen.find(camera.camera_id);
    if (seen != l.last_seen.end() && frame - seen->second.frame_index <= options.max_missed_frames + 1) {
      c.last_box = seen->second.box;
    }
    // A provisional sphere is loose in depth: it speaks only for a track still being
    // followed in this camera, so a wrong one cannot lock its object out for good.
    const Ellipsoid* estimate = l.reconstructed               ? &l.ellipsoid
                                : c.last_box && l.provisional ? &*l.provisional
                                                              : nullptr;
    if (estimate) {
      c.has_3d_estimate = true;
      const auto projected = ProjectEllipsoid(*estimate, k, X_WC);
      if (projected.ok()) {
        const BoxPx clipped = ClipToImage(projected->box, k.width_px, k.height_px);
        if (clipped.valid()) c.projected_box = clipped;
      }
    }
    if (!c.last_box && !c.projected_box) continue;
    out.push_back(std::move(c));
    ids->push_back(l.id);
  }
  return out;
}

// Which detection may go to which candidate by where the detection's box stands on the
// floor (StandsThere); detections whose lower edge says nothing pass everywhere.
std::vector<std::vector<bool>> ObjectMapper::Impl::FloorGate(
    int camera_id, const std::vector<std::optional<internal::FloorContact>>& feet,
    const std::vector<int>& candidate_ids) const {
  std::vector<std::vector<bool>> compatible(feet.size(),
                                            std::vector<bool>(candidate_ids.size(), true));
  for (std::size_t i = 0; i < feet.size(); ++i) {
    if (!feet[i]) continue;
    for (std::size_t j = 0; j < candidate_ids.size(); ++j) {
      compatible[i][j] = StandsThere(landmarks[candidate_ids[j]], camera_id, *feet[i]);
    }
  }
  return compatible;
}

internal::SphereInitOptions ObjectMapper::Impl::InitOptions() const {
  internal::SphereInitOptions init;
  init.min_view_span_deg = options.min_view_span_deg;
  init.max_center_sigma_m = options.max_init_center_sigma_m;
  init.max_reprojection_px = options.max_init_reprojection_px;
  init.min_depth_m = options.min_init_depth_m;
  init.border_margin_px = options.border_margin_px;
  init.on_floor = options.objects_on_floor;
  return init;
}

internal::EllipsoidRefineOptions ObjectMapper::Impl::RefineOptions(double prior_radius_m) const {
  internal::EllipsoidRefineOptions refine;
  refine.border_margin_px = options.border_margin_px;
  refine.upright = options.upright_objects;
  refine.wall_yaw_rad = options.wall_yaw_rad;
  refine.wall_alignment_px = options.wall_alignment_px;
  refine.on_floor = options.objects_on_floor;
  refine.floor_contact_px_per_m = options.floor_contact_px_per_m;
  refine.prior_radius_m = prior_radius_m;
  return refine;
}

// An untriangulated track `other` that could be the same object as `l`: same label,
// a few views, and never in one image with it.
bool ObjectMapper::Impl::MayJoin(const Landmark& l, const Landmark& other) const {
  return &other != &l && !other.merged() && !other.reconstructed && other.label == l.label &&
         other.views.size() >= kMinJoinViews && !SeenTogether(l, other);
}

void ObjectMapper::Impl::Fit(Landmark& l) {
  const std::vector<ObjectObservation> views = Subsample(l.views, options.max_refine_observations);
  l.views_at_last_fit = l.views.size();
  Ellipsoid start = l.ellipsoid;
  if (!l.reconstructed) {
    auto sphere = internal::InitializeSphere(views, InitOptions(), &l.provisional);
    if (!sphere.ok()) {  // not yet: retried after more observations
      l.last_fit_error = sphere.message();
      return;
    }
    start = *sphere;
    l.init_radius_m = sphere->semi_axes_m.mean();
    // A sphere has no yaw: start an upright fit along the walls, not across them.
    if (std::isfinite(options.wall_yaw_rad)) {
      start.R_WO =
          Eigen::AngleAxisd(options.wall_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
  }
  internal::EllipsoidRefineSummary summary;
  auto refined = internal::RefineEllipsoid(start, views, RefineOptions(l.init_radius_m), &summary);
  if (!refined.ok()) {  // keep what we had (or stay a track)
    l.last_fit_error = refined.message();
    return;
  }
  // Then once more without the views this fit does not explain: in a row of like
  // objects along the line of sight (desks seen down an aisle) box IoU tracking picks
  // up a neighbour's detections, whose boxes pull the fit between the two. Trimming
  // against this fit from all views, not the last one, lets views from a new side
  // correct an estimate instead of being dropped by it.
  if (options.min_refit_view_iou > 0) {
    const std::size_t min_kept =
        std::max<std::size_t>(options.min_init_observations, l.views.size() / 2);
    const std::vector<ObjectObservation> explained =
        ExplainedViews(*refined, summary.cuboid, l.views, options.min_refit_view_iou, min_kept);
    if (explained.size() < l.views.size()) {
      internal::EllipsoidRefineSummary trimmed_summary;
      auto trimmed =
          internal::RefineEllipsoid(*refined, Subsample(explained, options.max_refine_observations),
                                    RefineOptions(l.init_radius_m), &trimmed_summary);
      if (trimmed.ok()) {
        refined = std::move(trimmed);
        summary = trimmed_summary;
      }
    }
  }
  if (Status plausible = Plausible(l.init_radius_m, *refined); !plausible) {  // keep what we had
    l.last_fit_error = plausible.message();
    return;
  }
  l.last_fit_error.clear();
  l.ellipsoid = *refined;
  l.cuboid = summary.cuboid;
  l.reconstructed = true;
}

// A fit that outgrew its sphere, or flattened onto a sheet, is not the object. Boxes
// alone do not fix scale: a larger object farther off projects alike, and when the
// edges that fix the depth (the floor contact, the near side) are cut or occluded the
// fit can slide out along the rays, growing as it goes, into walls or out of the
// building. Views from one side leave the depth extent open, and boxes of two like
// objects pooled in one track (down a row of desks) are met by thinning it to a few
// centimetres, the centre off between them. The first sphere's box sizes bound both.
Status ObjectMapper::Impl::Plausible(double init_radius_m, const Ellipsoid& fit) const {
  const double max_axis_m = options.max_fit_growth * init_radius_m;
  const double min_axis_m = init_radius_m / options.max_fit_flattening;
  const double largest_m = fit.semi_axes_m.maxCoeff(), smallest_m = fit.semi_axes_m.minCoeff();
  if (largest_m <= max_axis_m && smallest_m >= min_axis_m) return Status::Ok();
  std::ostringstream m;
  m << "refine: the fit " << (largest_m > max_axis_m ? "outgrew" : "flattened")
    << " its sphere (radius " << init_radius_m << " m): ";
  if (largest_m > max_axis_m) {
    m << "largest semi-axis " << largest_m << " m, limit " << max_axis_m << " m";
  } else {
    m << "smallest semi-axis " << smallest_m << " m, limit " << min_axis_m << " m";
  }
  return Status::Error(m.str());
}

// Two candidates of one label whose centres nearly coincide are one object seen as
// two tracks (a missed association): the younger is folded into the older.
void ObjectMapper::Impl::MergeDuplicates(Landmark& l) {
  if (!l.reconstructed || options.merge_center_ratio <= 0) return;
  for (Landmark& other : landmarks) {
    if (&other == &l || other.merged() || !other.reconstructed || other.label != l.label) continue;
    const double size_m = std::max(l.ellipsoid.semi_axes_m.mean(), other.ellipsoid.semi_axes_m.mean());
    if ((l.ellipsoid.center_W - other.ellipsoid.center_W).norm() >= options.merge_center_ratio * size_m)
      continue;
    Landmark& keep = other.id < l.id ? other : l;
    Fold(keep, other.id < l.id ? l : other);
    Fit(keep);
    return;
  }
}

void ObjectMapper::Impl::Fold(Landmark& keep, Landmark& fold) {
  keep.views.insert(keep.views.end(), fold.views.begin(), fold.views.end());
  keep.frames.insert(fold.frames.begin(), fold.frames.end());
  for (const auto& [camera_id, seen] : fold.last_seen) {
    auto& mine = keep.last_seen[camera_id];
    if (seen.frame_index > mine.frame_index) mine = seen;
  }
  if (keep.init_radius_m <= 0) keep.init_radius_m = fold.init_radius_m;
  fold.merged_into = keep.id;
  fold.views.clear();
  fold.frames.clear();
}

// A track that cannot be triangulated on its own (too little parallax: an object
// passed on one side) is often the same object as another such track from a later
// pass, seen from elsewhere. Box-IoU association cannot link them (they are far apart
// in time), so the link is made in 3D: the two are one object when their views,
// pooled, reach min_init_observations and triangulate and refine into a plausible
// ellipsoid (Plausible, against the pooled sphere) that explains both tracks' boxes.
// Tracks seen together in one image are never joined. Returns the id of the joined
// object, or -1.
int ObjectMapper::Impl::JoinCompatibleTrack(Landmark& l) {
  int best = -1;
  double best_iou = options.min_join_iou;
  Ellipsoid best_ellipsoid;
  double best_radius_m = 0.0;
  for (Landmark& other : landmarks) {
    if (!MayJoin(l, other)) continue;
    if (static_cast<int>(l.views.size() + other.views.size()) < options.min_init_observations)
      continue;
    const std::vector<ObjectObservation> pooled =
        Subsample(Concatenated(l.views, other.views), options.max_refine_observations);
    auto sphere = internal::InitializeSphere(pooled, InitOptions());
    if (!sphere.ok()) continue;
    const double radius_m = sphere->semi_axes_m.mean();
    auto refined = internal::RefineEllipsoid(*sphere, pooled, RefineOptions(radius_m));
    if (!refined.ok()) continue;
    if (!Plausible(radius_m, *refined).ok()) continue;
    // Both tracks must be explained, not just the larger one.
    const double iou = std::min(MeanProjectedIoU(*refined, l.views), MeanProjectedIoU(*refined, other.views));
    if (iou > best_iou) {
      best_iou = iou;
      best = other.id;
      best_ellipsoid = *refined;
      best_radius_m = radius_m;
    }
  }
  if (best < 0) return -1;
  Landmark& other = landmarks[best];
  Landmark& keep = other.id < l.id ? other : l;
  Fold(keep, other.id < l.id ? l : other);
  keep.ellipsoid = best_ellipsoid;
  keep.init_radius_m = best_radius_m;
  keep.reconstructed = true;
  keep.last_fit_error.clear();
  keep.views_at_last_fit = keep.views.size();
  return keep.id;
}

// Once an object exists in 3D, older tracks of its label that never triangulated and
// whose boxes its ellipsoid explains are folded into it.
void ObjectMapper::Impl::AbsorbOrphanTracks(Landmark& l) {
  if (!l.reconstructed) return;
  bool absorbed = false;
  for (Landmark& other : landmarks) {
    if (!MayJoin(l, other)) continue;
    if (MeanProjectedIoU(l.ellipsoid, other.views) < options.min_join_iou) continue;
    Fold(l, other);  // l keeps its id here: it holds the ellipsoid
    absorbed = true;
  }
  if (absorbed) Fit(l);
}

// JoinCompatibleTrack; a joined object is new in 3D like a first fit, so it absorbs
// orphan tracks and merges with a duplicate too.
void ObjectMapper::Impl::JoinAndAbsorb(Landmark& l) {
  const int joined = JoinCompatibleTrack(l);
  if (joined < 0) return;
  Landmark& keep = landmarks[joined];
  AbsorbOrphanTracks(keep);
  if (!keep.merged()) MergeDuplicates(keep);
}

// A track this camera has just lost (the first frame its last box, max_missed_frames
// + 2 frames old, no longer carries it) that never gathered enough views to
// triangulate: an object passed briefly, as on each lane of a coverage sweep. Each
// pass leaves such a short track, and only pooled do they reach min_init_observations
// and a wide span of directions, so each is offered once per camera, when it ends, to
// the other untriangulated tracks of its label (JoinCompatibleTrack). Tracks still
// followed when mapping stops are not offered.
void ObjectMapper::Impl::JoinEndedTracks(int camera_id, long frame) {
  const long ended_at = frame - options.max_missed_frames - 2;
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    Landmark& l = landmarks[i];
    if (l.merged() || l.reconstructed || l.views.size() < kMinJoinViews) continue;
    const auto seen = l.last_seen.find(camera_id);
    if (seen == l.last_seen.end() || seen->second.frame_index != ended_at) continue;
    JoinAndAbsorb(l);
  }
}

Result<std::unique_ptr<ObjectMapper>> ObjectMapper::Create(const ObjectMapperOptions& options) {
  if (Status s = Validate(options); !s) return s;
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  return std::unique_ptr<ObjectMapper>(new ObjectMapper(std::move(impl)));
}

ObjectMapper::ObjectMapper(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObjectMapper::~ObjectMapper() = default;

Result<std::vector<int>> ObjectMapper::AddFrame(const CameraInfo& camera, const Pose& X_WB,
                                                const std::vector<Detection>& detections) {
  if (Status s = CheckCamera(camera, X_WB); !s) return s;
  Impl& m = *impl_;
  const Pose X_WC = X_WB * camera.X_BC;
  const long frame = ++m.frames_seen[camera.camera_id];

  std::vector<Detection> usable;
  std::vector<int> usable_index;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (!Usable(detections[i], m.options.min_confidence)) continue;
    usable.push_back(detections[i]);
    usable_index.push_back(static_cast<int>(i));
  }
  // Boxes in pinhole pixels; the edges the image border cut, judged as detected.
  std::vector<EdgeMask> border_uncut(usable.size());
  if (internal::HasDistortion(camera.intrinsics)) {
    internal::UndistortDetections(camera.intrinsics, m.options.border_margin_px, &usable,
                                  &border_uncut);
  }
  // Standing objects: which box edges a nearer detection may have drawn.
  std::vector<EdgeMask> unoccluded(usable.size());
  if (m.options.objects_on_floor) unoccluded = internal::UnoccludedEdges(usable);
  std::vector<ObjectObservation> views;
  std::vector<std::optional<internal::FloorContact>> feet(usable.size());
  for (std::size_t u = 0; u < usable.size(); ++u) {
    views.push_back(ObjectObservation{X_WC, camera.intrinsics, usable[u].box,
                                      X_WB.translation().z(),
                                      Both(unoccluded[u], border_uncut[u])});
    if (m.options.objects_on_floor)
      feet[u] = internal::FloorContactOf(views[u], m.options.border_margin_px, kFootEdgePx);
  }
  std::vector<int> candidate_ids;
  const auto candidates = m.Candidates(camera, X_WC, frame, &candidate_ids);
  const std::vector<int> assigned = internal::AssociateDetections(
      usable, candidates, m.options.min_track_iou, m.options.min_association_iou,
      m.options.objects_on_floor ? m.FloorGate(camera.camera_id, feet, candidate_ids)
                                 : std::vector<std::vector<bool>>{});
  std::vector<int> result(detections.size(), -1);
  std::vector<int> touched;
  for (std::size_t u = 0; u < usable.size(); ++u) {
    int id = assigned[u] >= 0 ? candidate_ids[assigned[u]] : -1;
    if (id < 0) {
      Landmark l;
      l.id = static_cast<int>(m.landmarks.size());
      l.label = usable[u].label;
      m.landmarks.push_back(std::move(l));
      id = m.landmarks.back().id;
    }
    Landmark& l = m.landmarks[id];
    l.views.push_back(views[u]);
    if (feet[u]) l.last_foot[camera.camera_id] = *feet[u];
    l.frames.insert({camera.camera_id, frame});
    l.last_seen[camera.camera_id] = LastSeen{usable[u].box, frame};
    result[usable_index[u]] = id;
    touched.push_back(id);
  }
  for (int id : touched) {
    Landmark& l = m.landmarks[id];
    if (l.merged()) continue;
    const std::size_t due = l.views_at_last_fit + m.options.refine_every_observations;
    const bool first = !l.reconstructed &&
                       static_cast<int>(l.views.size()) >= m.options.min_init_observations &&
                       (l.views_at_last_fit == 0 || l.views.size() >= due);
    if (first || (l.reconstructed && l.views.size() >= due)) {
      const bool was_reconstructed = l.reconstructed;
      m.Fit(l);
      if (!l.reconstructed) {
        m.JoinAndAbsorb(l);
        continue;
      }
      if (!was_reconstructed) m.AbsorbOrphanTracks(l);
      if (!l.merged()) m.MergeDuplicates(l);
    }
  }
  m.JoinEndedTracks(camera.camera_id, frame);
  // A merge may have folded a detection's landmark into another.
  for (int& id : result) {
    while (id >= 0 && m.landmarks[id].merged()) id = m.landmarks[id].merged_into;
  }
  return result;
}

std::vector<ObjectTrackInfo> ObjectMapper::Tracks() const {
  std::vector<ObjectTrackInfo> out;
  for (const Landmark& l : impl_->landmarks) {
    if (l.merged()) continue;
    out.push_back(ObjectTrackInfo{l.id, l.label, static_cast<int>(l.views.size()),
                                  l.reconstructed, l.ellipsoid, l.last_fit_error});
  }
  return out;
}

ObjectMap ObjectMapper::BuildMap() const {
  ObjectMap map;
  for (const Landmark& l : impl_->landmarks) {
    if (l.merged() || !l.reconstructed ||
        static_cast<int>(l.views.size()) < impl_->options.min_map_observations) {
      continue;
    }
    // Add only fails on invalid numbers, which the refiner never returns.
    (void)map.Add(MapObject{l.id, l.label, l.ellipsoid, static_cast<int>(l.views.size())});
  }
  return map;
}

}  // namespace vireloc
