#include "sim/localizer/branch_and_bound_matcher_2d.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::sim {
namespace {

struct Candidate {
  int angle = 0;  // index into the rotated scans
  int dx = 0;     // cell offset of the block's first column
  int dy = 0;
  double score = 0.0;      // upper bound with the prior; at a leaf, the exact prior score
  double raw_score = 0.0;  // the same without the prior
};

// The scan rotated by one search angle and rasterised at the guess translation.
using DiscreteScan = std::vector<Eigen::Vector2i>;

struct SearchSpace {
  std::vector<DiscreteScan> scans;
  std::vector<double> yaws_rad;
  int linear_cells = 0;  // offsets run over [-linear_cells, linear_cells]
  // Prior weight per squared cell of offset and the prior factor per angle index.
  double cell_cost = 0.0;
  std::vector<double> angle_factors;
};

// The smallest |offset| over the block [lo, lo + size) of one axis, in cells.
int NearestOffset(int lo, int size) {
  const int hi = lo + size - 1;
  if (lo <= 0 && hi >= 0) return 0;
  return lo > 0 ? lo : -hi;
}

SearchSpace MakeSearchSpace(double resolution_m, const std::vector<Eigen::Vector2d>& points_B,
                            const GridPose2D& guess_GB, const BranchAndBoundOptions2D& options) {
  std::vector<double> ranges_m;
  for (const Eigen::Vector2d& p : points_B) ranges_m.push_back(p.norm());
  const std::size_t p90 = ranges_m.size() * 9 / 10;
  std::nth_element(ranges_m.begin(), ranges_m.begin() + p90, ranges_m.end());
  const double range_m = std::max(ranges_m[p90], resolution_m);
  const double cell_step_rad = std::acos(
      std::clamp(1.0 - resolution_m * resolution_m / (2.0 * range_m * range_m), -1.0, 1.0));
  const double step_rad =
      std::clamp(cell_step_rad, options.min_angular_step_rad, options.max_angular_step_rad);
  const int half_steps = static_cast<int>(std::ceil(options.angular_window_rad / step_rad));
  SearchSpace space;
  space.linear_cells = static_cast<int>(std::ceil(options.linear_window_m / resolution_m));
  for (int k = -half_steps; k <= half_steps; ++k) {
    const double yaw_rad = guess_GB.yaw_rad + k * step_rad;
    const double c = std::cos(yaw_rad);
    const double s = std::sin(yaw_rad);
    DiscreteScan scan;
    scan.reserve(points_B.size());
    for (const Eigen::Vector2d& p : points_B) {
      const double x = c * p.x() - s * p.y() + guess_GB.x_m;
      const double y = s * p.x() + c * p.y() + guess_GB.y_m;
      scan.emplace_back(static_cast<int>(std::floor(x / resolution_m)),
                        static_cast<int>(std::floor(y / resolution_m)));
    }
    space.scans.push_back(std::move(scan));
    space.yaws_rad.push_back(yaw_rad);
    const double dyaw_rad = k * step_rad;
    space.angle_factors.push_back(
        std::exp(-options.rotation_delta_cost_weight * dyaw_rad * dyaw_rad));
  }
  space.cell_cost = options.translation_delta_cost_weight * resolution_m * resolution_m;
  return space;
}

double Score(const MaxGridPyramid2D& pyramid, int level, const DiscreteScan& scan, int dx,
             int dy) {
  double sum = 0.0;
  for (const Eigen::Vector2i& cell : scan) sum += pyramid.At(level, cell.x() + dx, cell.y() + dy);
  return sum / static_cast<double>(scan.size());
}

class Search {
 public:
  // Leaves whose own (prior-free) score is below `prune_raw_score` are never returned.
  Search(const MaxGridPyramid2D& pyramid, const SearchSpace& space, double prune_raw_score)
      : pyramid_(pyramid), space_(space), prune_raw_score_(prune_raw_score) {}

