/// @file
/// vireloc::Relocalizer: the one call a lost robot makes. Given the current image (and,
/// optionally, the object detections) of every camera, it returns one ranked list of
/// base poses X_WB for the robot's own LiDAR localizer to verify. It owns both pipelines
/// (point features: point_relocalizer.hpp; objects: object_relocalizer.hpp), their
/// merge, the ranking across cameras, the heading expansion of upward cameras and the
/// de-duplication; TryGuesses() is the loop that hands the guesses to the robot's
/// PrimaryLocalizer, and with the query's images checks every pose the localizer accepts
/// against the visual map before believing it (VisualCheckOptions; CheckPose() is the
/// same check for a pose from anywhere, such as the robot's own global search).
///
/// The order: by credibility (CredibilityOptions, credibility.hpp), the calibrated
/// probability that a guess lies within the localizer's window, over both pipelines'
/// lists; duplicates (0.3 m, 5 deg) dropped, cut to `top_k`. With
/// `credibility.order_guesses` false, the merge rule below orders instead.
///
/// The merge rule (feature mode both):
///  - Metric point guesses (PnP against triangulated map points) come first, by inliers:
///    a geometric fit of many points, not a look-alike.
///  - An object guess comes first when its IoU score (mean 1 - IoU, lower is better) is
///    at most `object_trust_score` and a point guess lies within the LiDAR localizer's
///    window of it: object guesses are metric, the other point guesses recorded keyframe poses
///    (they carry the distance between the mapping and the working path), but repeated
///    objects (desks in rows) fit a wrong place well, so a good score alone is not enough.
///  - The rest are interleaved by rank, points first: P1, O1, P2, O2, ... Object guesses
///    explaining fewer than 3 detections (two-object poses of a ground robot) follow all
///    others.
///  - A guess within 0.3 m and 5 deg of an earlier one is a duplicate and dropped; the
///    list is cut to `top_k`.
///
/// Thread-safety: Relocalize(), Seeds(), TryGuesses() and CheckPose() are const and may run
/// concurrently from several threads on one instance. The map is shared read-only: a
/// Relocalizer created on a Mapper's live visual_map() sees keyframes added later (the
/// VisualMap locks), while its object landmarks are those at Create.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vireloc/credibility.hpp"
#include "vireloc/detection.hpp"
#include "vireloc/frames.hpp"
#include "vireloc/image.hpp"
#include "vireloc/object_map.hpp"
#include "vireloc/object_relocalizer.hpp"
#include "vireloc/point_relocalizer.hpp"
#include "vireloc/pose_guess.hpp"
#include "vireloc/primary_localizer.hpp"
#include "vireloc/status.hpp"
#include "vireloc/visual_map.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {

/// The window in which the robot's LiDAR localizer converges from a guess (its search
/// window): guesses this close count as agreeing, and an upward camera's guess is tried
/// at headings 2 x angle_deg apart.
struct LocalizerWindow {
  double distance_m = 5.0;  ///< > 0
  double angle_deg = 30.0;  ///< in (0, 180]
};

/// How uncertain a guess is, for a LiDAR localizer's search or a `/initialpose`
/// covariance: one standard deviation per guess kind. These are priors the robot may
/// set from its own trials; the defaults follow what the simulator measures (a point
/// guess is a keyframe's pose, off by about the distance between the mapping and the
/// working path; object guesses are metric to a few decimetres).
struct GuessUncertainty {
  double point_position_sigma_m = 2.0;   ///< > 0
  double point_yaw_sigma_deg = 15.0;     ///< > 0
  double object_position_sigma_m = 0.5;  ///< > 0
  double object_yaw_sigma_deg = 10.0;    ///< > 0
  double z_sigma_m = 0.1;                ///< height, roll and pitch (ground robots), > 0
  double roll_pitch_sigma_deg = 2.0;     ///< > 0
};

