#include "points/landmark_triangulation.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "points/hamming.hpp"
#include "vireloc/units.hpp"

namespace vireloc::internal {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

double OctaveScale(const PosedFeatures& view, std::uint32_t feature) {
  return std::pow(view.scale_factor, view.features->keypoints[feature].octave);
}

// scale_factor^octave for the octaves ORB uses (std::pow in the inner loop cost more
// than the matching).
struct OctaveScales {
  explicit OctaveScales(double scale_factor) {
    for (int o = 0; o < kLevels; ++o) scale[o] = std::pow(scale_factor, o);
  }
  double operator()(int octave) const {
    return octave >= 0 && octave < kLevels ? scale[octave] : std::pow(scale[1], octave);
  }
  static constexpr int kLevels = 16;
  double scale[kLevels];
};

struct Candidate {
  int best = -1;
  int best_distance = std::numeric_limits<int>::max();
  int second_distance = std::numeric_limits<int>::max();
};

// Best and second-best feature of `b` inside the epipolar band of a's feature i (E maps
// a's rays to b's lines).
VIRELOC_POPCNT_CLONES
Candidate SearchEpipolarBand(const PosedFeatures& a, std::size_t i, const PosedFeatures& b,
                             const Eigen::Matrix3d& E, const OctaveScales& b_scales,
                             const TriangulationOptions& options) {
  Candidate c;
  const Keypoint& ka = a.features->keypoints[i];
  const Eigen::Vector3d line = E * a.normalized[i].homogeneous();
  const double line_norm = std::hypot(line.x(), line.y());
  if (!(line_norm > 0)) return c;
  for (std::size_t j = 0; j < b.normalized.size(); ++j) {
    const Keypoint& kb = b.features->keypoints[j];
    if (std::abs(ka.octave - kb.octave) > options.max_octave_difference) continue;
    const double band = options.epipolar_band_px * b_scales(kb.octave) / b.focal_px;
    if (std::abs(b.normalized[j].homogeneous().dot(line)) > band * line_norm) continue;
    const int distance = HammingDistance(a.features->descriptors[i], b.features->descriptors[j]);
    if (distance < c.best_distance) {
      c.second_distance = c.best_distance;
      c.best_distance = distance;
      c.best = static_cast<int>(j);
    } else if (distance < c.second_distance) {
      c.second_distance = distance;
    }
  }
  return c;
}

struct Ray {
  const PosedFeatures* view;
  std::uint32_t feature;
};

// Linear triangulation of N rays: the point minimizing the algebraic error, from the
// SVD of the 2N x 4 DLT system.
std::optional<Eigen::Vector3d> Triangulate(const std::vector<Ray>& rays) {
  Eigen::MatrixXd A(2 * rays.size(), 4);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const Eigen::Matrix<double, 3, 4> P = rays[k].view->X_WC.inverse().matrix().topRows<3>();
    const Eigen::Vector2d& x = rays[k].view->normalized[rays[k].feature];
    A.row(2 * k) = x.x() * P.row(2) - P.row(0);
    A.row(2 * k + 1) = x.y() * P.row(2) - P.row(1);
  }
  const Eigen::Vector4d h =
      Eigen::JacobiSVD<Eigen::MatrixXd>(A, Eigen::ComputeThinV).matrixV().col(3);
  if (!(std::abs(h.w()) > 1e-12)) return std::nullopt;
  const Eigen::Vector3d p = h.head<3>() / h.w();
  if (!p.allFinite()) return std::nullopt;
  return p;
}

// In front of the camera within the depth range and reprojecting within the noise.
bool Consistent(const Eigen::Vector3d& p_W, const Ray& ray, const TriangulationOptions& options) {
  const PosedFeatures& view = *ray.view;
  const Eigen::Vector3d p_C = view.X_WC.inverse() * p_W;
  if (!(p_C.z() >= options.min_depth_m && p_C.z() <= options.max_depth_m)) return false;
  const double max_px = options.max_reprojection_px * OctaveScale(view, ray.feature);
  return (p_C.hnormalized() - view.normalized[ray.feature]).norm() * view.focal_px <= max_px;
}

// The largest angle between two of the rays, degrees.
double MaxParallaxDeg(const std::vector<Ray>& rays) {
  double min_cos = 1;
  for (std::size_t a = 0; a < rays.size(); ++a) {
    const Eigen::Vector3d ra = rays[a].view->X_WC.linear() *
                               rays[a].view->normalized[rays[a].feature].homogeneous().normalized();
    for (std::size_t b = a + 1; b < rays.size(); ++b) {
      const Eigen::Vector3d rb =
          rays[b].view->X_WC.linear() *
          rays[b].view->normalized[rays[b].feature].homogeneous().normalized();
      min_cos = std::min(min_cos, ra.dot(rb));
    }
  }
  return RadToDeg(std::acos(std::clamp(min_cos, -1.0, 1.0)));
}

// Standard deviation of the point along its worst axis: sqrt of the largest eigenvalue
// of (J^T J)^-1, J the reprojection Jacobian of every ray whitened by its pixel noise.
double PositionSigma(const Eigen::Vector3d& p_W, const std::vector<Ray>& rays,
                     const TriangulationOptions& options) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const Ray& ray : rays) {
    const Pose X_CW = ray.view->X_WC.inverse();
    const Eigen::Vector3d p = X_CW * p_W;
    Eigen::Matrix<double, 2, 3> d_projection;
    d_projection << 1 / p.z(), 0, -p.x() / (p.z() * p.z()), 0, 1 / p.z(), -p.y() / (p.z() * p.z());
    const double sigma_normalized =
        options.bearing_sigma_px * OctaveScale(*ray.view, ray.feature) / ray.view->focal_px;
    const Eigen::Matrix<double, 2, 3> J = d_projection * X_CW.linear() / sigma_normalized;
    information += J.transpose() * J;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(information);
  const double weakest = eigen.eigenvalues().minCoeff();
  return weakest > 0 ? 1 / std::sqrt(weakest) : std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> MatchEpipolar(
    const PosedFeatures& a, const PosedFeatures& b, const TriangulationOptions& options) {
  // p_Cb = R p_Ca + t, so b's epipolar line of a's ray x_a is E x_a with E = [t]x R.
  const Pose X_CbCa = b.X_WC.inverse() * a.X_WC;
  const Eigen::Matrix3d E = Skew(X_CbCa.translation()) * X_CbCa.linear();
  // One-to-one: each b feature goes to the a feature that matched it best.
  std::vector<int> owner(b.normalized.size(), -1), owner_distance(b.normalized.size(), 257);
  const OctaveScales b_scales(b.scale_factor);
  for (std::size_t i = 0; i < a.normalized.size(); ++i) {
    const Candidate c = SearchEpipolarBand(a, i, b, E, b_scales, options);
    if (c.best < 0 || c.best_distance > options.max_hamming_distance) continue;
    if (c.best_distance >= options.ratio * c.second_distance) continue;
    if (c.best_distance < owner_distance[c.best]) {
      owner[c.best] = static_cast<int>(i);
      owner_distance[c.best] = c.best_distance;
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> matches;
  for (std::size_t j = 0; j < owner.size(); ++j) {
    if (owner[j] >= 0) matches.emplace_back(static_cast<std::uint32_t>(owner[j]), j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

std::vector<TriangulatedTrack> TriangulateTracks(const PosedFeatures& key,
                                                 const std::vector<PosedFeatures>& partners,
                                                 const TriangulationOptions& options) {
  std::vector<std::vector<std::pair<int, std::uint32_t>>> seen_in(key.normalized.size());
  for (std::size_t p = 0; p < partners.size(); ++p) {
    for (const auto& [feature, partner_feature] : MatchEpipolar(key, partners[p], options))
      seen_in[feature].emplace_back(static_cast<int>(p), partner_feature);
  }
  std::vector<TriangulatedTrack> tracks;
  for (std::uint32_t i = 0; i < seen_in.size(); ++i) {
    if (static_cast<int>(seen_in[i].size()) + 1 < options.min_views) continue;
    std::vector<Ray> rays{{&key, i}};
    for (const auto& [p, j] : seen_in[i]) rays.push_back({&partners[p], j});
    const double parallax_deg = MaxParallaxDeg(rays);
    if (parallax_deg < options.min_parallax_deg) continue;
    const std::optional<Eigen::Vector3d> p_W = Triangulate(rays);
    if (!p_W) continue;
    const bool consistent = std::all_of(
        rays.begin(), rays.end(), [&](const Ray& ray) { return Consistent(*p_W, ray, options); });
    if (!consistent) continue;
    const double depth_m = (key.X_WC.inverse() * *p_W).z();
    const double sigma_m = PositionSigma(*p_W, rays, options);
    if (!(sigma_m <= options.max_relative_sigma * depth_m)) continue;
    tracks.push_back({i, seen_in[i], *p_W, parallax_deg, sigma_m});
  }
  return tracks;
}

}  // namespace vireloc::internal
