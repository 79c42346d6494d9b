// Multi-view fusion: guesses several views agree on rank first; odometry moves each
// view's guesses to the base now.
#include "relocalization/view_fusion.hpp"

#include <catch2/catch.hpp>

#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

PoseGuess At(double x, double y, double yaw_deg, bool heading_known = true) {
  PoseGuess guess;
  guess.X_WB = PlanarPose(x, y, DegToRad(yaw_deg));
  guess.heading_known = heading_known;
  return guess;
}

// The views' own rule (credibility does not order): what these cases are about.
const CredibilityOptions kByViews{false, {}};

}  // namespace

TEST_CASE("fused views: the place two views agree on beats one view's best look-alike",
          "[relocalizer][views]") {
  const LocalizerWindow window;  // 5 m, 30 deg
  // View 0 (now) ranks an alias first; view 1 (turned) only sees the right place.
  const std::vector<PoseGuess> now = {At(20, 0, 0), At(1, 0, 0)};
  const std::vector<PoseGuess> turned = {At(2, 0.5, 10)};
  const std::vector<PoseGuess> fused = FuseViews({now, turned}, window, 5, kByViews);
  REQUIRE(fused.size() == 3);
  // The two guesses of the right place first (both agree with each other: two views),
  // view 1's best before view 0's second.
  CHECK(fused[0].X_WB.translation().x() == Approx(2));
  CHECK(fused[0].views == 2);
  CHECK(fused[1].X_WB.translation().x() == Approx(1));
  CHECK(fused[1].views == 2);
  CHECK(fused[2].X_WB.translation().x() == Approx(20));
  CHECK(fused[2].views == 1);
  // Another heading is another hypothesis, unless one of them does not know its heading.
  CHECK(FuseViews({{At(0, 0, 0)}, {At(0, 0, 90)}}, window, 5, kByViews).front().views == 1);
  CHECK(FuseViews({{At(0, 0, 0)}, {At(0, 0, 90, false)}}, window, 5, kByViews).front().views == 2);
  // One view alone keeps its order; the list is cut to top_k.
  const std::vector<PoseGuess> single = FuseViews({now}, window, 1, kByViews);
  REQUIRE(single.size() == 1);
  CHECK(single[0].X_WB.translation().x() == Approx(20));
}

TEST_CASE("a past view's guess moved to the base now through the odometry",
          "[relocalizer][views]") {
  // The robot was at (3, 1) facing +y, then drove 2 m forward and turned 90 deg left:
  // now at (3, 3) facing -x, the base then is 2 m to its left (-y of W), turned -90 deg.
  const Pose X_BnowBthen = PlanarPose(0, 2, DegToRad(-90));
  const auto moved = MoveToNow(At(3, 1, 90), X_BnowBthen);
  REQUIRE(moved);
  CHECK(moved->X_WB.translation().x() == Approx(3).margin(1e-9));
  CHECK(moved->X_WB.translation().y() == Approx(3));
  CHECK(YawOf(moved->X_WB) == Approx(kPi));
  // Turning in place moves an unknown-heading guess nowhere; driving makes it unknowable.
  CHECK(MoveToNow(At(3, 1, 0, false), PlanarPose(0, 0, 1.0)));
  CHECK_FALSE(MoveToNow(At(3, 1, 0, false), X_BnowBthen));
}

}  // namespace vireloc::internal
