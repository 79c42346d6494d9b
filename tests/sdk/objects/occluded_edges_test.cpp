// Which box edges a nearer detection may have drawn: a row of like boxes seen along
// the row, a chair in front of a desk, and boxes that do not touch.
#include "objects/occluded_edges.hpp"

#include <catch2/catch.hpp>

namespace vireloc::internal {
namespace {

// Edge order in EdgeMask::use: x_min, y_min, x_max, y_max.
std::vector<bool> Uses(const EdgeMask& m) { return {m.use[0], m.use[1], m.use[2], m.use[3]}; }

TEST_CASE("a nearer box that spans a farther one's height hides the edge it holds") {
  // The near desk (lower foot, taller) ends at x = 200, inside the far desk's box.
  const BoxPx near{50, 150, 200, 400}, far{180, 200, 300, 330};
  const auto masks = UnoccludedEdges({near, far}, 4.0);
  REQUIRE(masks.size() == 2u);
  CHECK(Uses(masks[0]) == std::vector<bool>{true, true, true, true});  // nothing is in front of it
  CHECK(Uses(masks[1]) ==
        std::vector<bool>{false, true, true, true});  // its left edge is the near desk's
  // Mirrored: the near box on the right hides the far box's right edge.
  const BoxPx near_right{290, 150, 450, 400};
  const auto mirrored = UnoccludedEdges({far, near_right}, 4.0);
  CHECK(Uses(mirrored[0]) == std::vector<bool>{true, true, false, true});
}

TEST_CASE("a nearer box spanning a farther one's width hides its lower edge") {
  const BoxPx desk{100, 200, 300, 330}, chair{90, 260, 310, 420};  // the chair's foot is lower
  const auto masks = UnoccludedEdges({desk, chair}, 4.0);
  CHECK(Uses(masks[0]) == std::vector<bool>{true, true, true, false});
  CHECK(Uses(masks[1]) == std::vector<bool>{true, true, true, true});
}

TEST_CASE("boxes that do not overlap, or a narrower box in front, hide nothing") {
  const BoxPx a{50, 150, 200, 400}, b{260, 200, 380, 330};  // apart
  for (const EdgeMask& m : UnoccludedEdges({a, b}, 4.0)) CHECK(m.count() == 4);
  // A small near object inside a big far one spans neither its height nor its width.
  const BoxPx cabinet{100, 50, 400, 380}, plant{200, 300, 260, 420};
  for (const EdgeMask& m : UnoccludedEdges({cabinet, plant}, 4.0)) CHECK(m.count() == 4);
  // Feet at the same height (within the margin): neither is nearer.
  const BoxPx left{50, 150, 210, 400}, right{190, 150, 350, 402};
  for (const EdgeMask& m : UnoccludedEdges({left, right}, 4.0)) CHECK(m.count() == 4);
  CHECK(UnoccludedEdges(std::vector<BoxPx>{}, 4.0).empty());
}

}  // namespace
}  // namespace vireloc::internal
