// Sphere initialization and Ceres ellipsoid refinement on synthetic boxes from 20 poses.
#include "objects/ellipsoid_refiner.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <optional>

#include "objects/sphere_initializer.hpp"
#include "synthetic_objects.hpp"

namespace vireloc {
namespace {

using internal::ObjectObservation;

// 20 robot-like views on an arc around the object, camera heights varying a little.
std::vector<ObjectObservation> ArcViews(const Ellipsoid& truth, double noise_px,
                                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<ObjectObservation> views;
  for (int i = 0; i < 20; ++i) {
    const double bearing = -0.9 + 1.8 * i / 19.0;  // about 100 degrees of arc
    const double range_m = 3.0 + 0.5 * std::sin(1.3 * i);
    const Eigen::Vector3d eye = truth.center_W + Eigen::Vector3d(-range_m * std::cos(bearing),
                                                                 range_m * std::sin(bearing),
                                                                 0.4 + 0.3 * std::cos(0.7 * i));
    ObjectObservation v;
    v.intrinsics = test::TestIntrinsics();
    v.X_WC = test::LookAt(eye, truth.center_W + Eigen::Vector3d(0, 0.2 * std::sin(i), 0));
    const auto projected = ProjectEllipsoid(truth, v.intrinsics, v.X_WC);
    REQUIRE(projected.ok());
    v.box = noise_px > 0 ? test::Jitter(projected->box, noise_px, rng) : projected->box;
    views.push_back(v);
  }
  return views;
}

// A robot driving straight at the object, camera level with its centre: every
// box-centre ray is the same line, so only the growth of the boxes tells the depth.
std::vector<ObjectObservation> HeadOnViews(const Ellipsoid& truth, double noise_px,
                                           std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<ObjectObservation> views;
  for (int i = 0; i < 50; ++i) {
    const double range_m = 12.0 - 0.2 * i;  // 12 m down to 2.2 m: 0.5 m/s at 2.5 Hz
    const Eigen::Vector3d eye = truth.center_W - Eigen::Vector3d(range_m, 0, 0);
    ObjectObservation v;
    v.intrinsics = test::TestIntrinsics();
    v.X_WC = test::LookAt(eye, eye + Eigen::Vector3d::UnitX());
    const auto projected = ProjectEllipsoid(truth, v.intrinsics, v.X_WC);
    REQUIRE(projected.ok());
    v.box = noise_px > 0 ? test::Jitter(projected->box, noise_px, rng) : projected->box;
    views.push_back(v);
  }
  return views;
}

Eigen::Vector3d Sorted(Eigen::Vector3d v) {
  std::sort(v.data(), v.data() + 3);
  return v;
}

double MaxRelativeAxisError(const Ellipsoid& a, const Ellipsoid& truth) {
  return (Sorted(a.semi_axes_m) - Sorted(truth.semi_axes_m))
      .cwiseQuotient(Sorted(truth.semi_axes_m))
      .cwiseAbs()
      .maxCoeff();
}

Result<Ellipsoid> Reconstruct(const std::vector<ObjectObservation>& views) {
  const auto sphere = internal::InitializeSphere(views, internal::SphereInitOptions{});
  if (!sphere.ok()) return sphere.status();
  return internal::RefineEllipsoid(*sphere, views, internal::EllipsoidRefineOptions{});
}

const Ellipsoid kTruth = test::MakeEllipsoid({2.0, 1.0, 0.5}, {0.45, 0.25, 0.35}, 0.6, 0.0);

TEST_CASE("noise-free boxes from 20 poses recover the ellipsoid") {
  const auto views = ArcViews(kTruth, 0.0, 1);
  const auto sphere = internal::InitializeSphere(views, internal::SphereInitOptions{});
  REQUIRE(sphere.ok());
  // The sphere is only a start: its centre is biased by the box-centre rays.
  CHECK((sphere->center_W - kTruth.center_W).norm() < 0.2);
  internal::EllipsoidRefineSummary summary;
  const auto e = internal::RefineEllipsoid(*sphere, views, {}, &summary);
  REQUIRE(e.ok());
  INFO("centre error " << (e->center_W - kTruth.center_W).norm() << " m, axes "
                       << e->semi_axes_m.transpose() << ", rms " << summary.final_rms_px);
  CHECK((e->center_W - kTruth.center_W).norm() < 0.01);
  CHECK(MaxRelativeAxisError(*e, kTruth) < 0.03);
  CHECK(summary.final_rms_px < summary.initial_rms_px);
}

TEST_CASE("boxes with 2 px noise recover the ellipsoid within 5 cm and 10 percent") {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const auto e = Reconstruct(ArcViews(kTruth, 2.0, seed));
    REQUIRE(e.ok());
    INFO("seed " << seed << " centre error " << (e->center_W - kTruth.center_W).norm()
                 << " m, axes " << e->semi_axes_m.transpose());
    CHECK((e->center_W - kTruth.center_W).norm() < 0.05);
    CHECK(MaxRelativeAxisError(*e, kTruth) < 0.10);
  }
}

TEST_CASE("upright refinement keeps an axis vertical and recovers an upright object") {
  internal::EllipsoidRefineOptions options;
  options.upright = true;
  const auto views = ArcViews(kTruth, 0.0, 1);
  // Start tilted by 0.3 rad: the tilt is dropped, only the yaw is fitted.
  Ellipsoid start = test::MakeEllipsoid(kTruth.center_W + Eigen::Vector3d(0.1, -0.1, 0.05), {0.35, 0.35, 0.35}, 0.2, 0.3);
  const auto e = internal::RefineEllipsoid(start, views, options);
  REQUIRE(e.ok());
  INFO("centre error " << (e->center_W - kTruth.center_W).norm() << " m, axes " << e->semi_axes_m.transpose());
  CHECK(e->R_WO.col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-9));
  CHECK((e->center_W - kTruth.center_W).norm() < 0.01);
  CHECK(MaxRelativeAxisError(*e, kTruth) < 0.03);
}

