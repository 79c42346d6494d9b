// The whole Relocalizer as a robot calls it, on a map a simulated robot built: the
// office kidnap scenario (scenarios/office_kidnap.yaml: forward + upward cameras, points
// and objects) is mapped once by the scenario runner into a temporary folder, then every
// kidnap spot is captured (both cameras settled, the simulated detector's boxes) with
// three more views, the robot turned 90, 180 and 270 deg in place, for multi-view.
//
// Timed round-robin per spot (bench::InterleavedMedians), medians:
//  - the floor every query pays: ORB extraction of the cameras' images (the baseline);
//  - Relocalize, one view: total, and per stage from its own RelocalizationTimings
//    (points with PnP, of which PnP, objects, merge with the credibility ranking);
//  - Relocalize with 1, 2, 3 past views: the cost per added view;
//  - CheckPose at the top guess: the visual check of one accepted pose.
// Then, from one pass: how often the top guess lies within 0.5 m / 5 deg and within the
// localizer's window of the truth (in the SLAM's map frame) for the credibility ranking,
// the merge rule (CredibilityOptions::order_guesses false), metric point guesses alone,
// and four views fused; and the top guesses' mean credibility against that window share.
// One JSON object per line.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "sim/rig/rig_config.hpp"
#include "sim/rig/sensor_rig.hpp"
#include "sim/rig/simulated_detector.hpp"
#include "sim/scenario/evaluation/scenario_metrics.hpp"
#include "sim/scenario/scenario_runner.hpp"
#include "sim/scenario/session/camera_images.hpp"
#include "sim/scenario/session/detector_seed.hpp"
#include "sim/scenario/session/relocalization_session.hpp"
#include "sim/scenario/spec/scenario_loader.hpp"
#include "sim/world/world.hpp"
#include "vireloc/orb_features.hpp"
#include "vireloc/units.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vireloc;

constexpr int kViews = 4;                         // the current view and three past ones
constexpr double kTurnDeg = 90.0;                 // between views
constexpr int kRoundsPerSpot = 2;                 // each spot timed this often
constexpr std::uint64_t kFrameBase = 20'000'000;  // apart from the run's own frames

template <typename T>
T OrDie(Result<T> result, const char* what) {
  if (!result.ok()) {
    std::fprintf(stderr, "sim_relocalizer_bench: %s: %s\n", what, result.message().c_str());
    std::exit(1);
  }
  return std::move(result).value();
}

// The images of one spot's views and the queries pointing into them.
struct Spot {
  Pose X_MB_true = Pose::Identity();      // evaluation only
  std::vector<sim::RigCapture> captures;  // [0] now, [k] turned k x 90 deg back
  RelocalizationQuery now;
  std::vector<PastView> past;
};

RelocalizationQuery QueryOf(const sim::RigCapture& capture, const sim::SensorRig& rig,
                            const sim::SimulatedDetector& detector, std::uint64_t seed,
                            std::uint64_t frame) {
  RelocalizationQuery query;
  const std::vector<CameraInfo> cameras = rig.config().CameraInfos();
  for (const sim::CameraCapture& camera : capture.cameras) {
    CameraImage view{cameras[camera.camera_index], sim::RgbView(camera.frame), std::nullopt};
    view.detections = detector.Detect(
        camera.frame, rig.config().cameras[camera.camera_index].Pinhole(), camera.camera_index, 0.0,
        sim::DetectorSeed(seed, frame, camera.camera_index));
    query.cameras.push_back(std::move(view));
  }
  return query;
}

