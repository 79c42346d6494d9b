// Map points and metric poses on synthetic geometry: features of known 3D points seen
// from two SLAM poses triangulate to those points, and a third camera's view of them
// gives its pose by PnP, also with wrong matches mixed in; a tilted solution is refused.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <random>

#include "../objects/synthetic_objects.hpp"
#include "common/pixel_undistortion.hpp"
#include "points/keyframe_resection.hpp"
#include "points/landmark_triangulation.hpp"
#include "points/metric_point_pose.hpp"
#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

struct SyntheticScene {
  std::vector<Eigen::Vector3d> points_W;
  std::vector<OrbDescriptor> descriptors;  // one per point, random
};

// Points on the walls of a 10 x 6 m room, 0.2-2.5 m high.
SyntheticScene MakeScene(int count, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> along(-5.0, 5.0), across(-3.0, 3.0), height(0.2, 2.5);
  SyntheticScene scene;
  for (int i = 0; i < count; ++i) {
    const int wall = i % 3;
    Eigen::Vector3d p = wall == 0   ? Eigen::Vector3d(8.0, across(*rng), height(*rng))
                        : wall == 1 ? Eigen::Vector3d(along(*rng) + 3.0, 3.0, height(*rng))
                                    : Eigen::Vector3d(along(*rng) + 3.0, -3.0, height(*rng));
    scene.points_W.push_back(p);
    scene.descriptors.push_back({(*rng)(), (*rng)(), (*rng)(), (*rng)()});
  }
  return scene;
}

// What a camera at X_WC sees: every point in front and inside the image, with its index.
OrbFeatures View(const SyntheticScene& scene, const Pose& X_WC, std::vector<int>* index) {
  const CameraIntrinsics k = test::TestIntrinsics();
  OrbFeatures features;
  index->clear();
  for (std::size_t i = 0; i < scene.points_W.size(); ++i) {
    if ((X_WC.inverse() * scene.points_W[i]).z() < 0.3) continue;
    const Eigen::Vector2d px = test::PixelOf(k, X_WC, scene.points_W[i]);
    if (px.x() < 0 || px.y() < 0 || px.x() >= k.width_px || px.y() >= k.height_px) continue;
    features.keypoints.push_back({static_cast<float>(px.x()), static_cast<float>(px.y()), 0, 0});
    features.descriptors.push_back(scene.descriptors[i]);
    index->push_back(static_cast<int>(i));
  }
  return features;
}

PosedFeatures Posed(const OrbFeatures& features, const Pose& X_WC) {
  const CameraIntrinsics k = test::TestIntrinsics();
  PosedFeatures posed;
  posed.features = &features;
  posed.normalized = UndistortToNormalized(features.keypoints, k);
  posed.X_WC = X_WC;
  posed.focal_px = k.fx_px;
  return posed;
}

// A new keyframe (view 0) and two partners of it, each with the scene points it sees.
struct ThreeViews {
  ThreeViews(const SyntheticScene& scene, std::vector<Pose> poses) : X_WC(std::move(poses)) {
    for (std::size_t v = 0; v < X_WC.size(); ++v) views.push_back(View(scene, X_WC[v], &index[v]));
  }
  PosedFeatures Key() const { return Posed(views[0], X_WC[0]); }
  std::vector<PosedFeatures> Partners() const {
    return {Posed(views[1], X_WC[1]), Posed(views[2], X_WC[2])};
  }
  std::vector<Pose> X_WC;
  std::vector<std::vector<int>> index = std::vector<std::vector<int>>(3);
  std::vector<OrbFeatures> views;
};

// A camera looking to the robot's left (+y_B), level: driving forward moves it across
// its view, the geometry that fixes depth well.
Pose SidewaysMount() {
  Pose X_BC = Pose::Identity();
  X_BC.linear().col(0) = Eigen::Vector3d::UnitX();
  X_BC.linear().col(1) = -Eigen::Vector3d::UnitZ();
  X_BC.linear().col(2) = Eigen::Vector3d::UnitY();
  X_BC.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  return X_BC;
}

