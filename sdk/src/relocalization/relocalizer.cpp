// The Relocalizer: both pipelines per camera, their ranked lists, the merge, and the
// loop over the primary localizer. The rules are stated in relocalizer.hpp.
#include "vireloc/relocalizer.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "common/camera_checks.hpp"
#include "common/stopwatch.hpp"
#include "points/point_landmarks.hpp"
#include "relocalization/alias_arbitration.hpp"
#include "relocalization/guess_credibility.hpp"
#include "relocalization/guess_merge.hpp"
#include "relocalization/heading_seeds.hpp"
#include "relocalization/metric_point_guesses.hpp"
#include "relocalization/view_fusion.hpp"
#include "relocalization/visual_pose_check.hpp"
#include "vireloc/object_map_section.hpp"
#include "vireloc/units.hpp"

namespace vireloc {
namespace {

using internal::Clock;
using internal::MsSince;

std::string Field(const std::string& name, double value, const std::string& rule) {
  char text[64];
  std::snprintf(text, sizeof(text), "%g", value);
  return "relocalizer." + name + " = " + text + ": " + rule;
}

Status ValidateUncertainty(const GuessUncertainty& u) {
  const std::pair<const char*, double> sigmas[] = {
      {"point_position_sigma_m", u.point_position_sigma_m},
      {"point_yaw_sigma_deg", u.point_yaw_sigma_deg},
      {"object_position_sigma_m", u.object_position_sigma_m},
      {"object_yaw_sigma_deg", u.object_yaw_sigma_deg},
      {"z_sigma_m", u.z_sigma_m},
      {"roll_pitch_sigma_deg", u.roll_pitch_sigma_deg}};
  for (const auto& [name, value] : sigmas) {
    if (!(value > 0) || !std::isfinite(value)) {
      return Status::Error(
          Field(std::string("uncertainty.") + name, value, "must be finite and > 0"));
    }
  }
  return Status::Ok();
}

Status ValidateMetricPoints(const MetricPointOptions& o) {
  if (o.min_inliers < 5)
    return Status::Error(Field("metric_points.min_inliers", o.min_inliers, "must be >= 5"));
  if (!(o.max_reprojection_px > 0) || !std::isfinite(o.max_reprojection_px)) {
    return Status::Error(Field("metric_points.max_reprojection_px", o.max_reprojection_px,
                               "must be finite and > 0"));
  }
  if (!(o.max_tilt_deg > 0 && o.max_tilt_deg <= 90))
    return Status::Error(Field("metric_points.max_tilt_deg", o.max_tilt_deg, "must be in (0, 90]"));
  if (!(o.max_height_offset_m > 0) || !std::isfinite(o.max_height_offset_m)) {
    return Status::Error(Field("metric_points.max_height_offset_m", o.max_height_offset_m,
                               "must be finite and > 0"));
  }
  return Status::Ok();
}

Status ValidateVisualCheck(const VisualCheckOptions& o) {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(o.max_keyframe_distance_m)) {
    return Status::Error(Field("visual_check.max_keyframe_distance_m", o.max_keyframe_distance_m,
                               "must be finite and > 0"));
  }
  if (!(o.max_axis_angle_deg > 0 && o.max_axis_angle_deg <= 180)) {
    return Status::Error(
        Field("visual_check.max_axis_angle_deg", o.max_axis_angle_deg, "must be in (0, 180]"));
  }
  if (o.max_keyframes < 1)
    return Status::Error(Field("visual_check.max_keyframes", o.max_keyframes, "must be >= 1"));
  if (!positive(o.search_radius_px)) {
    return Status::Error(
        Field("visual_check.search_radius_px", o.search_radius_px, "must be finite and > 0"));
  }
  if (o.max_hamming_distance < 1 || o.max_hamming_distance > 256) {
    return Status::Error(
        Field("visual_check.max_hamming_distance", o.max_hamming_distance, "must be in [1, 256]"));
  }
  if (o.min_predicted_points < 1) {
    return Status::Error(
        Field("visual_check.min_predicted_points", o.min_predicted_points, "must be >= 1"));
  }
  if (!(o.min_matched_fraction > 0 && o.min_matched_fraction <= 1)) {
    return Status::Error(
        Field("visual_check.min_matched_fraction", o.min_matched_fraction, "must be in (0, 1]"));
  }
  return Status::Ok();
}

// Covariance in (x, y, z, roll, pitch, yaw) of geometry_msgs/PoseWithCovariance.
Eigen::Matrix<double, 6, 6> GuessCovariance(const GuessUncertainty& u, GuessSource source,
                                            bool heading_known) {
  const bool points = source == GuessSource::kPoints;
  const double position_m = points ? u.point_position_sigma_m : u.object_position_sigma_m;
  const double yaw_rad =
      heading_known ? DegToRad(points ? u.point_yaw_sigma_deg : u.object_yaw_sigma_deg) : kPi;
  const double roll_pitch_rad = DegToRad(u.roll_pitch_sigma_deg);
  Eigen::Matrix<double, 6, 1> sigma;
  sigma << position_m, position_m, u.z_sigma_m, roll_pitch_rad, roll_pitch_rad, yaw_rad;
  return sigma.cwiseAbs2().asDiagonal();
}

PoseGuess MakeGuess(const GuessUncertainty& uncertainty, GuessSource source, const Pose& X_WB,
                    const CameraImage& view, double score, int matches, bool heading_known) {
  PoseGuess guess;
  guess.X_WB = X_WB;
  guess.source = source;
  guess.camera_id = view.camera.camera_id;
  guess.score = score;
  guess.matches = matches;
  guess.heading_known = heading_known;
  guess.covariance = GuessCovariance(uncertainty, source, heading_known);
  return guess;
}

std::string Label(const CameraImage& view) {
  return view.camera.name.empty() ? "camera " + std::to_string(view.camera.camera_id)
                                  : view.camera.name;
}

}  // namespace

