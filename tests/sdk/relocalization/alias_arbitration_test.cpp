// Several places accepted for one scan: the images decide, or nothing is believed.
#include "relocalization/alias_arbitration.hpp"

#include <catch2/catch.hpp>

namespace vireloc::internal {
namespace {

CheckedAccept AcceptAt(double x_m, PoseCheckVerdict verdict, int matched, int predicted) {
  CheckedAccept accept;
  accept.localization.found = true;
  accept.localization.X_WB = PlanarPose(x_m, 0, 0);
  CameraCheck camera;
  camera.verdict = verdict;
  camera.matched_points = matched;
  camera.predicted_points = predicted;
  accept.check.cameras = {camera};
  accept.check.verdict = verdict;
  return accept;
}

constexpr auto kConsistent = PoseCheckVerdict::kConsistent;
constexpr auto kUnknown = PoseCheckVerdict::kUnknown;
constexpr auto kInconsistent = PoseCheckVerdict::kInconsistent;

}  // namespace

TEST_CASE("arbitration among accepted aliases", "[relocalizer][visual_check]") {
  const LocalizerWindow window;  // 5 m
  const VisualCheckOptions options;
  SECTION("one place, accepted from several seeds, is believed") {
    const auto decided = Arbitrate(
        {AcceptAt(0, kUnknown, 0, 0), AcceptAt(0.2, kConsistent, 30, 60)}, window, options);
    CHECK(decided.chosen == 0);
    CHECK(decided.set_aside.empty());
  }
  SECTION("the room whose picture matches too beats the identical room") {
    // Furniture matches in both (40 of 100); the picture adds 25 more in the right one.
    const auto decided = Arbitrate(
        {AcceptAt(0, kConsistent, 40, 100), AcceptAt(7.2, kConsistent, 65, 100)}, window, options);
    CHECK(decided.chosen == 1);
    REQUIRE(decided.set_aside.size() == 1);
    CHECK(decided.set_aside[0] == std::pair<int, std::string>(0, "outranked"));
  }
  SECTION("a share within chance of the runner-up's is a tie: nothing believed") {
    const auto decided = Arbitrate(
        {AcceptAt(0, kConsistent, 40, 100), AcceptAt(7.2, kConsistent, 45, 100)}, window, options);
    CHECK(decided.chosen == -1);
    REQUIRE(decided.set_aside.size() == 2);
    CHECK(decided.set_aside[1].second == "ambiguous");
  }
  SECTION("two places nothing can judge are ambiguous; one consistent place wins") {
    CHECK(Arbitrate({AcceptAt(0, kUnknown, 0, 0), AcceptAt(7.2, kUnknown, 0, 0)}, window, options)
              .chosen == -1);
    CHECK(Arbitrate({AcceptAt(0, kUnknown, 0, 0), AcceptAt(7.2, kConsistent, 30, 60)}, window,
                    options)
              .chosen == 1);
  }
  SECTION("inconsistent places are refused and do not count as rivals") {
    const auto decided = Arbitrate(
        {AcceptAt(0, kInconsistent, 2, 80), AcceptAt(7.2, kUnknown, 0, 0)}, window, options);
    CHECK(decided.chosen == 1);
    REQUIRE(decided.set_aside.size() == 1);
    CHECK(decided.set_aside[0].second == "inconsistent");
    VisualCheckOptions strict = options;
    strict.refuse_unverified = true;
    CHECK(Arbitrate({AcceptAt(0, kUnknown, 0, 0)}, window, strict).chosen == -1);
  }
  CHECK(Arbitrate({}, window, options).chosen == -1);
  CHECK(MatchedShare(AcceptAt(0, kUnknown, 0, 0).check) < 0);
}

}  // namespace vireloc::internal