// The exact image box of a box-shaped object (a desk: its eight corners projected)
// from 21 views along a line beside it, camera above the desk top, as a robot sees
// a desk it drives past: one side only, a 32 deg spread of bearings.
std::vector<ObjectObservation> DeskDriveBy(const Eigen::Vector3d& center,
                                           const Eigen::Vector3d& half_m) {
  std::vector<ObjectObservation> views;
  for (int i = 0; i <= 20; ++i) {
    const Eigen::Vector3d eye = center + Eigen::Vector3d(-1.0 + 0.1 * i, -3.5, 1.0 - center.z());
    ObjectObservation v;
    v.intrinsics = test::TestIntrinsics();
    v.X_WC = test::LookAt(eye, Eigen::Vector3d(center.x(), center.y(), eye.z()));
    BoxPx box{1e9, 1e9, -1e9, -1e9};
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner_W =
          center +
          Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1).cwiseProduct(half_m);
      const Eigen::Vector3d p_C = v.X_WC.inverse() * corner_W;
      const double u = v.intrinsics.fx_px * p_C.x() / p_C.z() + v.intrinsics.cx_px;
      const double w = v.intrinsics.fy_px * p_C.y() / p_C.z() + v.intrinsics.cy_px;
      box = BoxPx{std::min(box.x_min_px, u), std::min(box.y_min_px, w), std::max(box.x_max_px, u),
                  std::max(box.y_max_px, w)};
    }
    v.box = box;
    views.push_back(v);
  }
  return views;
}