const char* ToString(GuessSource source) {
  return source == GuessSource::kPoints ? "points" : "objects";
}

const char* ToString(PoseCheckVerdict verdict) {
  switch (verdict) {
    case PoseCheckVerdict::kConsistent:
      return "consistent";
    case PoseCheckVerdict::kInconsistent:
      return "inconsistent";
    case PoseCheckVerdict::kUnknown:
      break;
  }
  return "unknown";
}

bool Believable(const PoseCheck& check, const VisualCheckOptions& options) {
  return check.verdict == PoseCheckVerdict::kConsistent ||
         (check.verdict == PoseCheckVerdict::kUnknown && !options.refuse_unverified);
}

const char* ToString(RelocalizationStatus status) {
  return status == RelocalizationStatus::kFound ? "found" : "not_found";
}

Status Validate(const RelocalizerOptions& options) {
  if (!options.use_points && !options.use_objects) {
    return Status::Error(
        "relocalizer.use_points, use_objects = false: at least one pipeline must be on");
  }
  if (options.top_k < 1) return Status::Error(Field("top_k", options.top_k, "must be >= 1"));
  if (!std::isfinite(options.object_trust_score)) {
    return Status::Error(Field("object_trust_score", options.object_trust_score, "must be finite"));
  }
  if (!(options.window.distance_m > 0) || !std::isfinite(options.window.distance_m)) {
    return Status::Error(
        Field("window.distance_m", options.window.distance_m, "must be finite and > 0"));
  }
  if (!(options.window.angle_deg > 0 && options.window.angle_deg <= 180)) {
    return Status::Error(
        Field("window.angle_deg", options.window.angle_deg, "must be in (0, 180]"));
  }
  if (!(options.upward_camera_min_elevation_deg >= 0 &&
        options.upward_camera_min_elevation_deg <= 90)) {
    return Status::Error(Field("upward_camera_min_elevation_deg",
                               options.upward_camera_min_elevation_deg, "must be in [0, 90]"));
  }
  if (Status s = ValidateUncertainty(options.uncertainty); !s.ok()) return s;
  if (Status s = ValidateMetricPoints(options.metric_points); !s.ok()) return s;
  if (Status s = ValidateVisualCheck(options.visual_check); !s.ok()) return s;
  for (int i = 0; i < kCredibilityFeatureCount; ++i) {
    if (!std::isfinite(options.credibility.model.weights[i]))
      return Status::Error(std::string("relocalizer.credibility.model.weights.") +
                           CredibilityFeatureNames()[i] + ": must be finite");
  }
  if (Status s = ValidatePointRelocalizerOptions(options.points); !s.ok()) {
    return Status::Error("relocalizer.points: " + s.message());
  }
  if (Status s = Validate(options.objects); !s.ok())
    return Status::Error("relocalizer.objects: " + s.message());
  return Status::Ok();
}

