// ViewFrustum culling is conservative: a box is dropped only if no point of it can
// be drawn (checked against the pinhole projection on sampled box points), and
// boxes clearly behind, beside or beyond the far plane are dropped.
#include <catch2/catch.hpp>

#include <random>

#include "renderers/osmesa/view_frustum.hpp"

namespace vireloc::render {
namespace {

// Camera at (1, 2, 1.2) looking along world +y (C: x right, y down, z forward).
Eigen::Isometry3d CameraPose() {
  Eigen::Matrix3d R_WC;
  R_WC << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = Eigen::Vector3d(1.0, 2.0, 1.2);
  return X_WC;
}

// True if p_W projects inside the image (pixel borders) within [near, far].
bool Drawable(const PinholeModel& pinhole, const Eigen::Isometry3d& X_WC,
              const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  if (p_C.z() < pinhole.near_m || p_C.z() > pinhole.far_m) return false;
  const double u = pinhole.fx_px * p_C.x() / p_C.z() + pinhole.cx_px;
  const double v = pinhole.fy_px * p_C.y() / p_C.z() + pinhole.cy_px;
  return u >= -0.5 && u <= pinhole.width_px - 0.5 && v >= -0.5 && v <= pinhole.height_px - 0.5;
}

TEST_CASE("view frustum keeps visible boxes and drops hidden ones", "[osmesa]") {
  PinholeModel pinhole;
  pinhole.far_m = 50.0;
  const Eigen::Isometry3d X_WC = CameraPose();
  const ViewFrustum frustum(pinhole, X_WC);
  const auto box = [&](Eigen::Vector3f centre, float half_m) {
    return frustum.MayIntersectBox(centre - Eigen::Vector3f::Constant(half_m),
                                   centre + Eigen::Vector3f::Constant(half_m));
  };
  CHECK(box({1.0f, 7.0f, 1.2f}, 0.2f));     // straight ahead
  CHECK(box({1.0f, 2.0f, 1.2f}, 0.5f));     // around the camera itself
  CHECK_FALSE(box({1.0f, -3.0f, 1.2f}, 0.5f));   // behind
  CHECK_FALSE(box({-9.0f, 4.0f, 1.2f}, 0.5f));   // far to the left, near the camera
  CHECK_FALSE(box({1.0f, 7.0f, 12.0f}, 0.5f));   // above the top edge
  CHECK_FALSE(box({1.0f, 60.0f, 1.2f}, 0.5f));   // beyond far
  CHECK(box({1.0f, 51.5f, 1.2f}, 2.0f));    // straddling far
  // A wall-sized box mostly outside but crossing the view is kept.
  CHECK(frustum.MayIntersectBox({-50.0f, 10.0f, 0.0f}, {50.0f, 10.1f, 3.0f}));
}

TEST_CASE("view frustum never drops a box with a drawable point", "[osmesa]") {
  const PinholeModel pinhole;
  const Eigen::Isometry3d X_WC = CameraPose();
  const ViewFrustum frustum(pinhole, X_WC);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> centre(-15.0f, 15.0f), half(0.01f, 2.0f), unit(0.0f, 1.0f);
  int drawable_boxes = 0, dropped_boxes = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3f c(centre(rng) + 1.0f, centre(rng) + 2.0f, centre(rng) + 1.2f);
    const Eigen::Vector3f h(half(rng), half(rng), half(rng));
    const Eigen::Vector3f lo = c - h, hi = c + h;
    bool drawable = false;
    for (int s = 0; s < 200 && !drawable; ++s) {
      const Eigen::Vector3f p(lo.x() + unit(rng) * (hi.x() - lo.x()),
                              lo.y() + unit(rng) * (hi.y() - lo.y()),
                              lo.z() + unit(rng) * (hi.z() - lo.z()));
      drawable = Drawable(pinhole, X_WC, p.cast<double>());
    }
    const bool kept = frustum.MayIntersectBox(lo, hi);
    if (drawable) {
      ++drawable_boxes;
      INFO("box " << lo.transpose() << " .. " << hi.transpose());
      REQUIRE(kept);
    }
    if (!kept) ++dropped_boxes;
  }
  CHECK(drawable_boxes > 100);
  CHECK(dropped_boxes > 1000);  // most random boxes around the camera are not in view
}

}  // namespace
}  // namespace vireloc::render