TEST_CASE("a box-shaped object seen from one side is placed by its cuboid's silhouette") {
  const Eigen::Vector3d center(0.0, 0.0, 0.375), half_m(0.7, 0.35, 0.375);  // a 1.4 x 0.7 m desk
  const auto views = DeskDriveBy(center, half_m);
  Ellipsoid start =
      test::MakeEllipsoid(center + Eigen::Vector3d(0.05, -0.1, 0.0), {0.7, 0.7, 0.7}, 0.0, 0.0);
  internal::EllipsoidRefineOptions options;
  options.upright = true;
  options.silhouette = internal::SilhouetteModel::kEllipsoid;
  internal::EllipsoidRefineSummary round, chosen;
  const auto ellipsoid_only = internal::RefineEllipsoid(start, views, options, &round);
  options.silhouette = internal::SilhouetteModel::kAuto;
  const auto automatic = internal::RefineEllipsoid(start, views, options, &chosen);
  REQUIRE((ellipsoid_only.ok() && automatic.ok()));
  INFO("ellipsoid silhouette: centre error " << (ellipsoid_only->center_W - center).norm()
                                             << " m, rms " << round.final_rms_px << " px");
  INFO("chosen (" << (chosen.cuboid ? "cuboid" : "ellipsoid") << "): centre error "
                  << (automatic->center_W - center).norm() << " m, axes "
                  << automatic->semi_axes_m.transpose() << ", rms " << chosen.final_rms_px
                  << " px");
  // The ellipsoid's own silhouette cannot match a desk's corners: its centre moves
  // towards the camera. The cuboid's matches, and the residual says so.
  CHECK((ellipsoid_only->center_W - center).norm() > 0.1);
  CHECK(chosen.cuboid);
  CHECK(chosen.final_rms_px < 0.5 * round.final_rms_px);
  CHECK((automatic->center_W - center).norm() < 0.02);
  CHECK((Sorted(automatic->semi_axes_m) - Sorted(half_m)).cwiseAbs().maxCoeff() < 0.02);
}

TEST_CASE("a round object keeps the ellipsoid's silhouette") {
  internal::EllipsoidRefineSummary summary;
  const auto e =
      internal::RefineEllipsoid(test::MakeEllipsoid(kTruth.center_W + Eigen::Vector3d(0.1, 0, 0),
                                                    {0.35, 0.35, 0.35}, 0.0, 0.0),
                                ArcViews(kTruth, 0.0, 1), {}, &summary);
  REQUIRE(e.ok());
  CHECK_FALSE(summary.cuboid);
  CHECK((e->center_W - kTruth.center_W).norm() < 0.01);
}

TEST_CASE("degenerate views are rejected with a reason") {
  auto views = ArcViews(kTruth, 0.0, 1);
  SECTION("one view") {
    views.resize(1);
    const auto s = internal::InitializeSphere(views, {});
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(s.message(), Catch::Contains("need >= 2"));
  }
  SECTION("pure rotation: every ray starts at one camera centre") {
    for (auto& v : views) v.X_WC.translation() = views[0].X_WC.translation();
    const auto s = internal::InitializeSphere(views, {});
    REQUIRE_FALSE(s.ok());
  }
  SECTION("views too close in direction") {
    views.resize(3);  // about 10 degrees of arc
    internal::SphereInitOptions options;
    options.min_view_span_deg = 30.0;
    options.max_center_sigma_m = 0.0;  // the span rule alone (sizes could vouch for it)
    const auto s = internal::InitializeSphere(views, options);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(s.message(), Catch::Contains("span"));
  }
  SECTION("object behind the cameras") {
    for (auto& v : views) v.X_WC.linear() = -v.X_WC.linear() * Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix();
    const auto s = internal::InitializeSphere(views, {});
    REQUIRE_FALSE(s.ok());
  }
  SECTION("refinement with too few views") {
    views.resize(2);
    const auto e = internal::RefineEllipsoid(kTruth, views, {});
    REQUIRE_FALSE(e.ok());
    CHECK_THAT(e.message(), Catch::Contains("need >= 3"));
  }
}