struct Relocalizer::Impl {
  RelocalizerOptions options;
  std::shared_ptr<const VisualMap> map;
  ObjectMap objects;
  internal::PointLandmarks landmarks;  // the map's points, for metric point guesses
  std::optional<PointRelocalizer> points;
  std::unique_ptr<ObjectRelocalizer> object_relocalizer;

  Status PointGuesses(const RelocalizationQuery& query, Relocalization* out) const;
  // The visual check's inputs: per view (now, then the past ones) and camera, the image's
  // ORB features (none where the check cannot use the camera: no pinhole model, no map
  // points). They do not depend on the pose, so TryGuesses extracts them once for all
  // the poses it checks.
  using CheckFeatures = std::vector<std::optional<OrbFeatures>>;
  struct CheckInputs {
    std::vector<CheckFeatures> views;
    double ms = 0;  // the extraction's
  };
  Result<CheckFeatures> ExtractCheckFeatures(const RelocalizationQuery& query) const;
  Result<CheckInputs> PrepareCheck(const RelocalizationQuery& query,
                                   const std::vector<PastView>& past) const;
  PoseCheck Check(const RelocalizationQuery& query, const std::vector<PastView>& past,
                  const CheckInputs& inputs, const Pose& X_WB) const;
  void ObjectGuesses(const RelocalizationQuery& query, Relocalization* out) const;
  // Where the map's keyframes are (x, y), now: a live map grows.
  std::vector<Eigen::Vector2d> KeyframePositions() const;
};

std::vector<Eigen::Vector2d> Relocalizer::Impl::KeyframePositions() const {
  std::vector<Eigen::Vector2d> positions;
  const std::size_t count = map->keyframe_count();
  positions.reserve(count);
  for (std::uint32_t id = 0; id < count; ++id) {
    if (auto info = map->keyframe(id); info.ok())
      positions.push_back(info->X_WB.translation().head<2>());
  }
  return positions;
}

Status Relocalizer::Impl::PointGuesses(const RelocalizationQuery& query,
                                       Relocalization* out) const {
  std::vector<PoseGuess> all;
  for (const CameraImage& view : query.cameras) {
    auto features = ExtractOrbFeatures(view.image, points->options().orb);
    if (!features.ok()) return Status::Error("points (" + Label(view) + "): " + features.message());
    auto result = points->RelocalizeFeatures(*features);
    if (!result.ok()) return Status::Error("points (" + Label(view) + "): " + result.message());
    if (result->status != PointRelocalizationStatus::kFound) {
      out->notes.push_back("points (" + Label(view) + "): " + result->reason);
    }
    const bool heading_known =
        !internal::IsUpwardCamera(view.camera.X_BC, options.upward_camera_min_elevation_deg);
    std::vector<PoseGuess> guesses;
    for (const PointGuess& found : result->guesses) {
      PoseGuess guess = MakeGuess(options.uncertainty, GuessSource::kPoints, found.X_WB, view,
                                  found.matches, found.matches, heading_known);
      guess.keyframe_id = found.keyframe_id;
      guesses.push_back(guess);
    }
    if (options.metric_points.enabled && internal::HasPinhole(view.camera.intrinsics)) {
      const auto metric_start = Clock::now();
      internal::MetricPointSolver(*map, landmarks, options.metric_points)
          .Solve(view, *features, result->guesses, &guesses);
      out->timings.metric_ms += MsSince(metric_start);
    }
    all.insert(all.end(), guesses.begin(), guesses.end());
  }
  out->point_guesses =
      internal::Deduplicate(internal::SortPointGuesses(std::move(all)), options.top_k);
  return Status::Ok();
}

