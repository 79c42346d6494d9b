// The planar base-pose refinement: from a start 0.4 m and 6 deg off it returns to the
// true pose on exact boxes, and an edge drawn by an occluder misleads it unless the
// match says the edge is not the object's.
#include "objects/camera_pose_refiner.hpp"

#include <catch2/catch.hpp>

#include "synthetic_objects.hpp"

namespace vireloc::internal {
namespace {

struct Setup {
  std::vector<Ellipsoid> objects = {test::MakeEllipsoid({6.0, 1.2, 0.5}, {0.7, 0.3, 0.5}, 0.0),
                                    test::MakeEllipsoid({8.0, -1.0, 0.45}, {0.3, 0.3, 0.45}, 0.3),
                                    test::MakeEllipsoid({5.0, -0.8, 0.6}, {0.25, 0.25, 0.6}, 0.0)};
  Pose X_BC = test::ForwardMount({0.2, 0.0, 1.0});
  Pose X_WB = PlanarPose(0.5, 0.2, 0.05);
  CameraIntrinsics k = test::TestIntrinsics();

  std::vector<PoseRefineMatch> Matches() const {
    std::vector<PoseRefineMatch> matches;
    for (const Ellipsoid& e : objects) {
      const auto p = ProjectEllipsoid(e, k, X_WB * X_BC);
      REQUIRE(p.ok());
      matches.push_back({&e, ClipToImage(p->box, k.width_px, k.height_px), EdgeMask{}});
    }
    return matches;
  }
};

double ErrorM(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }

TEST_CASE("planar refinement returns to the true base pose from a start 0.4 m off") {
  const Setup s;
  const Pose start = PlanarPose(0.8, -0.05, 0.15);
  const auto refined = RefinePlanarBasePose(start, s.X_BC, s.k, s.Matches(), PoseRefineOptions{});
  REQUIRE(refined.ok());
  CHECK(ErrorM(*refined, s.X_WB) < 0.005);
  CHECK(std::abs(YawOf(*refined) - YawOf(s.X_WB)) < 0.001);
  CHECK(refined->translation().z() == 0.0);
  // One match is too few for three unknowns.
  const auto one = RefinePlanarBasePose(start, s.X_BC, s.k, {s.Matches().front()}, PoseRefineOptions{});
  CHECK_FALSE(one.ok());
}

TEST_CASE("an edge an occluder drew is left out when the match marks it") {
  const Setup s;
  std::vector<PoseRefineMatch> matches = s.Matches();
  // A nearer object hides the left 40 px of the first box: its visible box starts there.
  matches[0].box.x_min_px += 40.0;
  const Pose start = PlanarPose(0.7, 0.1, 0.1);
  PoseRefineOptions options;
  options.huber_px = 100.0;  // no robust loss to hide behind: the edge decides
  const auto misled = RefinePlanarBasePose(start, s.X_BC, s.k, matches, options);
  matches[0].unoccluded.use[0] = false;
  const auto masked = RefinePlanarBasePose(start, s.X_BC, s.k, matches, options);
  REQUIRE(misled.ok());
  REQUIRE(masked.ok());
  INFO("misled " << ErrorM(*misled, s.X_WB) << " m, masked " << ErrorM(*masked, s.X_WB) << " m");
  CHECK(ErrorM(*masked, s.X_WB) < 0.005);
  CHECK(ErrorM(*misled, s.X_WB) > 5 * ErrorM(*masked, s.X_WB));
}

}  // namespace
}  // namespace vireloc::internal