/// Metric point guesses: a point guess's recorded keyframe pose replaced by a pose solved
/// from the image. Two methods, tried in this order:
///  - PnP (RANSAC over AP3P, then Levenberg-Marquardt on the inliers) of the query's ORB
///    matches to the map points (Mapper, MapPointOptions) of the matched keyframe and of
///    the other matched keyframes within 3 m of it (a local map). The map keeps only
///    points whose position is known to 2 % of their depth, so in a map driven forward
///    few points ahead of the camera qualify, and PnP fires mostly near the mapped path.
///  - Optionally (`resection`), where PnP does not qualify: the essential matrix with
///    each matched keyframe that has a matched neighbour gives the query camera's
///    orientation and the direction from the keyframe towards it; the rays of keyframes
///    agreeing on the orientation are intersected. Needs no map points, but a narrow
///    camera confounds sideways motion with turning (the bas-relief ambiguity), and the
///    five-point RANSAC costs 1-15 ms a keyframe: off by default.
/// The keyframe pose stays when neither qualifies or the solution is not a ground
/// robot's (tilted, or at another height than the keyframe).
struct MetricPointOptions {
  bool enabled = true;
  bool resection = false;            ///< the second method (above)
  /// PnP (or essential-matrix) inliers after refinement, >= 5. ORB-SLAM accepts a
  /// relocalization at 50; 15 found more right places in the office kidnaps but also
  /// put a 6 m-off pose first in the park (note of issue 19).
  int min_inliers = 50;
  double max_reprojection_px = 3.0;  ///< PnP's RANSAC inlier threshold, > 0
  double max_tilt_deg = 15.0;        ///< base z axis against W's, in (0, 90]
  double max_height_offset_m = 1.0;  ///< base height against the matched keyframe's, > 0
};

/// The visual check of the LiDAR localizer's answer (the paper's future work). In a
/// repetitive place (a corridor, a row of identical rooms) a 2D or 3D scan matches an
/// alias as well as the right place, and the localizer accepts it. The images still
/// differ: at the accepted pose, the map points of the nearest keyframes of each camera
/// (same camera, centre within `max_keyframe_distance_m`, optical axis within
/// `max_axis_angle_deg`) are projected into the current image and searched for among
/// its ORB features near their projection (`search_radius_px` plus the point's own
/// uncertainty). Each camera counts its best-agreeing keyframe among those predicting at
/// least `min_predicted_points` in view (points of one keyframe are distinct features;
/// several keyframes' overlap). The pose is consistent when, over the cameras with such a
/// keyframe, at least `min_matched_fraction` of the predicted points found their feature,
/// inconsistent when fewer did, and unknown when no camera has evidence (a map without
/// points there, or none seen from this direction): an unknown pose stays the localizer's
/// call unless `refuse_unverified`. Pooled over cameras, the camera that predicts more
/// points weighs more: a ceiling of identical tiles agrees with an alias as well as with
/// the right place, the walls ahead do not.
struct VisualCheckOptions {
  bool enabled = true;
  double max_keyframe_distance_m = 3.0;  ///< > 0
  double max_axis_angle_deg = 45.0;      ///< in (0, 180]
  int max_keyframes = 5;                 ///< nearest keyframes judged per camera, >= 1
  /// The localizer's own pose error as seen in the image (1 deg is ~9 px at 530 px focal
  /// length), > 0.
  double search_radius_px = 10.0;
  /// A point's feature: the query feature nearest in descriptor within the window, at
  /// most this many bits of 256 away, in [1, 256]. No ratio test: the window is the
  /// constraint, and a ratio test drops the right match among repeated textures.
  int max_hamming_distance = 50;
  int min_predicted_points = 20;       ///< per camera, >= 1
  double min_matched_fraction = 0.25;  ///< in (0, 1]
  /// Refuse a pose no camera has evidence for (verdict unknown) too: safer where the map
  /// holds few views of a place (a corridor mapped along its axis, the robot facing a
  /// wall), at the cost of right poses nothing could confirm.
  bool refuse_unverified = false;
  /// Hand the localizer every seed, not only up to the first pose believed. When it accepts
  /// more than one place for one scan, the scan cannot tell them apart (a corridor,
  /// identical rooms) and the images decide: of the consistent places, the one whose
  /// points found their features in the larger share, when that share beats the
  /// runner-up's beyond chance (two-proportion z >= 2: furniture every identical room has
  /// matches in both, the picture above the bed only in the right one); a tie, or places
  /// none of which is consistent, is ambiguous, and nothing is believed. Costs the
  /// localizer's time for the remaining seeds.
  bool arbitrate = true;
};