// Too few detections for a pose is a note, not a failure.
void Relocalizer::Impl::ObjectGuesses(const RelocalizationQuery& query, Relocalization* out) const {
  std::vector<PoseGuess> all;
  for (const CameraImage& view : query.cameras) {
    if (!view.detections) {
      out->notes.push_back("objects (" + Label(view) + "): no detections given");
      continue;
    }
    out->usable_detections += object_relocalizer->CountUsable(*view.detections);
    auto result = object_relocalizer->Relocalize(view.camera, *view.detections);
    if (!result.ok()) {
      out->notes.push_back("objects (" + Label(view) + "): " + result.message());
      continue;
    }
    if (result->hypotheses.empty())
      out->notes.push_back("objects (" + Label(view) + "): " + result->note);
    for (const ObjectPoseHypothesis& hypothesis : result->hypotheses) {
      PoseGuess guess = MakeGuess(options.uncertainty, GuessSource::kObjects, hypothesis.X_WB, view,
                                  hypothesis.score, hypothesis.inlier_count, true);
      guess.metric = true;
      all.push_back(guess);
    }
  }
  out->object_guesses =
      internal::Deduplicate(internal::SortObjectGuesses(std::move(all)), options.top_k);
}

Result<Relocalizer> Relocalizer::Create(const RelocalizerOptions& options,
                                        std::shared_ptr<const VisualMap> map) {
  if (Status valid = Validate(options); !valid.ok()) return valid;
  if (!map) return Status::Error("relocalizer: no map");
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->map = map;
  auto objects = LoadObjectMap(*map);
  if (!objects.ok()) return objects.status();
  impl->objects = std::move(*objects);
  auto landmarks = internal::LoadPointLandmarks(*map);
  if (!landmarks.ok()) return landmarks.status();
  impl->landmarks = std::move(*landmarks);
  if (options.use_points) {
    auto points = PointRelocalizer::Create(map, options.points);
    if (!points.ok()) return Status::Error("relocalizer.points: " + points.message());
    impl->points.emplace(std::move(*points));
  }
  if (options.use_objects) {
    auto objects_relocalizer = ObjectRelocalizer::Create(impl->objects, options.objects);
    if (!objects_relocalizer.ok())
      return Status::Error("relocalizer.objects: " + objects_relocalizer.message());
    impl->object_relocalizer = std::move(*objects_relocalizer);
  }
  return Relocalizer(std::move(impl));
}

Result<Relocalizer> Relocalizer::Load(const RelocalizerOptions& options,
                                      const std::string& map_path,
                                      std::shared_ptr<const Vocabulary> vocabulary) {
  if (!vocabulary) return Status::Error(map_path + ": no vocabulary given");
  auto map = VisualMap::Load(map_path, std::move(vocabulary));
  if (!map.ok()) return map.status();  // VisualMap::Load names the file
  auto relocalizer = Create(options, std::make_shared<const VisualMap>(std::move(*map)));
  if (!relocalizer.ok()) return Status::Error(map_path + ": " + relocalizer.message());
  return relocalizer;
}

