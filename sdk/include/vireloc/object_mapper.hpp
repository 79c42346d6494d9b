// ObjectMapper: builds the object map during a mapping session. Each frame brings a
// camera's detections and the robot pose X_WB from the primary (LiDAR) SLAM; there is
// no visual odometry. Detections are associated per camera with the object tracks by
// label and IoU (Hungarian assignment): against the track's last box and, once the
// object has a 3D estimate, against where that estimate projects, which survives fast
// turns and objects leaving and re-entering a narrow field of view, and keeps a track
// from hopping to a like object that steps into its last box; objects on the floor
// must also stand where the box's lower edge puts them (objects_on_floor). A track seen often
// enough, from directions far enough apart or coming close enough that the growth of
// its boxes fixes the depth, becomes a sphere (box-centre rays and box sizes) and is
// then refined into an ellipsoid with Ceres as observations arrive. Tracks too short
// or too one-sided for that (an object passed on each lane of a sweep) are joined in
// 3D when their pooled boxes make one object: each is offered when its camera loses
// it, so tracks still followed when mapping stops are not.
// Not thread-safe: call from one thread; BuildMap() copies, so the map it returns can
// be used elsewhere while mapping goes on.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "vireloc/detection.hpp"
#include "vireloc/image.hpp"
#include "vireloc/object_map.hpp"

namespace vireloc {

struct ObjectMapperOptions {
  double min_confidence = 0.3;         // weaker detections are ignored
  double min_association_iou = 0.1;    // with a projected ellipsoid; below: a new track
  double min_track_iou = 0.1;          // with a track's last box (see object_association.hpp)
  int max_missed_frames = 10;          // last-box association only within this many frames
  int min_init_observations = 10;      // before a track is triangulated
  double min_view_span_deg = 10.0;     // spread of viewing directions at the object,
  double max_init_center_sigma_m = 0.2;  // unless rays and box sizes (an object driven
                                       // at grows in the image) fix its centre to this
                                       // standard deviation; 0 = the span alone
  double max_init_reprojection_px = 100.0;  // box centres vs triangulated centre
  double min_init_depth_m = 0.1;       // the centre must lie this far in front of every view
  int refine_every_observations = 5;   // re-run Ceres after this many new observations
  double min_refit_view_iou = 0.40;    // refits leave out views the last estimate explains
                                       // worse (a like neighbour's boxes); 0 = keep all
  int max_refine_observations = 60;    // evenly subsampled beyond this (bounds the cost)
  double border_margin_px = 2.0;       // box edges this close to the image edge are cut
  int min_map_observations = 10;       // objects with fewer stay out of BuildMap()
  double merge_center_ratio = 0.5;     // same-label objects closer than this x the
                                       // larger mean semi-axis are merged into one
  bool upright_objects = false;        // fit yaw-only ellipsoids (objects stand on the
                                       // floor); false: the full 9 parameters
  // Upright objects only: the building's wall direction in W (DominantWallDirection on
  // the robot's grid map), a prior that objects stand along the walls or at right
  // angles to them, for those whose boxes leave the yaw open; NaN: no prior. Its
  // residual, wall_alignment_px * sin(2 * (yaw - wall_yaw_rad)), goes through a Cauchy
  // loss of scale 10 px: one term against four box edges per view, so boxes that show
  // an object turned against the walls win.
  double wall_yaw_rad = std::numeric_limits<double>::quiet_NaN();
  double wall_alignment_px = 50.0;
  // Upright objects only: they stand on the floor, the floor being where the robot
  // base's origin is (X_WB, the ROS base_footprint convention). The lower box edge
  // then marks the floor contact, which fixes the depth of objects seen from one
  // direction. Weight: px-equivalent residual per metre of gap (Huber beyond 20 px).
  // Standing objects also tell which is nearer (the lower foot in the image), so box
  // edges a nearer detection of the frame may have drawn are left out of the fit like
  // edges the image border cuts. And the ray through a box's lower edge meets the floor
  // at the object's near foot: a detection goes only to a track whose last foot (or
  // ellipsoid) is there, give or take what an 8 px error of the edge moves it at that
  // range, so like desks one behind the other down a row stay two tracks. It applies
  // to every label: leave it off where detected objects stand on tables (their feet
  // would be misplaced and their tracks split).
  bool objects_on_floor = false;
  double floor_contact_px_per_m = 100.0;
  // A fit with a semi-axis longer than this times the first sphere's radius (from the
  // box sizes) has slid out along the rays: it is dropped, the previous estimate kept.
  double max_fit_growth = 3.0;
  // A fit with a semi-axis shorter than the first sphere's radius over this has
  // flattened onto its rays (boxes of two like objects in one track, views from one
  // side): dropped likewise. Thin things are spared: views that leave the depth open
  // keep about half of it (an 8 cm board passed at 2.5 m fits 0.22 m thick: a 0.11 m
  // semi-axis, 0.3 of its sphere's radius). Infinity turns it off.
  double max_fit_flattening = 4.0;
  double min_join_iou = 0.5;           // two tracks are one object when an ellipsoid
                                       // fitted to both explains each track's boxes
                                       // at this mean IoU (see object_mapper.cpp)
};

// Range checks; the message names the field, the value and the rule.
Status Validate(const ObjectMapperOptions& options);

// What happened to one object candidate (for reports and tests).
struct ObjectTrackInfo {
  int id = 0;
  std::string label;
  int observation_count = 0;
  bool reconstructed = false;  // has an ellipsoid
  Ellipsoid ellipsoid;         // valid when reconstructed
  std::string last_fit_error;  // why the last initialization / refinement failed, or ""
};

class ObjectMapper {
 public:
  static Result<std::unique_ptr<ObjectMapper>> Create(const ObjectMapperOptions& options);
  ~ObjectMapper();

  // Adds one camera frame: `camera` (its id, intrinsics and X_BC), the robot pose
  // X_WB at the frame's timestamp, and the frame's detections. Returns, for each
  // detection, the id of the object it was associated with (-1 when ignored for low
  // confidence or an invalid box). Errors on invalid intrinsics or a non-finite pose.
  Result<std::vector<int>> AddFrame(const CameraInfo& camera, const Pose& X_WB,
                                    const std::vector<Detection>& detections);

  // Every object candidate so far, reconstructed or not, by id.
  std::vector<ObjectTrackInfo> Tracks() const;
  // The reconstructed objects with at least min_map_observations observations.
  ObjectMap BuildMap() const;

 private:
  struct Impl;
  explicit ObjectMapper(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc
