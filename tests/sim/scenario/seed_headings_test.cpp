// Seeds from the add-on's guesses: an upward-camera point guess becomes seeds at
// its position in headings tiling the circle with the localizer's window (its own
// heading first); forward-camera and object guesses stay single seeds; every seed
// remembers the rank of its guess.
#include <catch2/catch.hpp>

#include <cmath>

#include "sim/scenario/seed_headings.hpp"

namespace vireloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// OpenCV camera frames in B as the rig YAMLs write them: forward looks along +x_B,
// upward is tilted 75 deg up from it.
Pose CameraX_BC(double tilt_up_deg) {
  const double t = tilt_up_deg * kPi / 180.0;
  Eigen::Matrix3d R_BC;
  // Columns: camera x (right), y (down), z (optical axis) in B.
  R_BC.col(2) = Eigen::Vector3d(std::cos(t), 0.0, std::sin(t));
  R_BC.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R_BC.col(1) = R_BC.col(2).cross(R_BC.col(0));
  Pose X_BC = Pose::Identity();
  X_BC.linear() = R_BC;
  return X_BC;
}

double WrappedDeg(double angle_rad) {
  return std::atan2(std::sin(angle_rad), std::cos(angle_rad)) * 180.0 / kPi;
}

}  // namespace

TEST_CASE("upward-camera guesses are tried in headings around the circle", "[seed_headings]") {
  const std::vector<Pose> cameras = {CameraX_BC(0.0), CameraX_BC(75.0)};
  const std::vector<RankedGuess> guesses = {
      {PlanarPose(1.0, 2.0, 0.3), GuessSource::kPoints, 80.0, 1},   // upward
      {PlanarPose(-4.0, 0.5, 1.0), GuessSource::kPoints, 60.0, 0},  // forward
      {PlanarPose(3.0, -1.0, -2.0), GuessSource::kObjects, 0.2, 1},
  };
  const LocalizerSeeds seeds = SeedsFromGuesses(guesses, cameras, 30.0);
  REQUIRE(seeds.seeds_X_WB.size() == 6 + 1 + 1);
  REQUIRE(seeds.guess_rank.size() == seeds.seeds_X_WB.size());
  const double expected_offsets_deg[] = {0.0, 60.0, -60.0, 120.0, -120.0, 180.0};
  for (int k = 0; k < 6; ++k) {
    const Pose& seed = seeds.seeds_X_WB[k];
    CHECK(seeds.guess_rank[k] == 0);
    CHECK((seed.translation() - guesses[0].X_WB.translation()).norm() < 1e-12);
    CHECK(std::abs(WrappedDeg(YawOf(seed) - 0.3 - expected_offsets_deg[k] * kPi / 180.0)) < 1e-9);
  }
  CHECK(seeds.guess_rank[6] == 1);
  CHECK(seeds.seeds_X_WB[6].isApprox(guesses[1].X_WB));
  CHECK(seeds.guess_rank[7] == 2);
  CHECK(seeds.seeds_X_WB[7].isApprox(guesses[2].X_WB));
}

TEST_CASE("the heading step follows the localizer's window", "[seed_headings]") {
  const std::vector<Pose> cameras = {CameraX_BC(75.0)};
  const std::vector<RankedGuess> guess = {{PlanarPose(0, 0, 0), GuessSource::kPoints, 50.0, 0}};
  CHECK(SeedsFromGuesses(guess, cameras, 45.0).seeds_X_WB.size() == 4);
  CHECK(SeedsFromGuesses(guess, cameras, 180.0).seeds_X_WB.size() == 1);
  CHECK(SeedsFromGuesses(guess, cameras, 20.0).seeds_X_WB.size() == 9);
  // A camera only tilted 30 deg up still sees the room in front: one seed.
  CHECK(SeedsFromGuesses(guess, {CameraX_BC(30.0)}, 30.0).seeds_X_WB.size() == 1);
  // An unknown camera id is not assumed upward.
  const std::vector<RankedGuess> unknown = {{PlanarPose(0, 0, 0), GuessSource::kPoints, 50.0, 7}};
  CHECK(SeedsFromGuesses(unknown, cameras, 30.0).seeds_X_WB.size() == 1);
}

}  // namespace vireloc::sim