Result<Relocalization> Relocalizer::Relocalize(const RelocalizationQuery& query) const {
  const auto start = Clock::now();
  const RelocalizerOptions& options = impl_->options;
  if (query.cameras.empty()) return Status::Error("relocalization query: no camera");
  for (const CameraImage& view : query.cameras) {
    if (Status ok = internal::CheckCameraImage(view, options.use_points); !ok.ok())
      return Status::Error("relocalization query: " + ok.message());
  }
  Relocalization out;
  if (options.use_points) {
    const auto points_start = Clock::now();
    if (Status found = impl_->PointGuesses(query, &out); !found.ok()) return found;
    out.timings.points_ms = MsSince(points_start);
  }
  if (options.use_objects) {
    const auto objects_start = Clock::now();
    impl_->ObjectGuesses(query, &out);
    out.timings.objects_ms = MsSince(objects_start);
  }
  const auto merge_start = Clock::now();
  internal::AnnotateGuesses(&out.point_guesses, &out.object_guesses, impl_->KeyframePositions(),
                            options.window, options.credibility.model);
  // By credibility, the merge rule's order breaks ties within a place; the merge rule
  // alone otherwise.
  const int merged_k =
      options.credibility.order_guesses ? std::numeric_limits<int>::max() : options.top_k;
  out.guesses = !options.use_objects ? out.point_guesses
                : !options.use_points
                    ? out.object_guesses
                    : internal::MergeGuesses(out.point_guesses, out.object_guesses,
                                             options.object_trust_score, merged_k, options.window);
  if (options.credibility.order_guesses) {
    out.guesses = internal::Deduplicate(
        internal::OrderByPlaceCredibility(std::move(out.guesses), options.window), options.top_k);
  }
  out.timings.merge_ms = MsSince(merge_start);
  out.status = out.guesses.empty() ? RelocalizationStatus::kNotFound : RelocalizationStatus::kFound;
  if (out.guesses.empty()) {
    out.reason = "no guess";
    for (const std::string& note : out.notes) out.reason += "; " + note;
  } else {
    out.reason = "found " + std::to_string(out.guesses.size()) + " guesses (" +
                 std::to_string(out.point_guesses.size()) + " from points, " +
                 std::to_string(out.object_guesses.size()) + " from objects)";
  }
  out.timings.total_ms = MsSince(start);
  return out;
}

Result<Relocalization> Relocalizer::Relocalize(const RelocalizationQuery& now,
                                               const std::vector<PastView>& past) const {
  auto fused = Relocalize(now);
  if (!fused.ok() || past.empty()) return fused;
  std::vector<std::vector<PoseGuess>> per_view = {fused->guesses};
  for (std::size_t v = 0; v < past.size(); ++v) {
    const std::string view = "view " + std::to_string(v + 1) + " of the past ones";
    if (!past[v].X_BnowBthen.matrix().allFinite())
      return Status::Error(view + ": X_BnowBthen is not finite");
    auto found = Relocalize(past[v].query);
    if (!found.ok()) return Status::Error(view + ": " + found.message());
    std::vector<PoseGuess> moved;
    for (const PoseGuess& guess : found->guesses) {
      if (auto now_guess = internal::MoveToNow(guess, past[v].X_BnowBthen))
        moved.push_back(*now_guess);
    }
    per_view.push_back(std::move(moved));
    for (const std::string& note : found->notes) fused->notes.push_back(view + ": " + note);
    fused->usable_detections += found->usable_detections;
    RelocalizationTimings& t = fused->timings;
    t.points_ms += found->timings.points_ms;
    t.metric_ms += found->timings.metric_ms;
    t.objects_ms += found->timings.objects_ms;
    t.merge_ms += found->timings.merge_ms;
    t.total_ms += found->timings.total_ms;
  }
  const auto fuse_start = Clock::now();
  fused->guesses = internal::FuseViews(per_view, impl_->options.window, impl_->options.top_k,
                                       impl_->options.credibility);
  fused->timings.merge_ms += MsSince(fuse_start);
  fused->status =
      fused->guesses.empty() ? RelocalizationStatus::kNotFound : RelocalizationStatus::kFound;
  fused->reason = fused->guesses.empty()
                      ? "no guess in any of " + std::to_string(past.size() + 1) + " views"
                      : "found " + std::to_string(fused->guesses.size()) + " guesses over " +
                            std::to_string(past.size() + 1) + " views";
  return fused;
}

std::vector<LocalizerSeed> Relocalizer::Seeds(const Relocalization& relocalization) const {
  const internal::LocalizerSeeds seeds =
      internal::SeedsFromGuesses(relocalization.guesses, impl_->options.window.angle_deg);
  std::vector<LocalizerSeed> out;
  for (std::size_t i = 0; i < seeds.seeds_X_WB.size(); ++i)
    out.push_back({seeds.seeds_X_WB[i], seeds.guess_rank[i]});
  return out;
}