TEST_CASE("posed keyframes triangulate the points they share") {
  std::mt19937_64 rng(7);
  const SyntheticScene scene = MakeScene(600, &rng);
  const Pose X_BC = SidewaysMount();
  const ThreeViews three(scene,
                         {PlanarPose(0.0, 0.0, 0.0) * X_BC, PlanarPose(-0.5, 0.05, 0.02) * X_BC,
                          PlanarPose(-1.0, 0.1, 0.05) * X_BC});
  const std::vector<Pose>& X_WC = three.X_WC;
  const std::vector<std::vector<int>>& index = three.index;
  const std::vector<OrbFeatures>& views = three.views;
  const std::vector<PosedFeatures> partners = three.Partners();
  const std::vector<TriangulatedTrack> tracks =
      TriangulateTracks(Posed(views[0], X_WC[0]), partners, TriangulationOptions{});
  INFO(views[0].keypoints.size() << " features, " << tracks.size() << " points");
  // Most of what all three see (the wall ahead, 3 m off, at 0.5 and 1 m baselines).
  REQUIRE(views[0].keypoints.size() > 50);
  REQUIRE(tracks.size() > views[0].keypoints.size() / 2);
  for (const TriangulatedTrack& t : tracks) {
    // Each track joins the views of one scene point (three views: the default), placed
    // where it is (keypoints are rounded to float: millimetres at these depths).
    REQUIRE(t.partner_features.size() == 2);
    for (const auto& [p, feature] : t.partner_features)
      REQUIRE(index[p + 1][feature] == index[0][t.feature]);
    CHECK((t.p_W - scene.points_W[index[0][t.feature]]).norm() < 0.02);
    CHECK(t.parallax_deg >= 1.0);
    CHECK(t.sigma_m > 0);
    CHECK(t.sigma_m <= 0.1 * (X_WC[0].inverse() * t.p_W).z());
  }
  // With one partner only, the default asks for a third view: nothing.
  CHECK(TriangulateTracks(Posed(views[0], X_WC[0]), {partners[0]}, TriangulationOptions{}).empty());
  TriangulationOptions two_views;
  two_views.min_views = 2;
  CHECK(!TriangulateTracks(Posed(views[0], X_WC[0]), {partners[1]}, two_views).empty());
}

TEST_CASE("no parallax no points: a camera turning in place triangulates nothing") {
  std::mt19937_64 rng(8);
  const SyntheticScene scene = MakeScene(600, &rng);
  const Pose X_BC = test::ForwardMount({0.0, 0.0, 1.0});
  const Pose X_WCa = PlanarPose(0.0, 0.0, 0.0) * X_BC;
  const Pose X_WCb = PlanarPose(0.0, 0.0, 0.3) * X_BC;
  std::vector<int> index_a, index_b;
  const OrbFeatures a = View(scene, X_WCa, &index_a), b = View(scene, X_WCb, &index_b);
  // A rotation has no epipolar geometry, and no depth.
  TriangulationOptions two_views;
  two_views.min_views = 2;
  CHECK(TriangulateTracks(Posed(a, X_WCa), {Posed(b, X_WCb)}, two_views).empty());
}

std::vector<PointCorrespondence> Correspondences(const SyntheticScene& scene, const Pose& X_WC,
                                                 int wrong, std::mt19937_64* rng) {
  std::vector<int> index;
  const OrbFeatures view = View(scene, X_WC, &index);
  const PosedFeatures posed = Posed(view, X_WC);
  std::vector<PointCorrespondence> out;
  for (std::size_t i = 0; i < index.size(); ++i)
    out.push_back({posed.normalized[i], scene.points_W[index[i]]});
  // Wrong matches: a feature paired with some other scene point.
  std::uniform_int_distribution<std::size_t> any(0, scene.points_W.size() - 1);
  for (int i = 0; i < wrong && i < static_cast<int>(out.size()); ++i)
    out[i].p_W = scene.points_W[any(*rng)];
  return out;
}