/// The credibility of each guess (credibility.hpp): always computed; by default it also
/// orders the merged list, over both pipelines' guesses, in place of the merge rule above.
struct CredibilityOptions {
  bool order_guesses = true;  ///< false: the merge rule orders, credibility only reported
  CredibilityModel model = DefaultCredibilityModel();  ///< finite weights
};

/// Options of the Relocalizer. Validate() checks them.
struct RelocalizerOptions {
  bool use_points = true;   ///< the point-feature pipeline (needs keyframes)
  bool use_objects = true;  ///< the object pipeline (needs detections and map objects)
  int top_k = 5;            ///< guesses in the merged list, >= 1
  /// Object guesses with a score at most this and a point guess in `window` go first.
  double object_trust_score = 0.5;
  LocalizerWindow window;
  /// A camera whose optical axis rises at least this far above the floor plane is an
  /// upward (ceiling) camera: its point guesses fix the position, not the heading.
  double upward_camera_min_elevation_deg = 45.0;
  GuessUncertainty uncertainty;
  /// The point pipeline, per camera (its top_k bounds each camera's list).
  PointRelocalizerOptions points;
  MetricPointOptions metric_points;
  /// The object pipeline, per camera.
  ObjectRelocalizerOptions objects;
  /// TryGuesses' check of the localizer's answer against the images.
  VisualCheckOptions visual_check;
  CredibilityOptions credibility;
};

/// "relocalizer.top_k = 0: must be >= 1" style message (nested options named with
/// their path, e.g. relocalizer.points.ratio), or Ok.
Status Validate(const RelocalizerOptions& options);

/// One camera's view at the moment of the query (or of a mapping frame).
struct CameraImage {
  CameraInfo camera;  ///< its id, intrinsics and mounting X_BC
  ImageView image;    ///< kept alive by the caller during the call
  /// The detector's output for this image; nullopt when no detector ran (the object
  /// pipeline then skips this camera and says so).
  std::optional<std::vector<Detection>> detections;
};

/// What the robot sees when it asks where it is.
struct RelocalizationQuery {
  double timestamp_s = 0;
  std::vector<CameraImage> cameras;  ///< at least one
};

/// A view the robot took earlier in the same relocalization (it has turned in place, or
/// moved a little, since), and where its base was then according to its odometry.
struct PastView {
  RelocalizationQuery query;
  Pose X_BnowBthen = Pose::Identity();  ///< the base then, in the base frame now
};

/// Whether Relocalize found anything.
enum class RelocalizationStatus {
  kFound,     ///< at least one guess
  kNotFound,  ///< no pipeline produced a guess: `reason` says why, camera by camera
};
/// "found" or "not_found".
const char* ToString(RelocalizationStatus status);

/// Stage timings of one Relocalize call, milliseconds.
struct RelocalizationTimings {
  double points_ms = 0;   ///< ORB, BoW, matching and PnP, all cameras
  double metric_ms = 0;   ///< of which PnP (metric point guesses)
  double objects_ms = 0;  ///< P3P, scoring and refinement, all cameras
  double merge_ms = 0;
  double total_ms = 0;
};