Result<Relocalizer::Impl::CheckFeatures> Relocalizer::Impl::ExtractCheckFeatures(
    const RelocalizationQuery& query) const {
  if (query.cameras.empty()) return Status::Error("visual check: no camera");
  const OrbOptions& orb = points ? points->options().orb : map->options().orb;
  CheckFeatures features;
  for (const CameraImage& view : query.cameras) {
    if (Status ok = internal::CheckCameraImage(view, true); !ok.ok())
      return Status::Error("visual check: " + ok.message());
    features.emplace_back();
    if (!internal::HasPinhole(view.camera.intrinsics) || landmarks.empty()) continue;
    auto extracted = ExtractOrbFeatures(view.image, orb);
    if (!extracted.ok())
      return Status::Error("visual check (" + Label(view) + "): " + extracted.message());
    features.back() = std::move(*extracted);
  }
  return features;
}

Result<Relocalizer::Impl::CheckInputs> Relocalizer::Impl::PrepareCheck(
    const RelocalizationQuery& query, const std::vector<PastView>& past) const {
  const auto start = Clock::now();
  CheckInputs inputs;
  auto now = ExtractCheckFeatures(query);
  if (!now.ok()) return now.status();
  inputs.views.push_back(std::move(*now));
  for (std::size_t v = 0; v < past.size(); ++v) {
    const std::string view = "visual check: past view " + std::to_string(v + 1);
    if (!past[v].X_BnowBthen.matrix().allFinite())
      return Status::Error(view + ": X_BnowBthen is not finite");
    auto then = ExtractCheckFeatures(past[v].query);
    if (!then.ok()) return Status::Error(view + ": " + then.message());
    inputs.views.push_back(std::move(*then));
  }
  inputs.ms = MsSince(start);
  return inputs;
}

PoseCheck Relocalizer::Impl::Check(const RelocalizationQuery& query,
                                   const std::vector<PastView>& past, const CheckInputs& inputs,
                                   const Pose& X_WB) const {
  const auto start = Clock::now();
  PoseCheck check;
  // View 0 is now, at X_WB; past view v at the accepted pose moved back by its odometry.
  for (std::size_t v = 0; v < inputs.views.size(); ++v) {
    const RelocalizationQuery& views_query = v == 0 ? query : past[v - 1].query;
    const Pose X_WBv = v == 0 ? X_WB : X_WB * past[v - 1].X_BnowBthen;
    for (std::size_t c = 0; c < views_query.cameras.size(); ++c) {
      const CameraImage& camera_view = views_query.cameras[c];
      const std::optional<OrbFeatures>& features = inputs.views[v][c];
      CameraCheck camera;
      camera.camera_id = camera_view.camera.camera_id;
      if (features) {
        camera = internal::CheckCameraPose(*map, landmarks, camera_view, *features, X_WBv,
                                           options.visual_check);
      }
      check.cameras.push_back(camera);
    }
  }
  check.verdict = internal::CombineCameraChecks(check.cameras, options.visual_check);
  check.ms = MsSince(start);
  return check;
}

Result<PoseCheck> Relocalizer::CheckPose(const RelocalizationQuery& query, const Pose& X_WB,
                                         const std::vector<PastView>& past) const {
  if (!X_WB.matrix().allFinite()) return Status::Error("visual check: the pose is not finite");
  auto inputs = impl_->PrepareCheck(query, past);
  if (!inputs.ok()) return inputs.status();
  PoseCheck check = impl_->Check(query, past, *inputs, X_WB);
  check.ms += inputs->ms;
  return check;
}

