// Seeds from the Relocalizer's guesses: a guess of unknown heading (an upward camera's)
// becomes seeds at its position in headings tiling the circle with the localizer's
// window (its own heading first); other guesses stay single seeds; every seed
// remembers the rank of its guess. And which mountings count as upward.
#include "relocalization/heading_seeds.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

// OpenCV camera frames in B as the rig YAMLs write them: forward looks along +x_B,
// tilted up by tilt_up_deg.
Pose CameraX_BC(double tilt_up_deg) {
  const double t = DegToRad(tilt_up_deg);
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
  return RadToDeg(std::atan2(std::sin(angle_rad), std::cos(angle_rad)));
}

PoseGuess Guess(const Pose& X_WB, GuessSource source, bool heading_known) {
  PoseGuess guess;
  guess.X_WB = X_WB;
  guess.source = source;
  guess.heading_known = heading_known;
  return guess;
}

}  // namespace

TEST_CASE("guesses of unknown heading are tried in headings around the circle", "[heading_seeds]") {
  const std::vector<PoseGuess> guesses = {
      Guess(PlanarPose(1.0, 2.0, 0.3), GuessSource::kPoints, false),
      Guess(PlanarPose(-4.0, 0.5, 1.0), GuessSource::kPoints, true),
      Guess(PlanarPose(3.0, -1.0, -2.0), GuessSource::kObjects, true),
  };
  const LocalizerSeeds seeds = SeedsFromGuesses(guesses, 30.0);
  REQUIRE(seeds.seeds_X_WB.size() == 6 + 1 + 1);
  REQUIRE(seeds.guess_rank.size() == seeds.seeds_X_WB.size());
  const double expected_offsets_deg[] = {0.0, 60.0, -60.0, 120.0, -120.0, 180.0};
  for (int k = 0; k < 6; ++k) {
    const Pose& seed = seeds.seeds_X_WB[k];
    CHECK(seeds.guess_rank[k] == 0);
    CHECK((seed.translation() - guesses[0].X_WB.translation()).norm() < 1e-12);
    CHECK(std::abs(WrappedDeg(YawOf(seed) - 0.3 - DegToRad(expected_offsets_deg[k]))) < 1e-9);
  }
  CHECK(seeds.guess_rank[6] == 1);
  CHECK(seeds.seeds_X_WB[6].isApprox(guesses[1].X_WB));
  CHECK(seeds.guess_rank[7] == 2);
  CHECK(seeds.seeds_X_WB[7].isApprox(guesses[2].X_WB));
}

TEST_CASE("the heading step follows the localizer's window", "[heading_seeds]") {
  const std::vector<PoseGuess> guess = {Guess(PlanarPose(0, 0, 0), GuessSource::kPoints, false)};
  CHECK(SeedsFromGuesses(guess, 45.0).seeds_X_WB.size() == 4);
  CHECK(SeedsFromGuesses(guess, 180.0).seeds_X_WB.size() == 1);
  CHECK(SeedsFromGuesses(guess, 20.0).seeds_X_WB.size() == 9);
}

TEST_CASE("a camera is upward when its optical axis rises far enough", "[heading_seeds]") {
  CHECK(IsUpwardCamera(CameraX_BC(75.0), 45.0));
  CHECK(IsUpwardCamera(CameraX_BC(90.0), 45.0));
  // Tilted only 30 deg up it still sees the room in front.
  CHECK_FALSE(IsUpwardCamera(CameraX_BC(30.0), 45.0));
  CHECK_FALSE(IsUpwardCamera(CameraX_BC(0.0), 45.0));
}

}  // namespace vireloc::internal