/// The answer to one query.
struct Relocalization {
  RelocalizationStatus status = RelocalizationStatus::kNotFound;
  std::string reason;              ///< "found N guesses", or why not
  std::vector<PoseGuess> guesses;  ///< the merged list, best first, at most top_k
  /// Each pipeline's own list across cameras (sorted, de-duplicated, at most top_k),
  /// before the merge: for reports and for robots that weigh the sources themselves.
  std::vector<PoseGuess> point_guesses, object_guesses;
  /// Per pipeline and camera, why it found nothing ("points (upward): too few features").
  std::vector<std::string> notes;
  /// Detections the object pipeline could use, over all cameras (confident, a valid
  /// box, a label the map holds; ObjectRelocalizer::CountUsable), also when too few for
  /// a pose; 0 when objects are not used.
  int usable_detections = 0;
  RelocalizationTimings timings;
};

/// The result as one line of JSON: status, reason, notes, usable detections, timings and
/// every list of guesses (pose as x y z qx qy qz qw, source, camera, score, matches, keyframe,
/// heading_known, views, credibility and agreement, covariance as 36 row-major numbers). What
/// `vireloc relocalize` prints.
std::string ToJson(const Relocalization& relocalization);

/// What the visual check (VisualCheckOptions) concluded about a pose.
enum class PoseCheckVerdict {
  kConsistent,    ///< a camera's images agree with the map at this pose, none disagrees
  kInconsistent,  ///< a camera's map points are not where the pose puts them
  kUnknown,       ///< no camera has enough map points in view to tell
};
/// "consistent", "inconsistent" or "unknown".
const char* ToString(PoseCheckVerdict verdict);

/// One camera's evidence: its best keyframe's counts.
struct CameraCheck {
  int camera_id = 0;
  PoseCheckVerdict verdict = PoseCheckVerdict::kUnknown;
  int keyframes = 0;              ///< nearby keyframes predicting enough points
  std::uint32_t keyframe_id = 0;  ///< the one judged (when any keyframe was near)
  int predicted_points = 0;       ///< its map points that should be in view
  int matched_points = 0;         ///< of which found their feature near their projection
};

/// The visual check of one pose.
struct PoseCheck {
  PoseCheckVerdict verdict = PoseCheckVerdict::kUnknown;
  std::vector<CameraCheck> cameras;  ///< in query order (past views' after the current's)
  double ms = 0;  ///< including ORB extraction (TryGuesses: extracted once, at its first check)
};

/// Whether a pose with this check may be believed on its own: consistent, or unknown
/// unless `refuse_unverified`. TryGuesses refuses the others, then arbitrates among the
/// places left (VisualCheckOptions::arbitrate).
bool Believable(const PoseCheck& check, const VisualCheckOptions& options);

/// One initial pose to hand to the LiDAR localizer, and the guess it comes from.
struct LocalizerSeed {
  Pose X_WB = Pose::Identity();
  int guess_index = 0;  ///< into Relocalization::guesses
};

/// The result of handing the guesses to the robot's LiDAR localizer.
struct VerifiedPose {
  /// As the localizer answered, except guess_index, which is the guess's (as below),
  /// not the seed's.
  PrimaryLocalization localization;
  /// The guess (index into Relocalization::guesses) the accepted seed came from; -1
  /// when nothing was accepted.
  int guess_index = -1;
  int seeds_given = 0;  ///< seeds handed over (upward guesses count once per heading)
  /// The visual check of the accepted pose; nullopt when nothing was accepted or no check
  /// ran (no query given, or VisualCheckOptions::enabled false).
  std::optional<PoseCheck> check;
  /// Poses the localizer accepted that were not believed, in the order they came (each
  /// time the localizer went on with the seeds after the accepted one). Without the
  /// check, the first accepted pose would have been the answer.
  struct Refusal {
    PrimaryLocalization localization;  ///< guess_index as in VerifiedPose
    PoseCheck check;
    /// "inconsistent", "unverified" (refuse_unverified), "ambiguous" (several places
    /// accepted and the images tell none clearly best), "outranked" (another accepted
    /// place fitted the images better).
    std::string reason;
  };
  std::vector<Refusal> refused;
  /// The localizer's first accepted pose, believed or not: what a robot without the
  /// check would have believed (guess_index as above); nullopt when it accepted none.
  std::optional<PrimaryLocalization> first_accepted;
};