  // Depth-first: best bounds first, so good leaves arrive early and raise the bar.
  Candidate Run(std::vector<Candidate> candidates, int level, double min_score) {
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    Candidate best{-1, 0, 0, min_score, 0.0};
    for (const Candidate& candidate : candidates) {
      if (candidate.score <= best.score) break;
      if (level == 0) {
        // Sorted: the first above the bar that matches well enough on its own is the
        // best; a nearer leaf with a weak raw score must not shadow a good one.
        if (candidate.raw_score < prune_raw_score_) continue;
        return candidate;
      }
      const Candidate child_best = Run(Children(candidate, level), level - 1, best.score);
      if (child_best.angle >= 0 && child_best.score > best.score) best = child_best;
    }
    return best;
  }

  std::vector<Candidate> TopLevel(int level) {
    const int stride = 1 << level;
    std::vector<Candidate> candidates;
    for (int a = 0; a < static_cast<int>(space_.scans.size()); ++a) {
      for (int dx = -space_.linear_cells; dx <= space_.linear_cells; dx += stride) {
        for (int dy = -space_.linear_cells; dy <= space_.linear_cells; dy += stride) {
          candidates.push_back(MakeCandidate(level, a, dx, dy));
          if (level == 0) best_leaf_score_ = std::max(best_leaf_score_, candidates.back().raw_score);
        }
      }
    }
    return candidates;
  }

  long long scored() const { return scored_; }
  double best_leaf_score() const { return best_leaf_score_; }

 private:
  std::vector<Candidate> Children(const Candidate& parent, int level) {
    const int half = 1 << (level - 1);
    std::vector<Candidate> children;
    for (int ix = 0; ix < 2; ++ix) {
      for (int iy = 0; iy < 2; ++iy) {
        const int dx = parent.dx + ix * half;
        const int dy = parent.dy + iy * half;
        if (dx > space_.linear_cells || dy > space_.linear_cells) continue;
        children.push_back(MakeCandidate(level - 1, parent.angle, dx, dy));
        if (level == 1) best_leaf_score_ = std::max(best_leaf_score_, children.back().raw_score);
      }
    }
    return children;
  }

  // The max-grid bound times the largest prior factor any offset of the block
  // has (its offset nearest the guess): still an upper bound of every leaf below.
  Candidate MakeCandidate(int level, int angle, int dx, int dy) {
    ++scored_;
    const double raw = Score(pyramid_, level, space_.scans[angle], dx, dy);
    const int size = 1 << level;
    const double nx = NearestOffset(dx, size);
    const double ny = NearestOffset(dy, size);
    const double factor =
        space_.angle_factors[angle] * std::exp(-space_.cell_cost * (nx * nx + ny * ny));
    return {angle, dx, dy, raw * factor, raw};
  }

  const MaxGridPyramid2D& pyramid_;
  const SearchSpace& space_;
  double prune_raw_score_;
  long long scored_ = 0;
  double best_leaf_score_ = 0.0;
};

}  // namespace

BranchAndBoundResult2D MatchBranchAndBound2D(const MaxGridPyramid2D& pyramid,
                                             double resolution_m,
                                             const std::vector<Eigen::Vector2d>& points_B,
                                             const GridPose2D& guess_GB,
                                             const BranchAndBoundOptions2D& options) {
  BranchAndBoundResult2D result;
  if (points_B.empty() || pyramid.levels() < 1) return result;
  const SearchSpace space = MakeSearchSpace(resolution_m, points_B, guess_GB, options);
  Search search(pyramid, space, options.prune_score);
  const int top = pyramid.levels() - 1;
  // The bar is on prior scores: lowered by the smallest prior factor in the window,
  // so the prior never hides a leaf whose own score clears prune_score.
  const double window_cells = space.linear_cells;
  const double min_factor =
      *std::min_element(space.angle_factors.begin(), space.angle_factors.end()) *
      std::exp(-space.cell_cost * 2.0 * window_cells * window_cells);
  const Candidate best =
      search.Run(search.TopLevel(top), top, options.prune_score * min_factor);
  result.candidates_scored = search.scored();
  result.best_leaf_score = search.best_leaf_score();
  if (best.angle < 0 || best.raw_score < options.prune_score) return result;
  result.found = true;
  result.score = best.raw_score;
  result.prior_score = best.score;
  result.pose_GB = {guess_GB.x_m + best.dx * resolution_m, guess_GB.y_m + best.dy * resolution_m,
                    space.yaws_rad[best.angle]};
  return result;
}

}  // namespace vireloc::sim