TEST_CASE("an object driven straight at is placed by the growth of its boxes") {
  const Ellipsoid ball = test::MakeEllipsoid({6.0, 0.0, 0.5}, {0.4, 0.4, 0.4}, 0.0, 0.0);
  for (double noise_px : {0.0, 1.5}) {
    const auto views = HeadOnViews(ball, noise_px, 21);
    const auto sphere = internal::InitializeSphere(views, internal::SphereInitOptions{});
    INFO("box noise " << noise_px << " px: " << (sphere.ok() ? "" : sphere.message()));
    REQUIRE(sphere.ok());
    INFO("centre " << sphere->center_W.transpose() << ", radius " << sphere->semi_axes_m.x());
    CHECK((sphere->center_W - ball.center_W).norm() < 0.1);
    CHECK(sphere->semi_axes_m.x() == Approx(0.4).epsilon(0.1));
  }
  SECTION("without the sizes' say (max_center_sigma_m = 0) it is rejected for its span") {
    internal::SphereInitOptions rays_only;
    rays_only.max_center_sigma_m = 0.0;
    const auto sphere = internal::InitializeSphere(HeadOnViews(ball, 0.0, 21), rays_only);
    REQUIRE_FALSE(sphere.ok());
    CHECK_THAT(sphere.message(), Catch::Contains("span"));
  }
}

TEST_CASE("a sphere too narrow in views to map is still given as a provisional estimate") {
  const Ellipsoid ball = test::MakeEllipsoid({6.0, 0.0, 0.5}, {0.4, 0.4, 0.4}, 0.0, 0.0);
  internal::SphereInitOptions span_only;
  span_only.max_center_sigma_m = 0.0;
  std::optional<Ellipsoid> provisional;
  const auto views = HeadOnViews(ball, 0.0, 23);
  REQUIRE_FALSE(internal::InitializeSphere(views, span_only, &provisional).ok());
  REQUIRE(provisional.has_value());
  CHECK((provisional->center_W - ball.center_W).norm() < 0.1);
  SECTION("and reset when another rule fails") {
    auto behind = views;
    for (auto& v : behind)
      v.X_WC.linear() = -v.X_WC.linear() * Eigen::Vector3d(1, -1, 1).asDiagonal().toDenseMatrix();
    REQUIRE_FALSE(internal::InitializeSphere(behind, span_only, &provisional).ok());
    CHECK_FALSE(provisional.has_value());
  }
}

TEST_CASE("a stray box of another object does not move the head-on estimate") {
  const Ellipsoid ball = test::MakeEllipsoid({6.0, 0.0, 0.5}, {0.4, 0.4, 0.4}, 0.0, 0.0);
  auto views = HeadOnViews(ball, 1.0, 22);
  // A small far box off to the side, as a wrong association at a turn gives; within
  // the 100 px the reprojection pass allows, so only the sized fit can reject it.
  views[0].box = BoxPx{350, 232, 362, 244};
  const auto sphere = internal::InitializeSphere(views, internal::SphereInitOptions{});
  REQUIRE(sphere.ok());
  CHECK((sphere->center_W - ball.center_W).norm() < 0.15);
}

}  // namespace
}  // namespace vireloc

namespace vireloc {
namespace {

// Boxes of a cuboid (half extents `half_m`, turned by `yaw_rad`) from a forward
// camera at 1.2 m driving along +x on the line y = `lane_y_m`, as long as the whole
// cuboid is in view: a cabinet against a wall passed by in an aisle.
std::vector<ObjectObservation> AisleViews(const Eigen::Vector3d& center,
                                          const Eigen::Vector3d& half_m, double yaw_rad,
                                          double lane_y_m, double noise_px = 0.0,
                                          std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<ObjectObservation> views;
  for (double x = center.x() - 12.0; x < center.x(); x += 0.17) {
    const Eigen::Vector3d eye(x, lane_y_m, 1.2);
    ObjectObservation v;
    v.intrinsics = test::TestIntrinsics();
    v.X_WC = test::LookAt(eye, eye + Eigen::Vector3d::UnitX());
    BoxPx box{1e9, 1e9, -1e9, -1e9};
    bool in_view = true;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner_O =
          Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1).cwiseProduct(half_m);
      const Eigen::Vector3d p_C = v.X_WC.inverse() * (center + R * corner_O);
      const double u = v.intrinsics.fx_px * p_C.x() / p_C.z() + v.intrinsics.cx_px;
      const double w = v.intrinsics.fy_px * p_C.y() / p_C.z() + v.intrinsics.cy_px;
      in_view = in_view && p_C.z() > 0.3 && u > 5 && u < v.intrinsics.width_px - 5;
      box = BoxPx{std::min(box.x_min_px, u), std::min(box.y_min_px, w), std::max(box.x_max_px, u),
                  std::max(box.y_max_px, w)};
    }
    v.box = noise_px > 0 ? test::Jitter(box, noise_px, rng) : box;
    if (in_view) views.push_back(v);
  }
  return views;
}