/// Relocalization against one visual map (keyframes and object landmarks).
class Relocalizer {
 public:
  /// From a map in memory (its object section, if any, is decoded here). Fails on
  /// invalid options or a damaged object section.
  static Result<Relocalizer> Create(const RelocalizerOptions& options,
                                    std::shared_ptr<const VisualMap> map);
  /// From a map file written by Mapper::Save (or VisualMap::Save) with `vocabulary`.
  /// Errors name the file: missing, truncated, corrupted, another vocabulary.
  static Result<Relocalizer> Load(const RelocalizerOptions& options, const std::string& map_path,
                                  std::shared_ptr<const Vocabulary> vocabulary);

  /// Ranked guesses for one query. Errors only on invalid input (no camera, an empty
  /// image where points are used, a non-finite X_BC, an image whose size differs from
  /// its intrinsics); finding nothing is a result with status kNotFound and reasons.
  Result<Relocalization> Relocalize(const RelocalizationQuery& query) const;

  /// Multi-view relocalization: the robot looked around (turned in place) while lost.
  /// Every view is relocalized on its own; its guesses are moved to the base now through
  /// the odometry (a guess of unknown heading is dropped when the robot moved more than
  /// 0.1 m: its position now depends on the heading); each guess counts the views with a
  /// guess within `window` of it (PoseGuess::views), and guesses rank by that count, then
  /// by their rank within their own view: a place several views agree on beats one view's
  /// best look-alike. `point_guesses` and `object_guesses` are the current view's; notes
  /// and timings cover all views. With no past views this is Relocalize(now).
  Result<Relocalization> Relocalize(const RelocalizationQuery& now,
                                    const std::vector<PastView>& past) const;

  /// The seeds TryGuesses hands over, in order: one per guess of known heading, one per
  /// heading step of the window (its own heading first) for a guess of unknown heading.
  /// For robots that hand guesses to their localizer themselves.
  std::vector<LocalizerSeed> Seeds(const Relocalization& relocalization) const;

  /// The loop a lost robot runs: hands the guesses, best first, to `localizer` with the
  /// current scan (a guess of unknown heading becomes one seed per heading step of the
  /// window, its own heading first) and reports which guess, if any, was accepted. With
  /// `query` (the images the guesses came from) every accepted pose is checked against
  /// them first (VisualCheckOptions): an inconsistent one is refused and the localizer
  /// goes on with the next seed. Errors only when the localizer reports an invalid call
  /// or the query is invalid.
  /// With `past` views too, the check looks through all of them (each at the accepted pose
  /// moved back through the odometry): more directions, fewer poses nothing can judge.
  Result<VerifiedPose> TryGuesses(const Relocalization& relocalization,
                                  const PrimaryLocalizer& localizer, const LidarPoints& scan,
                                  const RelocalizationQuery* query = nullptr,
                                  const std::vector<PastView>* past = nullptr) const;

  /// The visual check of one pose against the query's images, whatever proposed it (the
  /// robot's own LiDAR localizer after a global search, say). Errors on an invalid query,
  /// a non-finite pose or a map without camera intrinsics for points.
  /// `past` views are checked too, their cameras pooled with the current ones.
  Result<PoseCheck> CheckPose(const RelocalizationQuery& query, const Pose& X_WB,
                              const std::vector<PastView>& past = {}) const;

  const RelocalizerOptions& options() const;
  /// The map's keyframes (shared, read-only).
  const VisualMap& visual_map() const;
  /// The map's object landmarks (empty for a point-only map).
  const ObjectMap& object_map() const;

  Relocalizer(Relocalizer&&) noexcept;
  Relocalizer& operator=(Relocalizer&&) noexcept;
  ~Relocalizer();

 private:
  struct Impl;
  explicit Relocalizer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace vireloc