TEST_CASE("PnP on map points gives the robot's pose, wrong matches and all") {
  std::mt19937_64 rng(9);
  const SyntheticScene scene = MakeScene(400, &rng);
  const Pose X_BC = test::ForwardMount({0.2, 0.0, 1.0});
  const Pose X_WB = PlanarPose(1.5, 2.0, -0.4);
  std::vector<PointCorrespondence> matches = Correspondences(scene, X_WB * X_BC, 0, &rng);
  REQUIRE(matches.size() > 60);
  const int wrong = static_cast<int>(matches.size()) / 3;
  matches = Correspondences(scene, X_WB * X_BC, wrong, &rng);
  // The keyframe it matched stood 2.4 m away, on the same floor.
  const Pose reference = PlanarPose(1.5, -0.4, -0.4);
  std::string why;
  const auto pose = SolveMetricPose(matches, X_BC, 500.0, reference, MetricPoseOptions{}, &why);
  INFO(why);
  REQUIRE(pose);
  CHECK((pose->X_WB.translation() - X_WB.translation()).norm() < 0.01);
  CHECK(AngleBetween(pose->X_WB, X_WB) < 1e-3);
  CHECK(pose->inliers >= static_cast<int>(matches.size()) - wrong);
  CHECK(pose->inliers <= static_cast<int>(matches.size()));
  // The covariance is a covariance, with the floors as its least variances.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(pose->covariance);
  CHECK(eigen.eigenvalues().minCoeff() > 0);
  CHECK(pose->covariance(0, 0) >= 0.05 * 0.05 - 1e-12);
}

TEST_CASE("PnP refuses what a ground robot cannot be and too few matches") {
  std::mt19937_64 rng(10);
  const SyntheticScene scene = MakeScene(400, &rng);
  const Pose X_BC = test::ForwardMount({0.2, 0.0, 1.0});
  Pose X_WB = PlanarPose(1.0, 0.5, 0.2);
  X_WB.linear() =
      X_WB.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::string why;
  CHECK(!SolveMetricPose(Correspondences(scene, X_WB * X_BC, 0, &rng), X_BC, 500.0,
                         PlanarPose(1.0, 0.5, 0.2), MetricPoseOptions{}, &why));
  CHECK(why.find("not a ground robot's") != std::string::npos);
  // The same pose, but level: the height check alone (the keyframe stood 2 m higher).
  const Pose level = PlanarPose(1.0, 0.5, 0.2);
  Pose high = level;
  high.translation().z() = 2.0;
  CHECK(!SolveMetricPose(Correspondences(scene, level * X_BC, 0, &rng), X_BC, 500.0, high,
                         MetricPoseOptions{}, &why));
  std::vector<PointCorrespondence> few = Correspondences(scene, level * X_BC, 0, &rng);
  few.resize(10);
  CHECK(!SolveMetricPose(few, X_BC, 500.0, level, MetricPoseOptions{}, &why));
  CHECK(why.find("< 15") != std::string::npos);
}

// Matched rays of the scene points both cameras see.
void MatchedRays(const SyntheticScene& scene, const Pose& X_WK, const Pose& X_WQ,
                 std::vector<Eigen::Vector2d>* keyframe, std::vector<Eigen::Vector2d>* query) {
  std::vector<int> index_k, index_q;
  const OrbFeatures k = View(scene, X_WK, &index_k), q = View(scene, X_WQ, &index_q);
  const PosedFeatures pk = Posed(k, X_WK), pq = Posed(q, X_WQ);
  for (std::size_t i = 0; i < index_k.size(); ++i) {
    for (std::size_t j = 0; j < index_q.size(); ++j) {
      if (index_k[i] != index_q[j]) continue;
      keyframe->push_back(pk.normalized[i]);
      query->push_back(pq.normalized[j]);
    }
  }
}

TEST_CASE("keyframe rays meet at a query camera beside the mapping path") {
  std::mt19937_64 rng(11);
  const SyntheticScene scene = MakeScene(800, &rng);
  const Pose X_BC = test::ForwardMount({0.2, 0.0, 1.0});
  const Pose X_WQ = PlanarPose(0.0, 2.0, 0.1) * X_BC;
  std::vector<KeyframeBearing> bearings;
  for (double x : {-1.0, 0.0, 1.0}) {
    const Pose X_WK = PlanarPose(x, 0.0, 0.0) * X_BC;
    std::vector<Eigen::Vector2d> keyframe, query;
    MatchedRays(scene, X_WK, X_WQ, &keyframe, &query);
    std::string why;
    const auto bearing = EstimateBearing(keyframe, query, X_WK, 500.0, ResectionOptions{}, &why);
    INFO(why);
    REQUIRE(bearing);
    const Eigen::Vector3d truth = (X_WQ.translation() - X_WK.translation()).normalized();
    INFO("keyframe at x " << x << ": direction " << bearing->direction_W.transpose() << ", truth "
                          << truth.transpose());
    CHECK(std::acos(std::min(1.0, bearing->direction_W.dot(truth))) < DegToRad(1.0));
    CHECK(AngleBetween(Pose(bearing->R_WQ), Pose(X_WQ.linear())) < DegToRad(0.5));
    bearings.push_back(*bearing);
  }
  std::string why;
  const auto resection = Resect(bearings, 1, ResectionOptions{}, &why);
  INFO(why);
  REQUIRE(resection);
  CHECK((resection->X_WQ.translation() - X_WQ.translation()).norm() < 0.05);
  CHECK(resection->rays == 3);
}

