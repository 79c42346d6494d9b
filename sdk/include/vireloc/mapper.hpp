/// @file
/// vireloc::Mapper: the one entry point of a mapping robot. While the robot's own LiDAR
/// SLAM maps, it is fed every camera frame with the SLAM pose; it decides which frames
/// become point keyframes (visual_map.hpp's keyframe policy), tracks detected objects and
/// reconstructs them as ellipsoids (object_mapper.hpp), optionally aligned with the
/// building's walls taken from the robot's 2D grid map, and Save() writes one map file
/// (keyframes and objects) atomically. A Relocalizer loads that file.
///
/// Lifecycle: Create (a new map) or Open (grow an existing map file) -> SetWallGrid
/// (optional, before the first frame) -> AddFrame ... -> Save (as often as wanted).
///
/// Sessions: Open starts a new mapping session on a saved map and keeps it current
/// while the robot works in it. Keyframes: a frame is added only where the place looks
/// different from what the map holds (RevisitPolicy in visual_map.hpp), so a pass
/// through an unchanged place adds next to nothing, and a changed one (another light,
/// moved things) gets keyframes of the new session beside the old. Objects
/// (ObjectUpdateOptions): an earlier object this session reconstructs again is
/// re-estimated where it stands now (a moved chair); one that is not detected where it
/// should be seen, often enough, is retired; new ones are added. Every keyframe records
/// its session (KeyframeInfo::session) and the file the session count.
///
/// Thread-safety: not thread-safe: call every method from one thread (or serialize the
/// calls). What the accessors return stays valid and independent afterwards (copies, and
/// visual_map(), a shared VisualMap that is itself safe to query while mapping goes on).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/grid_map.hpp"
#include "vireloc/object_map.hpp"
#include "vireloc/object_mapper.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/status.hpp"
#include "vireloc/visual_map.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {

/// The objects' wall prior from the robot's grid map (SetWallGrid).
struct WallPriorOptions {
  bool enabled = true;  ///< only for upright objects (ObjectMapperOptions::upright_objects)
  /// Below this DominantWallDirection strength the building is not Manhattan enough:
  /// rooms whose outline mostly follows two directions at right angles score 0.6 and
  /// more, a round room 0.1. In [0, 1].
  double min_strength = 0.4;
};

/// Map points: every new keyframe's features are matched along the epipolar lines of
/// a few earlier keyframes of the same camera and triangulated from the SLAM poses, so
/// a relocalizing robot can solve its pose metrically (PnP) instead of taking the
/// keyframe's recorded pose. Partners are searched from the most recent keyframe back
/// (the SLAM's error between poses close in time is its smallest: drift accumulates);
/// each must stand at least twice as far as the previous one, from min_baseline_m on,
/// so the pair set spans short baselines (wide overlap) and long ones (parallax for the
/// points ahead of a camera driving forward).
struct MapPointOptions {
  bool enabled = true;
  int partners = 4;                ///< earlier keyframes triangulated against, >= 1
  double min_baseline_m = 0.25;    ///< the first partner's camera centre at least this far, > 0
  double max_baseline_m = 4.0;     ///< and none farther than this, > min_baseline_m
  double max_view_angle_deg = 45;  ///< optical axes at most this far apart, in (0, 180]
  int look_back = 50;              ///< earlier keyframes of the camera considered, >= 1
};

/// Keeping the objects of earlier sessions current (Mapper::Open). Every camera image
/// with detections is a test of each earlier object it should show: in front of the
/// camera, its projected box wholly inside the image (border_margin_px of the object
/// options) and at least min_box_px wide and high, within max_range_m, and not behind
/// a wall of the robot's grid map (SetWallGrid; without one only the range guards
/// against walls). It is seen when a confident detection of its label covers the
/// projected box at min_seen_iou. At the end of the session (Save, object_map()):
/// - an earlier object this session reconstructed again takes the new estimate (the place
///   it stands now) and keeps its id. "Again": the new object's detections fell on the
///   earlier one's projection in several views, clearly more than on any other; without
///   such evidence, the same label and one centre inside the other's ellipsoid or closer
///   than the larger mean semi-axis (two sessions' fits of one object differ by both
///   reconstruction errors, often more than its size; its detections land on one spot);
/// - otherwise, one expected in at least min_expected_views images and seen in at most
///   max_seen_share of them is retired (it was moved away or removed);
/// - this session's objects that match no earlier one are added; a second fit of an
///   earlier object (its track split) is not.
/// The detector misses objects now and then and looks past occluders the grid does not
/// hold, so one miss retires nothing: only a clear majority of misses over several
/// views does.
struct ObjectUpdateOptions {
  bool enabled = true;          ///< false: earlier objects are kept as they are, new ones added
  double max_range_m = 8.0;     ///< > 0
  double min_box_px = 24.0;     ///< >= 0
  double min_seen_iou = 0.3;    ///< in (0, 1]
  int min_expected_views = 5;   ///< >= 1
  double max_seen_share = 0.2;  ///< in [0, 1)
};

