// Object-feature benchmarks (issue 4): relocalization time for 6, 9 and 12 detections
// against a 30-object map with 6 labels (target: object_reloc_ms_9 <= 10 ms on one
// core), scored hypotheses per second, the time to reconstruct one ellipsoid, and a
// ground robot's relocalization from two detections (planar_base).
// Baseline in the same run: the relocalizer without the depth/pair pruning and the
// triple cap and early stop (every label-consistent triple goes to P3P).
#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "objects/ellipsoid_refiner.hpp"
#include "objects/sphere_initializer.hpp"
#include "vireloc/object_relocalizer.hpp"

namespace vireloc {
namespace {

CameraIntrinsics Intrinsics() {
  CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 480;
  k.fx_px = k.fy_px = 500;
  k.cx_px = 319.5;
  k.cy_px = 239.5;
  return k;
}

CameraInfo Camera() {
  CameraInfo c;
  c.intrinsics = Intrinsics();
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitY();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitX();
  c.X_BC.linear() = R;
  c.X_BC.translation() = Eigen::Vector3d(0.1, 0, 1.0);
  return c;
}

// 30 objects, 6 labels, spread over a 12 x 10 m hall in front of the query camera.
ObjectMap ThirtyObjectMap(std::mt19937_64& rng) {
  const char* labels[] = {"chair", "table", "plant", "monitor", "cabinet", "lamp"};
  std::uniform_real_distribution<double> x(2.5, 12.0), y(-5.0, 5.0), z(0.3, 1.6),
      axis(0.15, 0.5), yaw(-3.14, 3.14);
  ObjectMap map;
  for (int i = 0; i < 30; ++i) {
    MapObject o;
    o.id = i;
    o.label = labels[i % 6];
    o.ellipsoid.center_W = Eigen::Vector3d(x(rng), y(rng), z(rng));
    o.ellipsoid.semi_axes_m = Eigen::Vector3d(axis(rng), axis(rng), axis(rng));
    o.ellipsoid.R_WO = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    o.observation_count = 20;
    (void)map.Add(o);
  }
  return map;
}

std::vector<Detection> Detections(const ObjectMap& map, const CameraInfo& camera,
                                  const Pose& X_WB, int count, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<Detection> out;
  for (const MapObject& o : map.objects()) {
    const auto p = ProjectEllipsoid(o.ellipsoid, camera.intrinsics, X_WB * camera.X_BC);
    if (!p.ok()) continue;
    BoxPx b = p->box;
    b.x_min_px += noise(rng);
    b.x_max_px += noise(rng);
    b.y_min_px += noise(rng);
    b.y_max_px += noise(rng);
    b = ClipToImage(b, 640, 480);
    if (b.width_px() < 10 || b.height_px() < 10) continue;
    out.push_back(Detection{o.label, b, 0.9, 0, 0.0});
    if (static_cast<int>(out.size()) == count) break;
  }
  return out;
}

void BenchRelocalization(const ObjectMap& map, bool with_baseline, std::mt19937_64& rng) {
  const CameraInfo camera = Camera();
  const Pose X_WB = PlanarPose(0.0, 0.0, 0.0);
  auto pruned = ObjectRelocalizer::Create(map);
  ObjectRelocalizerOptions exhaustive_options;
  exhaustive_options.depth_tolerance = 0.999;
  exhaustive_options.max_depth_m = 1e6;
  exhaustive_options.max_triples = 1 << 30;
  exhaustive_options.good_score = 0.0;  // no early stop
  auto exhaustive = ObjectRelocalizer::Create(map, exhaustive_options);
  for (int n : {6, 9, 12}) {
    const auto detections = Detections(map, camera, X_WB, n, rng);
    if (static_cast<int>(detections.size()) < n) {
      std::fprintf(stderr, "objects_bench: only %zu detections visible for n=%d\n",
                   detections.size(), n);
      continue;
    }
    ObjectRelocalization last;
    const double ms = bench::MedianMs(15, [&] { last = *(*pruned)->Relocalize(camera, detections); });
    const double error_m = last.hypotheses.empty()
                               ? -1.0
                               : (last.hypotheses[0].X_WB.translation() - X_WB.translation()).norm();
    ObjectRelocalization base;
    const double base_ms = with_baseline ? bench::MedianMs(3, [&] {
      base = *(*exhaustive)->Relocalize(camera, detections);
    }) : -1.0;
    char extra[512];
    std::snprintf(extra, sizeof(extra),
                  "\"unit\": \"ms\", \"detections\": %d, \"feasible_triples\": %d, \"p3p_calls\": %d, \"poses_scored\": %d, "
                  "\"best_error_m\": %.4f, \"best_score\": %.3f, \"best_inliers\": %d, \"scored_per_s\": %.0f, \"baseline_exhaustive_ms\": %.3f, "
                  "\"baseline_p3p_calls\": %d",
                  n, last.triples_feasible, last.triples_tried, last.poses_scored, error_m,
                  last.hypotheses.empty() ? 1.0 : last.hypotheses[0].score,
                  last.hypotheses.empty() ? 0 : last.hypotheses[0].inlier_count,
                  last.poses_scored / (ms * 1e-3), base_ms, base.triples_tried);
    bench::PrintJson("object_reloc_ms_" + std::to_string(n), ms, extra);
    if (n == 9) {
      bench::PrintJson("object_reloc_scored_hypotheses_per_s", last.poses_scored / (ms * 1e-3),
                       "\"unit\": \"1/s\", \"detections\": 9");
    }
  }
}

// A ground robot seeing two objects (ObjectRelocalizerOptions::planar_base): every
// label-consistent pair against the 30-object map is solved on the floor.
void BenchPlanarPair(const ObjectMap& map, std::mt19937_64& rng) {
  const CameraInfo camera = Camera();
  const Pose X_WB = PlanarPose(0.0, 0.0, 0.0);
  ObjectRelocalizerOptions planar_options;
  planar_options.planar_base = true;
  auto planar = ObjectRelocalizer::Create(map, planar_options);
  // Two of distinct labels, farthest off the horizon: level bearings carry no range.
  std::vector<Detection> seen = Detections(map, camera, X_WB, 12, rng);
  const double cy_px = camera.intrinsics.cy_px;
  std::stable_sort(seen.begin(), seen.end(), [&](const Detection& a, const Detection& b) {
    return std::abs(a.box.center_y_px() - cy_px) > std::abs(b.box.center_y_px() - cy_px);
  });
  std::vector<Detection> two;
  for (const Detection& d : seen) {
    if (two.empty() || (two.size() == 1 && d.label != two[0].label)) two.push_back(d);
  }
  if (!planar.ok() || two.size() < 2) {
    std::fprintf(stderr,
                 "objects_bench: no two detections of distinct labels for the planar pair\n");
    return;
  }
  ObjectRelocalization last;
  const double ms = bench::MedianMs(15, [&] { last = *(*planar)->Relocalize(camera, two); });
  double nearest_m = -1.0;
  for (const ObjectPoseHypothesis& h : last.hypotheses) {
    const double e = (h.X_WB.translation() - X_WB.translation()).norm();
    if (nearest_m < 0 || e < nearest_m) nearest_m = e;
  }
  char extra[256];
  std::snprintf(extra, sizeof(extra),
                "\"unit\": \"ms\", \"detections\": 2, \"pairs_solved\": %d, \"poses_scored\": %d, "
                "\"hypotheses\": %zu, \"nearest_hypothesis_error_m\": %.4f",
                last.pairs_tried, last.poses_scored, last.hypotheses.size(), nearest_m);
  bench::PrintJson("object_reloc_planar_pair_ms", ms, extra);
}

void BenchEllipsoidRefine(const ObjectMap& map, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 2.0);
  const Ellipsoid& truth = map.objects()[0].ellipsoid;
  std::vector<internal::ObjectObservation> views;
  for (int i = 0; i < 30; ++i) {
    const double bearing = -0.8 + 1.6 * i / 29.0;
    internal::ObjectObservation v;
    v.intrinsics = Intrinsics();
    const Eigen::Vector3d eye =
        truth.center_W + Eigen::Vector3d(-3.0 * std::cos(bearing), 3.0 * std::sin(bearing), 0.5);
    const Eigen::Vector3d z = (truth.center_W - eye).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    v.X_WC.linear().col(0) = x;
    v.X_WC.linear().col(1) = z.cross(x);
    v.X_WC.linear().col(2) = z;
    v.X_WC.translation() = eye;
    BoxPx b = ProjectEllipsoid(truth, v.intrinsics, v.X_WC)->box;
    b.x_min_px += noise(rng);
    b.x_max_px += noise(rng);
    b.y_min_px += noise(rng);
    b.y_max_px += noise(rng);
    v.box = b;
    views.push_back(v);
  }
  Ellipsoid result;
  const double init_ms = bench::MedianMs(51, [&] {
    result = *internal::InitializeSphere(views, internal::SphereInitOptions{});
  });
  const Ellipsoid sphere = result;
  // What the mapper runs (both silhouette models, the better kept), and each alone.
  const auto refine_ms_with = [&](internal::SilhouetteModel model, int* iterations) {
    internal::EllipsoidRefineOptions options;
    options.silhouette = model;
    internal::EllipsoidRefineSummary summary;
    const double ms = bench::MedianMs(
        51, [&] { result = *internal::RefineEllipsoid(sphere, views, options, &summary); });
    *iterations = summary.iterations;
    return ms;
  };
  int round_iterations = 0, cuboid_iterations = 0, auto_iterations = 0;
  const double round_ms = refine_ms_with(internal::SilhouetteModel::kEllipsoid, &round_iterations);
  const double cuboid_ms = refine_ms_with(internal::SilhouetteModel::kCuboid, &cuboid_iterations);
  const double refine_ms = refine_ms_with(internal::SilhouetteModel::kAuto, &auto_iterations);
  char extra[384];
  std::snprintf(
      extra, sizeof(extra),
      "\"unit\": \"ms\", \"views\": 30, \"sphere_init_ms\": %.4f, \"centre_error_m\": %.4f, "
      "\"ellipsoid_silhouette_ms\": %.4f, \"ellipsoid_iterations\": %d, \"cuboid_silhouette_ms\": "
      "%.4f, "
      "\"cuboid_iterations\": %d",
      init_ms, (result.center_W - truth.center_W).norm(), round_ms, round_iterations, cuboid_ms,
      cuboid_iterations);
  bench::PrintJson("ellipsoid_refine_ms", refine_ms, extra);
}

}  // namespace
}  // namespace vireloc

// --no-baseline skips the (slow) exhaustive baseline, for profiling.
int main(int argc, char** argv) {
  const bool with_baseline = !(argc > 1 && std::string(argv[1]) == "--no-baseline");
  std::mt19937_64 rng(2024);
  const vireloc::ObjectMap map = vireloc::ThirtyObjectMap(rng);
  std::fprintf(stderr, "objects_bench: relocalization against %zu objects\n", map.size());
  vireloc::BenchRelocalization(map, with_baseline, rng);
  vireloc::BenchEllipsoidRefine(map, rng);
  vireloc::BenchPlanarPair(map, rng);  // last: the others' random draws stay as they were
  return 0;
}
