#include "planning/coverage_planner.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>

#include "planning/boustrophedon.hpp"
#include "planning/ompl_connector.hpp"
#include "planning/path_builder.hpp"
#include "planning/path_metrics.hpp"

namespace vireloc::internal {
namespace {

constexpr int kUnreached = std::numeric_limits<int>::max();

int LargestComponent(const InflationLayer& layer) {
  std::map<int, std::size_t> counts;
  for (int row = 0; row < layer.height(); ++row) {
    for (int col = 0; col < layer.width(); ++col) {
      const int c = layer.Component(GridCell{col, row});
      if (c >= 0) ++counts[c];
    }
  }
  int best = -1;
  std::size_t best_count = 0;
  for (const auto& [c, n] : counts) {
    if (n > best_count) {
      best = c;
      best_count = n;
    }
  }
  return best;
}

std::size_t LaneCount(const std::vector<CoverageCell>& cells) {
  std::size_t n = 0;
  for (const auto& cell : cells) n += cell.lanes.size();
  return n;
}

// Geodesic distances (in blocks, 8-neighbour breadth-first) over blocks that hold at
// least one safe cell: cheap enough to rerun from every cell exit.
class BlockDistances {
 public:
  BlockDistances(const SweepGrid& grid, int block) : grid_(grid), block_(std::max(1, block)) {
    nu_ = (grid.u_size() + block_ - 1) / block_;
    nv_ = (grid.v_size() + block_ - 1) / block_;
    open_.assign(static_cast<std::size_t>(nu_) * nv_, 0);
    for (int u = 0; u < grid.u_size(); ++u) {
      for (int v = 0; v < grid.v_size(); ++v) {
        if (grid.Safe(u, v)) open_[Index(u / block_, v / block_)] = 1;
      }
    }
  }
  void From(int u, int v) {
    distance_.assign(open_.size(), kUnreached);
    std::deque<std::pair<int, int>> queue;
    const int bu = u / block_, bv = v / block_;
    distance_[Index(bu, bv)] = 0;
    queue.emplace_back(bu, bv);
    while (!queue.empty()) {
      const auto [cu, cv] = queue.front();
      queue.pop_front();
      const int d = distance_[Index(cu, cv)] + 1;
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          const int nu = cu + du, nv = cv + dv;
          if (nu < 0 || nv < 0 || nu >= nu_ || nv >= nv_) continue;
          const std::size_t i = Index(nu, nv);
          if (!open_[i] || distance_[i] != kUnreached) continue;
          distance_[i] = d;
          queue.emplace_back(nu, nv);
        }
      }
    }
  }
  int To(int u, int v) const { return distance_[Index(u / block_, v / block_)]; }

 private:
  std::size_t Index(int bu, int bv) const { return static_cast<std::size_t>(bu) * nv_ + bv; }
  const SweepGrid& grid_;
  int block_;
  int nu_ = 0, nv_ = 0;
  std::vector<char> open_;
  std::vector<int> distance_;
};

struct Entry {
  int cell = -1;
  bool from_last_lane = false;  // sweep lanes in decreasing u
  bool start_at_end = false;    // first lane driven from v_end to v_begin
  double cost = std::numeric_limits<double>::max();
};

class CoverageRun {
 public:
  CoverageRun(const InflationLayer& layer, const SweepGrid& grid, std::vector<CoverageCell> cells,
              const MappingPlannerOptions& options, int distance_block)
      : layer_(layer), grid_(grid), cells_(std::move(cells)), options_(options),
        distances_(grid, distance_block), builder_(options.pose_spacing_m, options.spin_every_m),
        visited_(cells_.size(), false) {}

  MappingPath Run(std::optional<Eigen::Vector2d> start_W) {
    bool have_position = false;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    int pu = 0, pv = 0;
    if (start_W) {
      position = *start_W;
      have_position = true;
      const GridCell c = layer_.map().WorldToCellUnchecked(position);
      pu = grid_.transposed() ? c.row : c.col;
      pv = grid_.transposed() ? c.col : c.row;
    }
    for (std::size_t done = 0; done < cells_.size(); ++done) {
      Entry entry = have_position ? NearestEntry(pu, pv, position) : FirstEntry();
      if (entry.cell < 0) break;
      visited_[entry.cell] = true;
      Sweep(entry, &have_position, &position, &pu, &pv);
    }
    MappingPath path = builder_.Finish();
    path.notes = std::move(notes_);
    return path;
  }

 private:
  Eigen::Vector2d PointW(int u, int v) const { return layer_.map().CellCenter(grid_.ToCell(u, v)); }

