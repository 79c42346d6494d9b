#include "sim/localizer/global_search_3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <utility>

#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

// A cell is ground where its lowest returns form a surface (a few points within this
// band) no higher than this above the map's floor: roofs and canopies are not.
constexpr double kGroundBandM = 0.3;
constexpr int kMinGroundPoints = 3;
constexpr double kMaxAboveFloorM = 2.0;

using CellKey = std::pair<long, long>;

// Per 2D cell, its points.
std::map<CellKey, std::vector<Eigen::Vector3d>> PointsPerCell(
    const std::vector<Eigen::Vector3d>& points_W, double spacing_m) {
  std::map<CellKey, std::vector<Eigen::Vector3d>> cells;
  for (const Eigen::Vector3d& p : points_W) {
    const CellKey key{static_cast<long>(std::floor(p.x() / spacing_m)),
                      static_cast<long>(std::floor(p.y() / spacing_m))};
    cells[key].push_back(p);
  }
  return cells;
}

double FloorHeight(const std::vector<Eigen::Vector3d>& points_W) {
  std::vector<double> z;
  z.reserve(points_W.size());
  for (const Eigen::Vector3d& p : points_W) z.push_back(p.z());
  const std::size_t k = z.size() / 20;  // the 5th percentile: robust to a few low outliers
  std::nth_element(z.begin(), z.begin() + k, z.end());
  return z[k];
}

// Where a robot could stand in a cell: the centroid of its lowest returns, when they
// form ground (the cell's centre may lie outside a wall that clips it).
std::optional<Eigen::Vector3d> GroundSpot(std::vector<Eigen::Vector3d> points, double floor_m) {
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() < b.z(); });
  const double low = points.front().z();
  if (low > floor_m + kMaxAboveFloorM) return std::nullopt;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (; count < static_cast<int>(points.size()) && points[count].z() <= low + kGroundBandM;
       ++count)
    sum += points[count];
  if (count < kMinGroundPoints) return std::nullopt;
  return Eigen::Vector3d(sum.x() / count, sum.y() / count, low);
}

std::vector<Pose> LatticeSeeds(const std::vector<Eigen::Vector3d>& points_W,
                               const GlobalSearchOptions3D& search) {
  const double floor_m = FloorHeight(points_W);
  const int headings = std::max(1, static_cast<int>(std::lround(360.0 / search.heading_step_deg)));
  std::vector<Pose> seeds;
  for (const auto& [key, points] : PointsPerCell(points_W, search.spacing_m)) {
    const std::optional<Eigen::Vector3d> ground = GroundSpot(points, floor_m);
    if (!ground) continue;
    for (int h = 0; h < headings; ++h) {
      Pose seed = PlanarPose(ground->x(), ground->y(), -kPi + 2.0 * kPi * h / headings);
      seed.translation().z() = ground->z();
      seeds.push_back(seed);
    }
  }
  return seeds;
}

}  // namespace

Result<std::unique_ptr<GlobalSearch3D>> GlobalSearch3D::Create(
    const std::vector<Eigen::Vector3d>& map_points_W, const NdtLocalizerOptions3D& options,
    const GlobalSearchOptions3D& search) {
  if (!(search.spacing_m > 0.0) || !(search.heading_step_deg > 0.0) || search.refine_count < 1) {
    return Status::Error(
        "global search: spacing_m and heading_step_deg must be > 0 and refine_count >= 1");
  }
  if (map_points_W.empty()) return Status::Error("global search: the point cloud map is empty");
  auto localizer = NdtLocalizer3D::Create(map_points_W, options);
  if (!localizer.ok()) return Status::Error("global search: " + localizer.message());
  std::vector<Pose> seeds = LatticeSeeds(map_points_W, search);
  if (seeds.empty())
    return Status::Error("global search: the point cloud map has no ground to stand on");
  return std::unique_ptr<GlobalSearch3D>(
      new GlobalSearch3D(std::move(*localizer), std::move(seeds), search));
}

Result<PrimaryLocalization> GlobalSearch3D::Localize(const LidarPoints& scan) const {
  const std::vector<double> scores = localizer_->CoarseScores(seeds_X_WB_, scan);
  std::vector<std::size_t> order(seeds_X_WB_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t keep = std::min<std::size_t>(search_.refine_count, order.size());
  // Best first; ties by index, so the search is deterministic.
  std::partial_sort(order.begin(), order.begin() + keep, order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return scores[a] != scores[b] ? scores[a] > scores[b] : a < b;
                    });
  // Like the 2D search, the best match over the map wins, not the first acceptable one.
  PrimaryLocalization best;
  for (std::size_t i = 0; i < keep; ++i) {
    auto found = localizer_->Localize({seeds_X_WB_[order[i]]}, scan);
    if (!found.ok()) return found.status();
    if (i == 0 || (found->found && (!best.found || found->score > best.score)) ||
        (!best.found && !found->found && found->score > best.score)) {
      best = *found;
    }
  }
  best.guesses_tried = static_cast<int>(keep);
  if (best.found) best.guess_index = -1;  // no guess was given
  return best;
}

std::string GlobalSearch3D::Description() const {
  char text[160];
  std::snprintf(text, sizeof text,
                "NDT from %zu seeds (every %g m of ground, every %g deg), the %d best of a "
                "coarse score registered",
                seeds_X_WB_.size(), search_.spacing_m, search_.heading_step_deg,
                search_.refine_count);
  return text;
}

}  // namespace vireloc::sim