// The yaw of `e` against `yaw_rad`, modulo the quarter turn that swaps a footprint's axes.
double YawErrorDeg(const Ellipsoid& e, double yaw_rad) {
  const double yaw = std::atan2(e.R_WO(1, 0), e.R_WO(0, 0));
  return std::abs(std::remainder(yaw - yaw_rad, M_PI / 2.0)) * 180.0 / M_PI;
}

TEST_CASE("the wall prior sets the yaw that boxes from one aisle leave open") {
  // A 0.6 x 0.6 x 0.9 m cabinet whose back is 1.15 m beside the aisle, boxes with
  // 1.5 px noise: from one straight pass the yaw is barely observable.
  const Eigen::Vector3d center(0.0, -0.85, 0.45), half_m(0.3, 0.3, 0.45);
  double free_yaw_deg = 0.0, prior_yaw_deg = 0.0, prior_center_m = 0.0;
  constexpr int kSeeds = 8;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto views = AisleViews(center, half_m, 0.0, 0.0, 1.5, seed);
    REQUIRE(views.size() >= 20);
    const Ellipsoid start =
        test::MakeEllipsoid(center + Eigen::Vector3d(-0.2, 0.15, 0.05), {0.4, 0.4, 0.4}, 0.3, 0.0);
    internal::EllipsoidRefineOptions options;
    options.upright = true;
    const auto free_yaw = internal::RefineEllipsoid(start, views, options);
    options.wall_yaw_rad = 0.0;
    const auto along_walls = internal::RefineEllipsoid(start, views, options);
    REQUIRE((free_yaw.ok() && along_walls.ok()));
    free_yaw_deg += YawErrorDeg(*free_yaw, 0.0) / kSeeds;
    prior_yaw_deg += YawErrorDeg(*along_walls, 0.0) / kSeeds;
    prior_center_m += (along_walls->center_W - center).norm() / kSeeds;
  }
  INFO("mean yaw error: free " << free_yaw_deg << " deg, wall prior " << prior_yaw_deg
                               << " deg; mean centre error with the prior " << prior_center_m
                               << " m");
  CHECK(free_yaw_deg > 1.5);
  CHECK(prior_yaw_deg < 0.5);
  CHECK(prior_center_m < 0.03);
}

TEST_CASE("the wall prior does not turn an object whose boxes show it standing at an angle") {
  // Seen from all round, a desk turned 30 deg against the walls keeps its yaw.
  const Eigen::Vector3d center(0.0, 0.0, 0.375), half_m(0.7, 0.35, 0.375);
  const double yaw_rad = 30.0 * M_PI / 180.0;
  std::vector<ObjectObservation> views;
  for (double lane_y_m : {-3.0, 3.0}) {
    for (const ObjectObservation& v : AisleViews(center, half_m, yaw_rad, lane_y_m))
      views.push_back(v);
  }
  REQUIRE(views.size() >= 20);
  const Ellipsoid start =
      test::MakeEllipsoid(center + Eigen::Vector3d(0.1, 0.1, 0.0), {0.5, 0.5, 0.5}, 0.0, 0.0);
  internal::EllipsoidRefineOptions options;
  options.upright = true;
  options.wall_yaw_rad = 0.0;
  const auto fit = internal::RefineEllipsoid(start, views, options);
  REQUIRE(fit.ok());
  INFO("centre error " << (fit->center_W - center).norm() << " m, yaw off "
                       << YawErrorDeg(*fit, yaw_rad) << " deg, axes "
                       << fit->semi_axes_m.transpose());
  CHECK(YawErrorDeg(*fit, yaw_rad) < 2.0);
  CHECK((fit->center_W - center).norm() < 0.03);
}

