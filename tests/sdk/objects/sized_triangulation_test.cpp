// Sphere centre and radius from box-centre rays and box sizes.
#include "objects/sized_triangulation.hpp"

#include <catch2/catch.hpp>

#include "synthetic_objects.hpp"

namespace vireloc {
namespace {

using internal::ObjectObservation;

// Views from `eyes` looking along +x at a ball, boxes from its exact projection.
std::vector<ObjectObservation> ViewsOfBall(const Ellipsoid& ball,
                                           const std::vector<Eigen::Vector3d>& eyes) {
  std::vector<ObjectObservation> views;
  for (const Eigen::Vector3d& eye : eyes) {
    ObjectObservation v;
    v.intrinsics = test::TestIntrinsics();
    v.X_WC = test::LookAt(eye, eye + Eigen::Vector3d::UnitX());
    const auto projected = ProjectEllipsoid(ball, v.intrinsics, v.X_WC);
    REQUIRE(projected.ok());
    v.box = projected->box;
    views.push_back(v);
  }
  return views;
}

const Ellipsoid kBall = test::MakeEllipsoid({6.0, 0.3, 0.5}, {0.4, 0.4, 0.4}, 0.0, 0.0);

TEST_CASE("coinciding rays: the growth of the boxes gives centre and radius") {
  std::vector<Eigen::Vector3d> eyes;
  for (int i = 0; i < 10; ++i)
    eyes.push_back(kBall.center_W - Eigen::Vector3d(9.0 - 0.6 * i, 0, 0));
  const auto sphere = internal::TriangulateWithSizes(ViewsOfBall(kBall, eyes), {});
  REQUIRE(sphere.ok());
  CHECK((sphere->center_W - kBall.center_W).norm() < 0.02);
  CHECK(sphere->radius_m == Approx(0.4).epsilon(0.02));
  CHECK(sphere->center_sigma_m > 0.0);
}

TEST_CASE("the centre's sigma shrinks with more and closer views") {
  std::vector<Eigen::Vector3d> far, near;
  for (int i = 0; i < 5; ++i) far.push_back(kBall.center_W - Eigen::Vector3d(12.0 - 0.3 * i, 0, 0));
  for (int i = 0; i < 20; ++i)
    near.push_back(kBall.center_W - Eigen::Vector3d(8.0 - 0.3 * i, 0, 0));
  const auto a = internal::TriangulateWithSizes(ViewsOfBall(kBall, far), {});
  const auto b = internal::TriangulateWithSizes(ViewsOfBall(kBall, near), {});
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(b->center_sigma_m < a->center_sigma_m);
}

TEST_CASE("fewer than two whole boxes give no size") {
  auto views = ViewsOfBall(kBall, {kBall.center_W - Eigen::Vector3d(5, 0, 0),
                                   kBall.center_W - Eigen::Vector3d(4, 0, 0)});
  views[1].box.x_min_px = 0.0;  // cut by the image border
  const auto sphere = internal::TriangulateWithSizes(views, {});
  REQUIRE_FALSE(sphere.ok());
  CHECK_THAT(sphere.message(), Catch::Contains("whole boxes"));
}

}  // namespace
}  // namespace vireloc
