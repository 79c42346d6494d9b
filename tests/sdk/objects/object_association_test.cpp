// Per-camera association of detections with object candidates.
#include "objects/object_association.hpp"

#include <catch2/catch.hpp>

namespace vireloc {
namespace {

using internal::AssociateDetections;
using internal::AssociationCandidate;

Detection Desk(const BoxPx& box) { return Detection{"desk", box, 0.9, 0, 0.0}; }

TEST_CASE("a track without a 3D estimate follows its last box") {
  AssociationCandidate track{"desk", BoxPx{100, 200, 200, 300}, std::nullopt, false};
  const auto assigned = AssociateDetections({Desk({105, 202, 204, 301})}, {track}, 0.3, 0.1);
  REQUIRE(assigned.size() == 1);
  CHECK(assigned[0] == 0);
}

TEST_CASE("with a 3D estimate, the last box alone does not carry a track") {
  // The object left the view to the left (its estimate projects there); a like
  // object further down the same line of sight steps into its last box.
  const BoxPx last{100, 200, 200, 300};
  const Detection behind = Desk({110, 205, 205, 298});
  SECTION("the estimate projects elsewhere: a new object") {
    AssociationCandidate track{"desk", last, BoxPx{0, 200, 60, 320}, true};
    CHECK(AssociateDetections({behind}, {track}, 0.3, 0.1)[0] == -1);
  }
  SECTION("the estimate projects out of the image: a new object") {
    AssociationCandidate track{"desk", last, std::nullopt, true};
    CHECK(AssociateDetections({behind}, {track}, 0.3, 0.1)[0] == -1);
  }
  SECTION("the estimate agrees: the track keeps it") {
    AssociationCandidate track{"desk", last, BoxPx{95, 195, 210, 305}, true};
    CHECK(AssociateDetections({behind}, {track}, 0.3, 0.1)[0] == 0);
  }
}

TEST_CASE("labels must match and the best total overlap wins") {
  const std::vector<AssociationCandidate> candidates = {
      {"chair", BoxPx{100, 200, 200, 300}, std::nullopt, false},
      {"desk", BoxPx{300, 200, 400, 300}, std::nullopt, false},
      {"desk", BoxPx{320, 200, 420, 300}, std::nullopt, false}};
  const auto assigned = AssociateDetections(
      {Desk({100, 200, 200, 300}), Desk({322, 200, 421, 300}), Desk({298, 200, 398, 300})},
      candidates, 0.3, 0.1);
  CHECK(assigned == std::vector<int>{-1, 2, 1});
}

}  // namespace
}  // namespace vireloc
