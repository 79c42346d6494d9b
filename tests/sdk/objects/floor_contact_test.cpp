// Where a box's lower edge meets the floor, and when it says nothing: a camera 0.9 m
// above the floor looking along +x, a box whose lower edge is the image of a known
// floor point.
#include "objects/floor_contact.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "synthetic_objects.hpp"

namespace vireloc::internal {
namespace {

ObjectObservation LevelView(const Eigen::Vector3d& foot_W) {
  ObjectObservation v;
  v.intrinsics = test::TestIntrinsics();
  v.X_WC = test::ForwardMount({0, 0, 0.9});
  v.floor_z_m = 0.0;
  const Eigen::Vector2d foot_px = test::PixelOf(v.intrinsics, v.X_WC, foot_W);
  v.box = BoxPx{foot_px.x() - 40, foot_px.y() - 120, foot_px.x() + 40, foot_px.y()};
  return v;
}

TEST_CASE("floor contact: the lower edge's ray meets the floor at the foot") {
  const Eigen::Vector3d foot_W(6.0, 0.5, 0.0);
  const auto contact = FloorContactOf(LevelView(foot_W), 2.0, 8.0);
  REQUIRE(contact);
  CHECK((contact->foot_W - foot_W).norm() < 1e-9);
  // 8 px under the horizon at 6 m from 0.9 m up: (r^2 + h^2) / h * 8 / f.
  const double r = std::hypot(6.0, 0.5);
  CHECK(contact->tolerance_m == Approx((r * r + 0.81) / 0.9 * 8.0 / 500.0));
  // The lower edge really moved by 8 px lands about that far off.
  ObjectObservation lifted = LevelView(foot_W);
  lifted.box.y_max_px -= 8.0;
  const auto farther = FloorContactOf(lifted, 2.0, 8.0);
  REQUIRE(farther);
  const double moved_m = (farther->foot_W - foot_W).norm();
  CHECK(moved_m > 0.7 * contact->tolerance_m);
  CHECK(moved_m < 1.5 * contact->tolerance_m);
}

TEST_CASE("floor contact: nothing from a cut, hidden or raised lower edge, or no floor") {
  const ObjectObservation good = LevelView({6.0, 0.5, 0.0});
  ObjectObservation hidden = good;
  hidden.unoccluded.use[3] = false;  // a nearer detection drew it
  CHECK_FALSE(FloorContactOf(hidden, 2.0, 8.0));
  ObjectObservation cut = good;
  cut.box.y_max_px = cut.intrinsics.height_px - 1.0;  // at the image border
  CHECK_FALSE(FloorContactOf(cut, 2.0, 8.0));
  ObjectObservation above = good;
  above.box = BoxPx{300, 100, 340, 200};  // the lower edge above the horizon
  CHECK_FALSE(FloorContactOf(above, 2.0, 8.0));
  ObjectObservation unknown = good;
  unknown.floor_z_m = std::nan("");
  CHECK_FALSE(FloorContactOf(unknown, 2.0, 8.0));
}

}  // namespace
}  // namespace vireloc::internal