TEST_CASE("a camera driving forward keeps only the points whose depth it knows") {
  // Ahead of a forward camera the rays of a 1 m baseline are nearly parallel: the depth
  // of the points near the direction of travel is too uncertain to keep.
  std::mt19937_64 rng(12);
  const SyntheticScene scene = MakeScene(600, &rng);
  const Pose X_BC = test::ForwardMount({0.2, 0.0, 1.0});
  const ThreeViews three(scene,
                         {PlanarPose(0.0, 0.0, 0.0) * X_BC, PlanarPose(-0.5, 0.0, 0.0) * X_BC,
                          PlanarPose(-1.0, 0.0, 0.0) * X_BC});
  const std::vector<Pose>& X_WC = three.X_WC;
  TriangulationOptions loose;
  loose.max_relative_sigma = 1.0;
  const auto all = TriangulateTracks(three.Key(), three.Partners(), loose);
  const auto kept = TriangulateTracks(three.Key(), three.Partners(), TriangulationOptions{});
  INFO(all.size() << " triangulated, " << kept.size() << " kept");
  CHECK(all.size() > 100);
  CHECK(kept.size() < all.size());
  CHECK(!kept.empty());
  for (const TriangulatedTrack& t : kept) CHECK(t.sigma_m <= 0.1 * (X_WC[0].inverse() * t.p_W).z());
}

TEST_CASE("PnP weighs each map point by its depth error as the query sees it") {
  // Map points triangulated by a forward camera are off in depth, along the keyframe's
  // ray, by several per cent. A robot 2 m beside the path sees that error across its
  // image: weighed as sharp points they pull the pose back towards the keyframe's;
  // weighed by their sigma they give the robot's pose.
  std::mt19937_64 rng(13);
  const SyntheticScene scene = MakeScene(900, &rng);
  const Pose X_BC = test::ForwardMount({0.2, 0.0, 1.0});
  const Pose X_WK = PlanarPose(-1.0, 0.0, 0.0) * X_BC;  // the keyframe, on the path
  const Pose X_WB = PlanarPose(-1.0, 2.0, -0.15);       // the robot, 2 m beside it
  std::vector<int> index_k, index_q;
  const OrbFeatures query = View(scene, X_WB * X_BC, &index_q);
  View(scene, X_WK, &index_k);
  const PosedFeatures posed = Posed(query, X_WB * X_BC);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<PointCorrespondence> sharp, weighed;
  for (std::size_t j = 0; j < index_q.size(); ++j) {
    if (std::find(index_k.begin(), index_k.end(), index_q[j]) == index_k.end()) continue;
    const Eigen::Vector3d truth = scene.points_W[index_q[j]];
    const Eigen::Vector3d ray = truth - X_WK.translation();
    const double sigma_m = 0.08 * ray.norm();
    const Eigen::Vector3d mapped = truth + sigma_m * unit(rng) * ray.normalized();
    sharp.push_back({posed.normalized[j], mapped, 0.0, X_WK.translation()});
    weighed.push_back({posed.normalized[j], mapped, sigma_m, X_WK.translation()});
  }
  REQUIRE(weighed.size() > 60);
  std::string why;
  const auto with_sigma = SolveMetricPose(weighed, X_BC, 500.0, X_WB, MetricPoseOptions{}, &why);
  INFO(why);
  REQUIRE(with_sigma);
  const double weighed_error = (with_sigma->X_WB.translation() - X_WB.translation()).norm();
  CHECK(weighed_error < 0.25);
  CHECK(AngleBetween(with_sigma->X_WB, X_WB) < DegToRad(2.0));
  const auto without = SolveMetricPose(sharp, X_BC, 500.0, X_WB, MetricPoseOptions{}, &why);
  const double sharp_error =
      without ? (without->X_WB.translation() - X_WB.translation()).norm() : 1e9;
  INFO("weighed " << weighed_error << " m, as sharp points " << sharp_error << " m");
  CHECK(sharp_error > 2 * weighed_error);
}

}  // namespace
}  // namespace vireloc::internal