Result<VerifiedPose> Relocalizer::TryGuesses(const Relocalization& relocalization,
                                             const PrimaryLocalizer& localizer,
                                             const LidarPoints& scan,
                                             const RelocalizationQuery* query,
                                             const std::vector<PastView>* past) const {
  const std::vector<LocalizerSeed> seeds = Seeds(relocalization);
  const VisualCheckOptions& options = impl_->options.visual_check;
  const bool check = query && options.enabled;
  VerifiedPose out;
  out.seeds_given = static_cast<int>(seeds.size());
  // Every pose the localizer accepts, each round handing it the seeds after the last
  // accepted one: without the check the first is the answer; with it, every one is
  // checked, and with `arbitrate` all seeds are tried.
  std::vector<internal::CheckedAccept> accepts;
  PrimaryLocalization last;
  int guesses_tried = 0;
  const std::vector<PastView> no_past;
  const std::vector<PastView>& past_views = past ? *past : no_past;
  std::optional<Impl::CheckInputs> check_inputs;  // extracted at the first accept
  std::vector<std::size_t> remaining(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) remaining[i] = i;
  do {
    std::vector<Pose> seeds_X_WB;
    for (std::size_t i : remaining) seeds_X_WB.push_back(seeds[i].X_WB);
    auto localized = localizer.Localize(seeds_X_WB, scan);
    if (!localized.ok())
      return Status::Error("primary localizer " + localizer.Name() + ": " + localized.message());
    last = *localized;
    guesses_tried += localized->guesses_tried;
    const int round_seed = last.guess_index;
    if (!last.found || round_seed < 0 || round_seed >= static_cast<int>(seeds_X_WB.size())) break;
    internal::CheckedAccept accept{last, {}};
    accept.localization.guess_index = seeds[remaining[round_seed]].guess_index;
    if (!check) {
      accepts.push_back(accept);
      break;
    }
    if (!last.X_WB.matrix().allFinite())
      return Status::Error("visual check: the pose is not finite");
    double extraction_ms = 0;
    if (!check_inputs) {
      auto inputs = impl_->PrepareCheck(*query, past_views);
      if (!inputs.ok()) return inputs.status();
      check_inputs = std::move(*inputs);
      extraction_ms = check_inputs->ms;
    }
    accept.check = impl_->Check(*query, past_views, *check_inputs, last.X_WB);
    accept.check.ms += extraction_ms;
    accepts.push_back(std::move(accept));
    if (Believable(accepts.back().check, options) && !options.arbitrate) break;
    // On with the later seeds, except those at the pose just accepted: they would
    // converge to it again.
    std::vector<std::size_t> later;
    for (std::size_t r = static_cast<std::size_t>(round_seed) + 1; r < remaining.size(); ++r) {
      if (!internal::AtAcceptedPose(seeds[remaining[r]].X_WB, last.X_WB))
        later.push_back(remaining[r]);
    }
    remaining = std::move(later);
  } while (!remaining.empty());
  if (!accepts.empty()) out.first_accepted = accepts.front().localization;
  internal::Arbitration decided;
  if (!check) {
    decided.chosen = accepts.empty() ? -1 : 0;
  } else {
    decided = internal::Arbitrate(accepts, impl_->options.window, options);
  }
  for (const auto& [index, reason] : decided.set_aside) {
    out.refused.push_back({accepts[index].localization, accepts[index].check, reason});
  }
  if (decided.chosen >= 0) {
    out.localization = accepts[decided.chosen].localization;
    out.guess_index = out.localization.guess_index;
    if (check) out.check = accepts[decided.chosen].check;
  } else {
    out.localization = last;
    out.localization.found = false;
    out.localization.guess_index = -1;
    if (!accepts.empty()) {
      out.localization.reason =
          std::to_string(accepts.size()) + " accepted poses, none believed: " +
          (out.refused.empty() ? std::string("refused") : out.refused.front().reason);
    }
  }
  out.localization.guesses_tried = guesses_tried;
  return out;
}

const RelocalizerOptions& Relocalizer::options() const { return impl_->options; }
const VisualMap& Relocalizer::visual_map() const { return *impl_->map; }
const ObjectMap& Relocalizer::object_map() const { return impl_->objects; }

Relocalizer::Relocalizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Relocalizer::Relocalizer(Relocalizer&&) noexcept = default;
Relocalizer& Relocalizer::operator=(Relocalizer&&) noexcept = default;
Relocalizer::~Relocalizer() = default;

}  // namespace vireloc