std::vector<Spot> CaptureSpots(const sim::ScenarioSpec& spec, const sim::World& world,
                               const sim::RunResult& run) {
  auto rig_config = OrDie(sim::LoadRigConfig(spec.rig_file), "rig");
  sim::SensorRig rig = OrDie(sim::SensorRig::Create(rig_config, world.geometry()), "sensor rig");
  const auto detector = OrDie(sim::SimulatedDetector::Create(spec.detector, world), "detector");
  const render::Lighting lighting = world.Lighting(spec.relocalization.lighting);
  const auto poses = OrDie(sim::AttemptPoses(spec, world, run.mapping_path_W), "kidnap spots");
  std::vector<Spot> spots(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Spot& spot = spots[i];
    spot.X_MB_true = run.attempts.at(i).X_MB_true;
    for (int k = 0; k < kViews; ++k) {
      const std::uint64_t frame = kFrameBase + i * kViews + k;
      spot.captures.push_back(
          OrDie(rig.CaptureSettled(poses[i] * PlanarPose(0, 0, -DegToRad(k * kTurnDeg)), lighting,
                                   spec.seed, frame),
                "capture"));
    }
    for (int k = 0; k < kViews; ++k) {
      RelocalizationQuery query =
          QueryOf(spot.captures[k], rig, detector, spec.seed, kFrameBase + i * kViews + k);
      if (k == 0)
        spot.now = std::move(query);
      else
        spot.past.push_back({std::move(query), PlanarPose(0, 0, -DegToRad(k * kTurnDeg))});
    }
  }
  return spots;
}

// Share of spots whose top guess lies within 0.5 m / 5 deg, and within the window.
struct TopScore {
  int spots = 0, within_half_metre = 0, within_window = 0;
  double credibility_sum = 0;
  void Add(const std::vector<PoseGuess>& guesses, const Pose& X_MB_true,
           const LocalizerWindow& window) {
    ++spots;
    if (guesses.empty()) return;
    const sim::PoseError error = sim::ComparePoses(X_MB_true, guesses.front().X_WB);
    within_half_metre += error.within(0.5, 5.0);
    within_window += error.position_m <= window.distance_m &&
                     (!guesses.front().heading_known || error.angle_deg <= window.angle_deg);
    credibility_sum += guesses.front().credibility;
  }
  std::string Json() const {
    char text[200];
    std::snprintf(text, sizeof text,
                  "{\"top_within_0_5m_5deg\": %.3f, \"top_within_window\": %.3f, "
                  "\"top_mean_credibility\": %.3f}",
                  double(within_half_metre) / spots, double(within_window) / spots,
                  credibility_sum / spots);
    return text;
  }
};

std::vector<PastView> FirstPast(const Spot& spot, int count) {
  return {spot.past.begin(), spot.past.begin() + count};
}

}  // namespace

