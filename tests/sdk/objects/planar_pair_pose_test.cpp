// The two-object pose of a ground robot: exact bearings give the true pose among the
// solutions; objects at the camera's height carry no range and give none.
#include "objects/planar_pair_pose.hpp"

#include <catch2/catch.hpp>

#include "synthetic_objects.hpp"

namespace vireloc::internal {
namespace {

double Closest(const std::vector<Pose>& poses, const Pose& truth) {
  double best = 1e9;
  for (const Pose& p : poses)
    best = std::min(best, (p.translation() - truth.translation()).norm() + AngleBetween(p, truth));
  return best;
}

TEST_CASE("two objects fix a ground robot's pose from exact bearings") {
  const CameraIntrinsics k = test::TestIntrinsics();
  const Pose X_BC = test::ForwardMount({0.2, 0.05, 1.0});
  const std::array<Eigen::Vector3d, 2> centers = {Eigen::Vector3d(6.0, 1.5, 0.5),
                                                  Eigen::Vector3d(8.0, -1.0, 0.4)};
  for (const Pose& X_WB :
       {PlanarPose(0.0, 0.0, 0.0), PlanarPose(1.5, 0.4, 0.2), PlanarPose(-2.0, -1.0, -0.1)}) {
    const std::array<Eigen::Vector2d, 2> pixels = {test::PixelOf(k, X_WB * X_BC, centers[0]),
                                                   test::PixelOf(k, X_WB * X_BC, centers[1])};
    const std::vector<Pose> poses = PlanarPosesFromPair(centers, pixels, k, X_BC);
    REQUIRE(!poses.empty());
    INFO("truth " << X_WB.translation().transpose() << ", " << poses.size() << " solutions");
    // The heading grid is 0.5 deg: the nearest solution is within its half step.
    CHECK(Closest(poses, X_WB) < 0.1);
    for (const Pose& p : poses) {
      CHECK(p.translation().z() == 0.0);
      CHECK(AngleBetween(p, PlanarPose(p.translation().x(), p.translation().y(), YawOf(p))) <
            1e-12);
    }
  }
}

TEST_CASE("two objects at the camera's height give no pose, as do pixels off the objects") {
  const CameraIntrinsics k = test::TestIntrinsics();
  const Pose X_BC = test::ForwardMount({0.2, 0.05, 1.0});
  const Pose X_WB = PlanarPose(0.0, 0.0, 0.0);
  const std::array<Eigen::Vector3d, 2> level = {Eigen::Vector3d(6.0, 1.5, 1.0),
                                                Eigen::Vector3d(8.0, -1.0, 1.0)};
  const std::array<Eigen::Vector2d, 2> pixels = {test::PixelOf(k, X_WB * X_BC, level[0]),
                                                 test::PixelOf(k, X_WB * X_BC, level[1])};
  // Level bearings fit the heights at every heading: the heading is open.
  CHECK(PlanarPosesFromPair(level, pixels, k, X_BC).empty());
  // Lifted 0.3 m above the camera, the same layout is solvable again.
  std::array<Eigen::Vector3d, 2> lifted = level;
  for (auto& c : lifted) c.z() += 0.3;
  const std::array<Eigen::Vector2d, 2> lifted_pixels = {test::PixelOf(k, X_WB * X_BC, lifted[0]),
                                                        test::PixelOf(k, X_WB * X_BC, lifted[1])};
  CHECK(Closest(PlanarPosesFromPair(lifted, lifted_pixels, k, X_BC), X_WB) < 0.1);
  // Both objects seen far above where they stand: no heading explains the heights.
  const std::array<Eigen::Vector3d, 2> low = {Eigen::Vector3d(6.0, 1.5, -3.0),
                                              Eigen::Vector3d(8.0, -1.0, -3.0)};
  const std::array<Eigen::Vector2d, 2> up = {Eigen::Vector2d(200, 50), Eigen::Vector2d(400, 60)};
  CHECK(PlanarPosesFromPair(low, up, k, X_BC).empty());
}

}  // namespace
}  // namespace vireloc::internal
