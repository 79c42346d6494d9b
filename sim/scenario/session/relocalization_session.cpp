#include "sim/scenario/session/relocalization_session.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <set>

#include "sim/common/stopwatch.hpp"
#include "sim/rig/lidar_points_from_scan.hpp"
#include "sim/rig/sensor_seeds.hpp"
#include "sim/scenario/session/camera_images.hpp"
#include "sim/scenario/session/detector_seed.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

// Relocalization frames get their own frame indices (independent sensor noise).
constexpr std::uint64_t kRelocalizationFrameBase = 10'000'000;
constexpr std::uint64_t kKidnapStream = 0x4B49'444EULL;  // "KIDN"
// Frame indices of the earlier views of a multi-view attempt: k views back.
constexpr std::uint64_t kPastViewFrameStride = 1'000'000;
// Seconds between attempts in the TUM files.
constexpr double kAttemptSpacingS = 1.0;

class AttemptRunner {
 public:
  explicit AttemptRunner(const RelocalizationContext& context) : context_(context) {}

  Status Init() {
    const ScenarioSpec& spec = *context_.spec;
    if (spec.features != FeatureMode::kPoints) {
      auto detector = SimulatedDetector::Create(spec.detector, *context_.world);
      if (!detector.ok()) return Status::Error(spec.file + ": detector: " + detector.message());
      detector_ = std::make_unique<SimulatedDetector>(std::move(*detector));
    }
    lidar_ = PrimaryLidarIndex(spec.primary_localizer.kind, context_.rig->config()).value_or(0);
    cameras_ = context_.rig->config().CameraInfos();
    const MappingOutput& mapping = *context_.mapping;
    last_known_X_WB_ =
        mapping.slam_poses_X_WB.empty() ? Pose::Identity() : mapping.slam_poses_X_WB.back();
    return Status::Ok();
  }

  Result<AttemptOutput> Run(int index, const Pose& X_WB_true) {
    const ScenarioSpec& spec = *context_.spec;
    AttemptOutput out;
    out.index = index;
    out.time_s = index * kAttemptSpacingS;
    out.X_WB_true = X_WB_true;
    out.X_MB_true = context_.mapping->map_frame.ToMap(X_WB_true);
    const std::uint64_t frame_index = kRelocalizationFrameBase + index;
    // The robot was put down here and its cameras have been running: their
    // auto-exposure has settled by the time it asks where it is.
    auto start = Clock::now();
    auto capture = context_.rig->CaptureSettled(X_WB_true, lighting_, spec.seed, frame_index);
    if (!capture.ok()) return capture.status();
    out.capture_ms = MsSince(start);
    // From here on only sensor data: images, detections, the scan.
    start = Clock::now();
    const RelocalizationQuery query =
        Query(*capture, frame_index, out.time_s, &out.visible_object_ids);
    const double detector_ms = MsSince(start);
    if (context_.recorder) {
      const RecordedInstant instant{out.time_s,    index,          std::nullopt,    out.X_WB_true,
                                    out.X_MB_true, &query.cameras, &capture->lidars};
      if (Status recorded = context_.recorder->Record(instant); !recorded.ok()) return recorded;
    }
    // The robot turned in place between views, the last one here: it looked around
    // before asking (odometry: the turn, as its gyro measured it).
    std::vector<PastView> past;
    std::deque<RigCapture> past_captures;  // the images the past views point into
    for (int k = 1; k < spec.relocalization.view_count; ++k) {
      const Pose X_BnowBthen = PlanarPose(0, 0, -DegToRad(k * spec.relocalization.view_turn_deg));
      const std::uint64_t past_frame = frame_index + k * kPastViewFrameStride;
      auto earlier =
          context_.rig->CaptureSettled(X_WB_true * X_BnowBthen, lighting_, spec.seed, past_frame);
      if (!earlier.ok()) return earlier.status();
      past_captures.push_back(std::move(*earlier));
      std::vector<std::uint32_t> seen;
      past.push_back({Query(past_captures.back(), past_frame, out.time_s, &seen), X_BnowBthen});
    }
    auto found = context_.relocalizer->Relocalize(query, past);
    if (!found.ok()) return Status::Error("relocalizer: " + found.message());
    out.point_guesses = found->point_guesses;
    out.object_guesses = found->object_guesses;
    out.guesses = found->guesses;
    out.notes = found->notes;
    out.usable_detections = found->usable_detections;
    out.points_ms = found->timings.points_ms;
    out.objects_ms = detector_ms + found->timings.objects_ms;
    const LidarPoints scan = Scan(*capture);
    start = Clock::now();
    auto verified =
        context_.relocalizer->TryGuesses(*found, *context_.localizer, scan, &query, &past);
    if (!verified.ok()) return verified.status();
    out.final = verified->localization;
    out.final.guess_index = verified->guess_index;
    out.visual_check = spec.relocalizer.visual_check.enabled;
    out.final_check = verified->check;
    out.refused = verified->refused;
    out.first_accepted = verified->first_accepted;
    out.localizer_ms = MsSince(start);
    if (!past.empty()) {
      // The same attempt with the last view alone, for the single-view numbers beside.
      auto single = context_.relocalizer->Relocalize(query);
      if (!single.ok()) return Status::Error("relocalizer (single view): " + single.message());
      auto single_verified =
          context_.relocalizer->TryGuesses(*single, *context_.localizer, scan, &query);
      if (!single_verified.ok()) return single_verified.status();
      out.single_view = single_verified->localization;
    }
    if (spec.relocalization.kidnap_count) {
      auto baseline = context_.localizer->Localize({last_known_X_WB_, Pose::Identity()}, scan);
      if (!baseline.ok())
        return Status::Error("primary localizer (baseline): " + baseline.message());
      out.baseline = *baseline;
      if (context_.global_search) {
        start = Clock::now();
        auto global = context_.global_search->Localize(scan);
        if (!global.ok())
          return Status::Error("primary localizer (global search): " + global.message());
        out.baseline_global = *global;
        out.baseline_global_ms = MsSince(start);
        if (global->found && spec.relocalizer.visual_check.enabled) {
          auto check = context_.relocalizer->CheckPose(query, global->X_WB, past);
          if (!check.ok()) return Status::Error("visual check (global search): " + check.message());
          out.baseline_global_refused = !Believable(*check, spec.relocalizer.visual_check);
        }
      }
    }
    return out;
  }

  void SetLighting(const render::Lighting& lighting) { lighting_ = lighting; }

 private:
  // What the robot hands the SDK: each camera's image and, with objects, its detections.
  // `visible_ids` receives what the detector's trace saw (truth, for evaluation only).
  RelocalizationQuery Query(const RigCapture& capture, std::uint64_t frame_index, double time_s,
                            std::vector<std::uint32_t>* visible_ids) const {
    RelocalizationQuery query;
    query.timestamp_s = time_s;
    std::set<std::uint32_t> visible;
    for (const CameraCapture& camera : capture.cameras) {
      CameraImage view{cameras_[camera.camera_index], RgbView(camera.frame), std::nullopt};
      if (detector_) {
        std::vector<SimulatedDetectionTrace> trace;
        view.detections = detector_->Detect(
            camera.frame, context_.rig->config().cameras[camera.camera_index].Pinhole(),
            camera.camera_index, time_s,
            DetectorSeed(context_.spec->seed, frame_index, camera.camera_index), &trace);
        for (const SimulatedDetectionTrace& seen : trace) {
          if (seen.visible_px >= detector_->options().min_visible_px)
            visible.insert(seen.instance_id);
        }
      }
      query.cameras.push_back(std::move(view));
    }
    visible_ids->assign(visible.begin(), visible.end());
    return query;
  }

  LidarPoints Scan(const RigCapture& capture) const {
    for (const LidarCapture& lidar : capture.lidars) {
      if (lidar.lidar_index == lidar_) {
        return ToLidarPoints(lidar.scan, context_.rig->config().lidars[lidar_].X_BL, 0.0);
      }
    }
    return LidarPoints{};
  }

  const RelocalizationContext& context_;
  std::unique_ptr<SimulatedDetector> detector_;
  std::vector<CameraInfo> cameras_;
  int lidar_ = 0;
  Pose last_known_X_WB_ = Pose::Identity();
  render::Lighting lighting_;
};