TEST_CASE("an object on the floor is fitted standing on it, a floorless view does not count") {
  // The cabinet of the wall-prior test on a floor 0.3 m up (the camera 0.9 m above it),
  // seen from 12 m to 8 m away
  // with its top edges cut (as by the image border) and 1.5 px noise: the lowest point
  // sits on the floor of the views that know it (every fifth does not: NaN, left out;
  // counted as 0 it would pull the floor 6 cm down).
  const double floor_z_m = 0.3;
  const Eigen::Vector3d center(0.0, -0.85, floor_z_m + 0.45), half_m(0.3, 0.3, 0.45);
  for (int seed = 1; seed <= 4; ++seed) {
    std::vector<ObjectObservation> views;
    for (ObjectObservation v : AisleViews(center, half_m, 0.0, 0.0, 1.5, seed)) {
      if (v.X_WC.translation().x() > center.x() - 8.0) continue;
      v.floor_z_m = views.size() % 5 == 0 ? std::numeric_limits<double>::quiet_NaN() : floor_z_m;
      v.box.y_min_px = 0.0;
      views.push_back(v);
    }
    REQUIRE(views.size() >= 15);
    const Ellipsoid start =
        test::MakeEllipsoid(center + Eigen::Vector3d(-1.0, 0.05, 0.3), {0.4, 0.4, 0.4}, 0.0, 0.0);
    internal::EllipsoidRefineOptions options;
    options.upright = true;
    options.on_floor = true;
    const auto fit = internal::RefineEllipsoid(start, views, options);
    REQUIRE(fit.ok());
    INFO("seed " << seed << ": centre error " << (fit->center_W - center).transpose() << ", axes "
                 << fit->semi_axes_m.transpose());
    CHECK(std::abs(fit->center_W.z() - fit->semi_axes_m.z() - floor_z_m) < 0.01);  // on the floor
    CHECK((fit->center_W - center).norm() < 0.5);
  }
}

TEST_CASE("an object on the floor seen down an aisle from far is placed by its floor contact") {
  // Views from 9 m to 5 m away span about 4 deg: too little for the rays, and the box
  // sizes at this range do not fix the depth either. Standing on the floor they do.
  const Eigen::Vector3d center(0.0, -0.85, 0.45), half_m(0.3, 0.3, 0.45);
  std::vector<ObjectObservation> views;
  for (ObjectObservation v : AisleViews(center, half_m, 0.0, 0.0, 1.5, 5)) {
    const double ahead_m = center.x() - v.X_WC.translation().x();
    if (ahead_m < 5.0 || ahead_m > 9.0) continue;
    v.floor_z_m = 0.0;
    views.push_back(v);
  }
  REQUIRE(views.size() >= 15);
  internal::SphereInitOptions options;
  const auto rays_only = internal::InitializeSphere(views, options);
  REQUIRE_FALSE(rays_only.ok());
  CHECK_THAT(rays_only.message(), Catch::Contains("views span"));
  options.on_floor = true;
  const auto standing = internal::InitializeSphere(views, options);
  REQUIRE(standing.ok());
  INFO("centre error " << (standing->center_W - center).transpose() << ", radius "
                       << standing->semi_axes_m.x());
  CHECK((standing->center_W - center).norm() < 0.2);
  CHECK(standing->semi_axes_m.x() > 0.25);
  CHECK(standing->semi_axes_m.x() < 0.6);
  // Without a floor height in the views there is nothing to stand on.
  for (ObjectObservation& v : views) v.floor_z_m = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(internal::InitializeSphere(views, options).ok());
}

}  // namespace
}  // namespace vireloc
