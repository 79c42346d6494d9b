// The closed-form projection C* = P Q* P^T against a brute-force silhouette, and its
// degenerate cases.
#include <catch2/catch.hpp>

#include <cmath>

#include "synthetic_objects.hpp"
#include "vireloc/ellipsoid.hpp"

namespace vireloc {
namespace {

// Box of the projections of densely sampled surface points: the silhouette's box.
BoxPx BruteForceBox(const Ellipsoid& e, const CameraIntrinsics& k, const Pose& X_WC) {
  const Pose X_CW = X_WC.inverse();
  BoxPx b{1e9, 1e9, -1e9, -1e9};
  const int n = 1500;
  for (int i = 0; i <= n; ++i) {
    const double theta = M_PI * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = M_PI * j / n;
      const Eigen::Vector3d p_O(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                std::cos(theta));
      const Eigen::Vector3d p_C =
          X_CW * (e.center_W + e.R_WO * p_O.cwiseProduct(e.semi_axes_m));
      const double u = k.fx_px * p_C.x() / p_C.z() + k.cx_px;
      const double v = k.fy_px * p_C.y() / p_C.z() + k.cy_px;
      b.x_min_px = std::min(b.x_min_px, u);
      b.x_max_px = std::max(b.x_max_px, u);
      b.y_min_px = std::min(b.y_min_px, v);
      b.y_max_px = std::max(b.y_max_px, v);
    }
  }
  return b;
}

TEST_CASE("projected ellipse box matches the brute-force silhouette") {
  const CameraIntrinsics k = test::TestIntrinsics();
  const Ellipsoid e = test::MakeEllipsoid({1.0, 2.0, 0.8}, {0.6, 0.3, 0.4}, 0.7, 0.4);
  const Pose views[] = {test::LookAt({-2.0, -1.5, 1.5}, {1.0, 2.0, 0.8}),
                        test::LookAt({4.0, 2.5, 1.2}, {0.6, 2.3, 1.0}),
                        test::LookAt({1.2, -1.0, 0.5}, {1.5, 2.0, 0.9})};
  for (const Pose& X_WC : views) {
    const auto projected = ProjectEllipsoid(e, k, X_WC);
    REQUIRE(projected.ok());
    const BoxPx brute = BruteForceBox(e, k, X_WC);
    CHECK(projected->box.x_min_px == Approx(brute.x_min_px).margin(0.5));
    CHECK(projected->box.x_max_px == Approx(brute.x_max_px).margin(0.5));
    CHECK(projected->box.y_min_px == Approx(brute.y_min_px).margin(0.5));
    CHECK(projected->box.y_max_px == Approx(brute.y_max_px).margin(0.5));
    // The ellipse centre differs from the image of the 3D centre (the P3P bias).
    CHECK(projected->box.width_px() > 10.0);
  }
}

TEST_CASE("projection of an ellipsoid behind, around or across the camera fails") {
  const CameraIntrinsics k = test::TestIntrinsics();
  const Ellipsoid e = test::MakeEllipsoid({0, 0, 1}, {0.5, 0.5, 0.5}, 0.0);
  const Pose facing = test::LookAt({-3, 0, 1}, {0, 0, 1});
  CHECK(ProjectEllipsoid(e, k, facing).ok());
  const Pose away = test::LookAt({-3, 0, 1}, {-6, 0, 1});
  const auto behind = ProjectEllipsoid(e, k, away);
  REQUIRE_FALSE(behind.ok());
  CHECK_THAT(behind.message(), Catch::Contains("behind"));
  const auto inside = ProjectEllipsoid(e, k, test::LookAt({0.1, 0, 1}, {3, 0, 1}));
  REQUIRE_FALSE(inside.ok());
  CHECK_THAT(inside.message(), Catch::Contains("inside"));
  // The camera beside the ellipsoid, looking sideways: the principal plane cuts it.
  const auto across = ProjectEllipsoid(e, k, test::LookAt({0, -0.7, 1}, {3, -0.7, 1}));
  REQUIRE_FALSE(across.ok());
  CHECK_THAT(across.message(), Catch::Contains("principal plane"));
}

}  // namespace
}  // namespace vireloc