/// What happened to one object of an earlier session in this one.
struct EarlierObjectUpdate {
  enum class Outcome { kKept, kReestimated, kRetired };
  int id = 0;  ///< its id in the map (kept when re-estimated)
  std::string label;
  int expected_views = 0;  ///< images it should have been seen in
  int seen_views = 0;      ///< of those, with a matching detection
  Outcome outcome = Outcome::kKept;
  double moved_m = 0;  ///< kReestimated: how far its centre moved
};
const char* ToString(EarlierObjectUpdate::Outcome outcome);

/// Options of the Mapper. Validate() checks them.
struct MapperOptions {
  bool map_points = true;   ///< point keyframes from every camera image
  bool map_objects = true;  ///< object landmarks from the detections given
  MappingOptions points;    ///< ORB, keyframe policy, direct index
  MapPointOptions triangulation;  ///< map points for metric guesses (with map_points)
  ObjectMapperOptions objects;
  WallPriorOptions wall_prior;
  ObjectUpdateOptions object_updates;  ///< earlier sessions' objects (Open)
};

/// "mapper.points.policy.min_features = 0: must be >= 1" style message (nested options
/// named with their path), or Ok.
Status Validate(const MapperOptions& options);

/// One instant of the mapping run: the SLAM pose and what every camera saw.
struct MappingFrame {
  double timestamp_s = 0;
  Pose X_WB = Pose::Identity();      ///< the robot base in W, from the primary SLAM
  std::vector<CameraImage> cameras;  ///< at least one; detections optional per camera
};

/// What one AddFrame did.
struct MappingFrameResult {
  /// Per camera (in the frame's order) the keyframe decision; empty when points are off.
  std::vector<FrameResult> points;
  /// Per camera, per detection: the object track it joined (-1 ignored); empty when
  /// objects are off or the camera had no detections.
  std::vector<std::vector<int>> object_ids;
  double points_ms = 0;   ///< ORB, BoW and the keyframe policy, all cameras
  double objects_ms = 0;  ///< association and ellipsoid fits, all cameras
};

/// What the map holds and what the frames did, so far.
struct MapperSummary {
  int frames = 0;             ///< AddFrame calls
  int camera_images = 0;      ///< images over all frames and cameras
  int keyframes = 0;          ///< in the map, earlier sessions included
  int keyframes_added = 0;    ///< by this Mapper
  int skipped_too_close = 0;  ///< images the keyframe policy found redundant
  int skipped_too_few_features = 0;
  /// Triangulated map points over all keyframes (a point in two keyframes counts
  /// twice), earlier sessions included.
  int triangulated_points = 0;
  int object_tracks = 0;           ///< object candidates of this session
  int objects = 0;                 ///< landmarks Save would write, earlier sessions included
  int skipped_known_view = 0;      ///< images an earlier session's keyframe holds (RevisitPolicy)
  int session = 0;                 ///< this Mapper's session in the map, 0 for a new map
  int sessions = 1;                ///< sessions in the map, this one included
  int objects_reestimated = 0;     ///< earlier objects moved to this session's estimate
  int objects_retired = 0;         ///< earlier objects missed where they should be seen
  int objects_added = 0;           ///< this session's objects new to the map
  std::vector<std::string> notes;  ///< e.g. the wall prior it found, or why none
};

/// Builds or grows a visual map (keyframes and objects) from SLAM-posed camera frames.
class Mapper {
 public:
  /// A new, empty map. Fails on invalid options or a null vocabulary.
  static Result<Mapper> Create(const MapperOptions& options,
                               std::shared_ptr<const Vocabulary> vocabulary);
  /// Continues the map in `map_path` (written by Save with the same vocabulary) in a
  /// new session. Its keyframe options are the file's own; of `options.points` only the
  /// revisit policy is used.
  static Result<Mapper> Open(const std::string& map_path, const MapperOptions& options,
                             std::shared_ptr<const Vocabulary> vocabulary);

  /// The robot's 2D grid map (ROS map_server values), for the objects' wall prior and
  /// the line of sight to earlier objects (ObjectUpdateOptions). Call before the first
  /// frame; later it is an error (tracks already fitted). Without a call, or when the
  /// grid shows no dominant direction, there is no prior.
  Status SetWallGrid(const GridMap& grid);

  /// Feeds one frame. Errors only on invalid input (no camera, an empty image, a
  /// non-finite pose, bad intrinsics); a frame that adds nothing is a result.
  Result<MappingFrameResult> AddFrame(const MappingFrame& frame);

  /// Writes keyframes and objects to one map file, atomically (temporary + rename).
  Status Save(const std::string& path) const;

  MapperSummary Summary() const;
  /// The keyframes so far (shared, read-only; AddFrame keeps adding to it).
  std::shared_ptr<const VisualMap> visual_map() const;
  /// The object landmarks Save would write.
  ObjectMap object_map() const;
  /// Every object track of this session, reconstructed or not.
  std::vector<ObjectTrackInfo> object_tracks() const;
  /// The earlier sessions' objects and what this session did to them (empty for a
  /// new map), as Save would write them.
  std::vector<EarlierObjectUpdate> earlier_object_updates() const;

  Mapper(Mapper&&) noexcept;
  Mapper& operator=(Mapper&&) noexcept;
  ~Mapper();

 private:
  struct Impl;
  explicit Mapper(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc
