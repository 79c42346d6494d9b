#include "objects/triple_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "objects/conic_projection.hpp"

namespace vireloc::internal {
namespace {

// A detection paired with one map object: the ray and the plausible ranges along it.
struct PairPrior {
  int object = -1;
  double range_min_m = 0.0, range_max_m = 0.0;
  double range_m = 0.0;  // point estimate from the mean semi-axis, for the ordering
};

// Distance from an ellipsoid of semi-axes in [a_min, a_max] imaged w px wide at depth
// z: w ~ f * 2a / z (up to perspective), so z in [f 2 a_min / w, f 2 a_max / w].
bool DepthRange(const Detection& d, const Ellipsoid& e, const CameraIntrinsics& k,
                const TripleOptions& o, double* z_min, double* z_max, double* z_hat) {
  const double a_min = e.semi_axes_m.minCoeff(), a_max = e.semi_axes_m.maxCoeff();
  const EdgeMask m = UncutEdges(d.box, k.width_px, k.height_px, o.border_margin_px);
  const bool cut_x = !m.use[0] || !m.use[2], cut_y = !m.use[1] || !m.use[3];
  double lo = 0.05, hi = o.max_depth_m;
  const double w = std::max(d.box.width_px(), 1.0), h = std::max(d.box.height_px(), 1.0);
  hi = std::min(hi, k.fx_px * 2 * a_max / w * (1 + o.depth_tolerance));
  hi = std::min(hi, k.fy_px * 2 * a_max / h * (1 + o.depth_tolerance));
  if (!cut_x) lo = std::max(lo, k.fx_px * 2 * a_min / w * (1 - o.depth_tolerance));
  if (!cut_y) lo = std::max(lo, k.fy_px * 2 * a_min / h * (1 - o.depth_tolerance));
  *z_min = lo;
  *z_max = hi;
  const double size_px = std::sqrt(w * h * k.fx_px / k.fy_px);  // in fx units
  *z_hat = std::clamp(k.fx_px * 2 * e.semi_axes_m.mean() / size_px, lo, hi);
  return lo <= hi;
}

// Range of |r_i u_i - r_j u_j| over r_i in [a0, a1], r_j in [b0, b1] (unit rays, cos
// of their angle c). The squared distance is convex, so its maximum is at a corner
// and its minimum on an edge where the free range is the projection clamped.
void DistanceRange(double a0, double a1, double b0, double b1, double c, double* d_min,
                   double* d_max) {
  auto dist = [c](double r, double s) { return std::sqrt(std::max(0.0, r * r + s * s - 2 * r * s * c)); };
  *d_max = std::max({dist(a0, b0), dist(a0, b1), dist(a1, b0), dist(a1, b1)});
  *d_min = std::min({dist(a0, std::clamp(a0 * c, b0, b1)), dist(a1, std::clamp(a1 * c, b0, b1)),
                     dist(std::clamp(b0 * c, a0, a1), b0), dist(std::clamp(b1 * c, a0, a1), b1)});
}

}  // namespace

std::vector<Triple> CandidateTriples(const std::vector<Detection>& detections,
                                     const ObjectMap& map, const CameraIntrinsics& k,
                                     const TripleOptions& options, int* feasible) {
  const int n = static_cast<int>(detections.size());
  const auto& objects = map.objects();
  std::vector<Eigen::Vector3d> rays(n);
  std::vector<std::vector<PairPrior>> priors(n);
  for (int i = 0; i < n; ++i) {
    const Detection& d = detections[i];
    rays[i] = PixelRayC(k, d.box.center_x_px(), d.box.center_y_px());
    for (int a = 0; a < static_cast<int>(objects.size()); ++a) {
      if (objects[a].label != d.label) continue;
      double z_min, z_max, z_hat;
      if (!DepthRange(d, objects[a].ellipsoid, k, options, &z_min, &z_max, &z_hat)) continue;
      priors[i].push_back(
          PairPrior{a, z_min / rays[i].z(), z_max / rays[i].z(), z_hat / rays[i].z()});
    }
  }
  // How badly the pair (i, pi) and (j, pj) fits; infinity when incompatible.
  auto pair_misfit = [&](int i, const PairPrior& pi, int j, const PairPrior& pj) {
    if (pi.object == pj.object) return std::numeric_limits<double>::infinity();
    const Ellipsoid& ea = objects[pi.object].ellipsoid;
    const Ellipsoid& eb = objects[pj.object].ellipsoid;
    const double D = (ea.center_W - eb.center_W).norm();
    double d_min, d_max;
    DistanceRange(pi.range_min_m, pi.range_max_m, pj.range_min_m, pj.range_max_m,
                  rays[i].dot(rays[j]), &d_min, &d_max);
    const double slack = 0.5 * (ea.semi_axes_m.maxCoeff() + eb.semi_axes_m.maxCoeff());
    if (D < d_min - slack || D > d_max + slack) return std::numeric_limits<double>::infinity();
    // Order by how far the point estimates' distance is from the true one.
    const double d_hat = (pi.range_m * rays[i] - pj.range_m * rays[j]).norm();
    return std::abs(d_hat - D) / (D + slack);
  };
  // Pair misfits once: index (i, candidate of i) pairs into a flat table.
  std::vector<int> first(n + 1, 0);
  for (int i = 0; i < n; ++i) first[i + 1] = first[i] + static_cast<int>(priors[i].size());
  const int slots = first[n];
  std::vector<double> table(static_cast<std::size_t>(slots) * slots,
                            std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int a = 0; a < static_cast<int>(priors[i].size()); ++a) {
        for (int b = 0; b < static_cast<int>(priors[j].size()); ++b) {
          table[static_cast<std::size_t>(first[i] + a) * slots + first[j] + b] =
              pair_misfit(i, priors[i][a], j, priors[j][b]);
        }
      }
    }
  }
  auto misfit = [&](int i, int a, int j, int b) {
    return table[static_cast<std::size_t>(first[i] + a) * slots + first[j] + b];
  };
  // Ties broken by enumeration order (the detection and object indices): deterministic.
  auto less = [](const Triple& x, const Triple& y) {
    if (x.misfit != y.misfit) return x.misfit < y.misfit;
    if (x.detection != y.detection) return x.detection < y.detection;
    return x.object < y.object;
  };
  // Memory stays bounded: past 4x the cap, only the best `cap` are kept.
  const std::size_t cap = static_cast<std::size_t>(options.max_triples);
  int count = 0;
  std::vector<Triple> triples;
  auto keep_best = [&] {
    std::nth_element(triples.begin(), triples.begin() + cap, triples.end(), less);
    triples.resize(cap);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int a = 0; a < static_cast<int>(priors[i].size()); ++a) {
        for (int b = 0; b < static_cast<int>(priors[j].size()); ++b) {
          const double m_ij = misfit(i, a, j, b);
          if (!std::isfinite(m_ij)) continue;
          for (int l = j + 1; l < n; ++l) {
            for (int c = 0; c < static_cast<int>(priors[l].size()); ++c) {
              const double m_il = misfit(i, a, l, c);
              const double m_jl = misfit(j, b, l, c);
              if (!std::isfinite(m_il) || !std::isfinite(m_jl)) continue;
              triples.push_back(Triple{{i, j, l},
                                       {priors[i][a].object, priors[j][b].object, priors[l][c].object},
                                       m_ij + m_il + m_jl});
              ++count;
              if (triples.size() >= 4 * cap) keep_best();
            }
          }
        }
      }
    }
  }
  if (feasible != nullptr) *feasible = count;
  if (triples.size() > cap) keep_best();
  std::sort(triples.begin(), triples.end(), less);
  return triples;
}

}  // namespace vireloc::internal