int main() {
  const std::string source = VIRELOC_SOURCE_DIR;
  auto spec = OrDie(sim::LoadScenario(source + "/scenarios/office_kidnap.yaml"), "scenario");
  const fs::path out =
      fs::temp_directory_path() / ("vireloc_relocalizer_bench_" + std::to_string(::getpid()));
  std::fprintf(stderr, "sim_relocalizer_bench: mapping %s into %s\n", spec.name.c_str(),
               out.c_str());
  const sim::RunResult run = OrDie(sim::RunScenario(spec, {out.string(), "", nullptr, {}}), "run");
  const auto world = OrDie(sim::World::Load(spec.scene_file), "scene");
  auto vocabulary =
      std::make_shared<const Vocabulary>(OrDie(LoadDefaultVocabulary(), "vocabulary"));
  const Relocalizer relocalizer =
      OrDie(sim::LoadRelocalizer(spec, out.string(), vocabulary), "map");
  sim::ScenarioSpec by_merge_rule = spec;
  by_merge_rule.relocalizer.credibility.order_guesses = false;
  const Relocalizer merge_rule =
      OrDie(sim::LoadRelocalizer(by_merge_rule, out.string(), vocabulary), "map");
  std::fprintf(stderr, "sim_relocalizer_bench: capturing %d spots x %d views\n",
               static_cast<int>(run.attempts.size()), kViews);
  const std::vector<Spot> spots = CaptureSpots(spec, world, run);
  const OrbOptions orb = spec.relocalizer.points.orb;
  const auto spot_of = [&](int round) -> const Spot& { return spots[round % spots.size()]; };

  // Stage timings of the one-view calls, collected as they run.
  std::vector<double> points_ms, metric_ms, objects_ms, merge_ms;
  const int rounds = kRoundsPerSpot * static_cast<int>(spots.size());
  std::vector<std::function<void(int)>> contenders = {
      [&](int r) {
        for (const CameraImage& camera : spot_of(r).now.cameras)
          (void)ExtractOrbFeatures(camera.image, orb);
      },
      [&](int r) {
        const Relocalization found = OrDie(relocalizer.Relocalize(spot_of(r).now), "relocalize");
        points_ms.push_back(found.timings.points_ms);
        metric_ms.push_back(found.timings.metric_ms);
        objects_ms.push_back(found.timings.objects_ms);
        merge_ms.push_back(found.timings.merge_ms);
      }};
  for (int past = 1; past < kViews; ++past) {
    contenders.push_back([&, past](int r) {
      (void)OrDie(relocalizer.Relocalize(spot_of(r).now, FirstPast(spot_of(r), past)), "views");
    });
  }
  contenders.push_back([&](int r) {
    const Relocalization found = OrDie(relocalizer.Relocalize(spot_of(r).now), "relocalize");
    if (!found.guesses.empty())
      (void)OrDie(relocalizer.CheckPose(spot_of(r).now, found.guesses.front().X_WB), "check");
  });
  const std::vector<bench::Timing> t = bench::InterleavedMedians(rounds, contenders);
  const double one_view_ms = t[1].wall_ms;
  const double check_ms = t.back().wall_ms - one_view_ms;  // the last contender relocalizes first

  char extra[600];
  std::snprintf(extra, sizeof extra,
                "\"scenario\": \"%s\", \"spots\": %d, \"cameras\": %d, \"top_k\": %d, "
                "\"orb_floor_ms\": %.2f, \"over_orb_floor\": %.2f, \"cpu_ms\": %.2f, "
                "\"median_stage_ms\": {\"points\": %.2f, \"metric\": %.2f, \"objects\": %.2f, "
                "\"merge\": %.3f}",
                spec.name.c_str(), static_cast<int>(spots.size()),
                static_cast<int>(spots.front().now.cameras.size()), spec.relocalizer.top_k,
                t[0].wall_ms, one_view_ms / t[0].wall_ms, t[1].cpu_ms, bench::Median(points_ms),
                bench::Median(metric_ms), bench::Median(objects_ms), bench::Median(merge_ms));
  bench::PrintJson("relocalize_one_view_ms", one_view_ms, extra);
  std::string views = "\"views_ms\": [" + std::to_string(one_view_ms);
  for (int past = 1; past < kViews; ++past) views += ", " + std::to_string(t[1 + past].wall_ms);
  const double per_view_ms = (t[kViews].wall_ms - one_view_ms) / (kViews - 1);
  views += "], \"per_added_view_over_one_view\": " + std::to_string(per_view_ms / one_view_ms);
  bench::PrintJson("relocalize_per_added_view_ms", per_view_ms, views);
  bench::PrintJson("visual_check_ms", check_ms,
                   "\"over_one_view\": " + std::to_string(check_ms / one_view_ms));

  // What the rankings put first, one pass over the spots.
  TopScore by_credibility, by_merge, metric_only, fused;
  const LocalizerWindow& window = spec.relocalizer.window;
  for (const Spot& spot : spots) {
    const Relocalization found = OrDie(relocalizer.Relocalize(spot.now), "relocalize");
    by_credibility.Add(found.guesses, spot.X_MB_true, window);
    by_merge.Add(OrDie(merge_rule.Relocalize(spot.now), "relocalize").guesses, spot.X_MB_true,
                 window);
    std::vector<PoseGuess> metric;
    for (const PoseGuess& guess : found.point_guesses)
      if (guess.metric) metric.push_back(guess);
    metric_only.Add(metric, spot.X_MB_true, window);
    fused.Add(OrDie(relocalizer.Relocalize(spot.now, spot.past), "views").guesses, spot.X_MB_true,
              window);
  }
  bench::PrintJson(
      "top_guess_within_0_5m_5deg", double(by_credibility.within_half_metre) / spots.size(),
      "\"credibility_ranking\": " + by_credibility.Json() + ", \"merge_rule\": " + by_merge.Json() +
          ", \"metric_point_guesses_alone\": " + metric_only.Json() +
          ", \"four_views_fused\": " + fused.Json());
  fs::remove_all(out);
  return 0;
}