Result<std::vector<Pose>> KidnapPoses(const ScenarioSpec& spec, const World& world,
                                      const Polyline2d& mapping_path_W) {
  const RelocalizationSpec& reloc = spec.relocalization;
  const int count = *reloc.kidnap_count;
  SeededRandom random(DeriveSeed(spec.seed, 0, kKidnapStream));
  // Spots are uniform over the free area (near the path, when limited to it).
  Eigen::Vector2d min_m = world.bounds().min_m, max_m = world.bounds().max_m;
  if (reloc.kidnap_max_path_distance_m && !mapping_path_W.empty()) {
    Eigen::Vector2d path_min = mapping_path_W[0], path_max = mapping_path_W[0];
    for (const Eigen::Vector2d& p : mapping_path_W) {
      path_min = path_min.cwiseMin(p);
      path_max = path_max.cwiseMax(p);
    }
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(*reloc.kidnap_max_path_distance_m);
    min_m = min_m.cwiseMax(path_min - margin);
    max_m = max_m.cwiseMin(path_max + margin);
  }
  const auto near_path = [&](double x, double y) {
    return !reloc.kidnap_max_path_distance_m ||
           DistanceToPath(mapping_path_W, {x, y}) <= *reloc.kidnap_max_path_distance_m;
  };
  std::vector<Pose> poses;
  const int max_tries = 1000 * count;
  for (int tries = 0; static_cast<int>(poses.size()) < count && tries < max_tries; ++tries) {
    const double x = min_m.x() + random.Uniform() * (max_m.x() - min_m.x());
    const double y = min_m.y() + random.Uniform() * (max_m.y() - min_m.y());
    const double yaw = (2.0 * random.Uniform() - 1.0) * M_PI;
    if (near_path(x, y) && world.IsFree(x, y, reloc.kidnap_clearance_m))
      poses.push_back(PlanarPose(x, y, yaw));
  }
  if (static_cast<int>(poses.size()) < count) {
    char message[256];
    if (reloc.kidnap_max_path_distance_m) {
      std::snprintf(message, sizeof(message),
                    ": relocalization.kidnap.max_path_distance_m = %g: found too few free spots "
                    "(clearance_m = %g) this close to the mapping path",
                    *reloc.kidnap_max_path_distance_m, reloc.kidnap_clearance_m);
    } else {
      std::snprintf(
          message, sizeof(message),
          ": relocalization.kidnap.clearance_m = %g: found too few free spots with this clearance",
          reloc.kidnap_clearance_m);
    }
    return Status::Error(spec.file + message);
  }
  return poses;
}

}  // namespace

Result<std::vector<Pose>> AttemptPoses(const ScenarioSpec& spec, const World& world,
                                       const Polyline2d& mapping_path_W) {
  if (spec.relocalization.kidnap_count) return KidnapPoses(spec, world, mapping_path_W);
  const double offset_m = *spec.relocalization.offset_m;
  std::vector<Pose> poses =
      SamplePosesAlong(OffsetPieces(mapping_path_W, offset_m), spec.relocalization.attempts);
  // A heading offset turns the robot about its own z axis: X_WB' = X_WB * Rz(offset).
  const double heading_offset_rad = spec.relocalization.heading_offset_deg * M_PI / 180.0;
  for (Pose& X_WB : poses) X_WB = X_WB * PlanarPose(0.0, 0.0, heading_offset_rad);
  const Bounds2d& world_bounds = world.bounds();
  const MapBounds bounds{world_bounds.min_m, world_bounds.max_m};
  const Status inside = CheckOffsetPathInsideMap(
      spec.file, offset_m, poses, bounds,
      [&world](double x_m, double y_m, double radius_m) {
        return world.IsFree(x_m, y_m, radius_m);
      },
      0.1);
  if (!inside.ok()) return inside;
  return poses;
}

Result<std::vector<AttemptOutput>> RunRelocalizationSession(
    const RelocalizationContext& context, const std::vector<Pose>& attempt_poses_X_WB) {
  AttemptRunner runner(context);
  const Status ready = runner.Init();
  if (!ready.ok()) return ready;
  runner.SetLighting(context.world->Lighting(context.spec->relocalization.lighting));
  std::vector<AttemptOutput> outputs;
  for (std::size_t i = 0; i < attempt_poses_X_WB.size(); ++i) {
    const Status in_time = context.deadline.Check("attempt " + std::to_string(i + 1) + " of " +
                                                  std::to_string(attempt_poses_X_WB.size()));
    if (!in_time.ok()) return in_time;
    auto attempt = runner.Run(static_cast<int>(i), attempt_poses_X_WB[i]);
    if (!attempt.ok()) return attempt.status();
    outputs.push_back(std::move(*attempt));
    if (context.progress) {
      context.progress("relocalization", static_cast<int>(i + 1),
                       static_cast<int>(attempt_poses_X_WB.size()));
    }
  }
  return outputs;
}

}  // namespace vireloc::sim