  Entry FirstEntry() const {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (!visited_[i]) return Entry{static_cast<int>(i), false, false, 0.0};
    }
    return Entry{};
  }

  Entry NearestEntry(int pu, int pv, const Eigen::Vector2d& position) {
    distances_.From(pu, pv);
    Entry best;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      if (visited_[i]) continue;
      for (const bool last : {false, true}) {
        const Lane& lane = last ? cells_[i].lanes.back() : cells_[i].lanes.front();
        for (const bool at_end : {false, true}) {
          const int v = at_end ? lane.v_end : lane.v_begin;
          const int blocks = distances_.To(lane.u, v);
          // Blocks are a coarse measure: break ties (and unreached) by straight distance.
          const double straight_m = (PointW(lane.u, v) - position).norm();
          const double cost = (blocks == kUnreached ? 1e9 : blocks * 1e3) + straight_m;
          if (cost < best.cost) best = Entry{static_cast<int>(i), last, at_end, cost};
        }
      }
    }
    return best;
  }

  bool Connect(const Eigen::Vector2d& from, const Eigen::Vector2d& to, SegmentReason reason,
               const std::string& detail) {
    ConnectionRequest request;
    request.kind = ConnectionKind::kTransit;
    request.iterations = options_.ompl_connect_iterations;
    request.seed = options_.seed + static_cast<std::uint32_t>(connections_++);
    auto polyline = PlanConnection(layer_, from, to, request);
    if (!polyline.ok()) {
      notes_.push_back(detail + ": skipped: " + polyline.message());
      return false;
    }
    builder_.AppendPolyline(*polyline, reason, detail);
    return true;
  }

  void Sweep(const Entry& entry, bool* have_position, Eigen::Vector2d* position, int* pu, int* pv) {
    std::vector<Lane> lanes = cells_[entry.cell].lanes;
    if (entry.from_last_lane) std::reverse(lanes.begin(), lanes.end());
    bool forward = !entry.start_at_end;
    const std::string cell_name = "cell " + std::to_string(entry.cell);
    for (std::size_t i = 0; i < lanes.size(); ++i, forward = !forward) {
      const Lane& lane = lanes[i];
      const Eigen::Vector2d a = PointW(lane.u, forward ? lane.v_begin : lane.v_end);
      const Eigen::Vector2d b = PointW(lane.u, forward ? lane.v_end : lane.v_begin);
      const std::string lane_name = cell_name + " lane " + std::to_string(i);
      if (*have_position && (a - *position).norm() > 1e-9) {
        const SegmentReason reason = i == 0 ? SegmentReason::kCellTransit : SegmentReason::kLaneChange;
        if (!Connect(*position, a, reason, "to " + lane_name)) continue;
      }
      builder_.AppendPolyline({a, b}, SegmentReason::kCoverageSweep, lane_name);
      *have_position = true;
      *position = b;
      *pu = lane.u;
      *pv = forward ? lane.v_end : lane.v_begin;
    }
  }

  const InflationLayer& layer_;
  const SweepGrid& grid_;
  std::vector<CoverageCell> cells_;
  const MappingPlannerOptions& options_;
  BlockDistances distances_;
  PathBuilder builder_;
  std::vector<bool> visited_;
  std::vector<std::string> notes_;
  std::size_t connections_ = 0;
};

}  // namespace

Result<MappingPath> PlanCoveragePath(const InflationLayer& layer, const CoverageOptions& coverage,
                                     const MappingPlannerOptions& options) {
  if (!(coverage.spacing_m > 0.0) || !std::isfinite(coverage.spacing_m)) {
    return Status::Error("coverage.spacing_m = " + std::to_string(coverage.spacing_m) +
                         ": must be a positive number");
  }
  if (coverage.coverage_radius_m < 0.0 || coverage.decomposition_cell_m < 0.0) {
    return Status::Error("coverage: coverage_radius_m and decomposition_cell_m must be >= 0");
  }
  const double res = layer.map().resolution_m();
  const double extent_m = std::max(layer.map().width_cells(), layer.map().height_cells()) * res;
  if (extent_m / coverage.spacing_m > kMaxCoverageLanes) {
    return Status::Error(
        "coverage: the map spans " + std::to_string(extent_m) +
        " m: at spacing_m = " + std::to_string(coverage.spacing_m) + " that is more than " +
        std::to_string(static_cast<int>(kMaxCoverageLanes)) + " sweep lines (kMaxCoverageLanes)");
  }
  int component = -1;
  if (coverage.start_W) {
    if (!layer.IsSafe(*coverage.start_W)) {
      return Status::Error("coverage start " + FormatPoint(*coverage.start_W) +
                           " is outside the map or within the robot radius of an obstacle");
    }
    component = layer.Component(*coverage.start_W);
  } else {
    component = LargestComponent(layer);
  }
  if (component < 0) return Status::Error("coverage: the map has no free space for the robot radius");

  const double block_m = coverage.decomposition_cell_m > 0.0
                             ? coverage.decomposition_cell_m
                             : std::min(0.25 * coverage.spacing_m, 0.25);
  const int block = std::max(1, static_cast<int>(std::lround(block_m / res)));
  const double spacing_cells = coverage.spacing_m / res;
  // Sweep both ways and keep the direction with fewer lanes (fewer turns).
  const SweepGrid vertical(layer, component, false), horizontal(layer, component, true);
  auto vertical_cells = DecomposeBoustrophedon(vertical, block, spacing_cells);
  auto horizontal_cells = DecomposeBoustrophedon(horizontal, block, spacing_cells);
  const bool use_horizontal = LaneCount(horizontal_cells) < LaneCount(vertical_cells);
  const SweepGrid& grid = use_horizontal ? horizontal : vertical;
  auto cells = use_horizontal ? std::move(horizontal_cells) : std::move(vertical_cells);
  if (cells.empty()) return Status::Error("coverage: no free cell of the decomposition grid");

  const int distance_block = std::max(block, static_cast<int>(std::lround(0.5 * coverage.spacing_m / res)));
  CoverageRun run(layer, grid, std::move(cells), options, distance_block);
  MappingPath path = run.Run(coverage.start_W);
  if (path.poses.empty()) return Status::Error("coverage: no lane could be reached");
  if (Status s = CheckPathSafe(layer, path); !s.ok()) return s;
  const double radius_m = coverage.coverage_radius_m > 0.0 ? coverage.coverage_radius_m
                                                           : 0.5 * coverage.spacing_m;
  path.metrics = ComputePathMetrics(layer, path, radius_m);
  return path;
}

}  // namespace vireloc::internal
