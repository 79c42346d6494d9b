#include "planning/boustrophedon.hpp"

#include <algorithm>
#include <cmath>

namespace vireloc::internal {
namespace {

struct Interval {
  int lo = 0, hi = 0;  // coarse v, inclusive
  int cell = -1;
};

struct RawCell {
  int first_slice = 0;
  std::vector<Interval> intervals;  // one per slice from first_slice
};

bool Overlaps(const Interval& a, const Interval& b) { return a.lo <= b.hi && b.lo <= a.hi; }

// coarse[u][v]: the block is free when every fine cell in it is safe.
std::vector<std::vector<char>> CoarseFree(const SweepGrid& grid, int k, int nu, int nv) {
  std::vector<std::vector<char>> free(nu, std::vector<char>(nv, 1));
  for (int u = 0; u < nu * k; ++u) {
    auto& column = free[u / k];
    for (int v = 0; v < nv * k; ++v) {
      if (column[v / k] && !grid.Safe(u, v)) column[v / k] = 0;
    }
  }
  return free;
}

std::vector<Interval> Runs(const std::vector<char>& column) {
  std::vector<Interval> runs;
  const int n = static_cast<int>(column.size());
  for (int v = 0; v < n;) {
    if (!column[v]) {
      ++v;
      continue;
    }
    const int lo = v;
    while (v < n && column[v]) ++v;
    runs.push_back(Interval{lo, v - 1, -1});
  }
  return runs;
}

std::vector<RawCell> Decompose(const std::vector<std::vector<char>>& free) {
  std::vector<RawCell> cells;
  std::vector<Interval> previous;
  for (int slice = 0; slice < static_cast<int>(free.size()); ++slice) {
    std::vector<Interval> current = Runs(free[slice]);
    for (auto& interval : current) {
      int overlap_count = 0, overlap_index = -1;
      for (int i = 0; i < static_cast<int>(previous.size()); ++i) {
        if (Overlaps(previous[i], interval)) {
          ++overlap_count;
          overlap_index = i;
        }
      }
      bool continues = false;
      if (overlap_count == 1) {
        int back_count = 0;
        for (const auto& other : current) back_count += Overlaps(previous[overlap_index], other);
        continues = back_count == 1;
      }
      if (continues) {
        interval.cell = previous[overlap_index].cell;
      } else {
        interval.cell = static_cast<int>(cells.size());
        cells.push_back(RawCell{slice, {}});
      }
      cells[interval.cell].intervals.push_back(interval);
    }
    previous = std::move(current);
  }
  return cells;
}

// Moves the lane sideways (towards `direction`) while the whole lane stays safe, up to
// max_shift fine cells: the first and last lanes of a cell then hug the obstacle boundary.
void ShiftLane(const SweepGrid& grid, int direction, int max_shift, Lane* lane) {
  for (int i = 0; i < max_shift; ++i) {
    if (!grid.ColumnSafe(lane->u + direction, lane->v_begin, lane->v_end)) break;
    lane->u += direction;
  }
}

void StretchLane(const SweepGrid& grid, int max_stretch, Lane* lane) {
  for (int i = 0; i < max_stretch && grid.Safe(lane->u, lane->v_begin - 1); ++i) --lane->v_begin;
  for (int i = 0; i < max_stretch && grid.Safe(lane->u, lane->v_end + 1); ++i) ++lane->v_end;
}

// The lane of slice `slice` (coarse column) at fine column u, which must lie in the slice.
Lane LaneAt(const SweepGrid& grid, const Interval& interval, int u, int k) {
  Lane lane;
  lane.u = std::min(u, grid.u_size() - 1);
  lane.v_begin = interval.lo * k;
  lane.v_end = std::min((interval.hi + 1) * k - 1, grid.v_size() - 1);
  return lane;
}

CoverageCell LanesOf(const SweepGrid& grid, const RawCell& raw, int k, double spacing_cells) {
  const int slices = static_cast<int>(raw.intervals.size());
  auto slice_centre = [&](int s) { return std::min((raw.first_slice + s) * k + k / 2, grid.u_size() - 1); };
  CoverageCell cell;
  if (static_cast<double>(slices) * k <= spacing_cells) {
    // One lane in the middle covers the whole width.
    Lane lane = LaneAt(grid, raw.intervals[slices / 2], slice_centre(slices / 2), k);
    StretchLane(grid, 2 * k, &lane);
    cell.lanes.push_back(lane);
    return cell;
  }
  // The outer lanes hug the obstacle boundary; the inner ones are spread evenly between
  // them on the fine grid, one fine cell closer than the spacing so the cells midway
  // between two lanes are strictly inside the coverage radius of both.
  Lane first = LaneAt(grid, raw.intervals.front(), slice_centre(0), k);
  Lane last = LaneAt(grid, raw.intervals.back(), slice_centre(slices - 1), k);
  ShiftLane(grid, -1, 2 * k, &first);
  ShiftLane(grid, +1, 2 * k, &last);
  const double span = static_cast<double>(last.u - first.u);
  const int n = std::max(2, static_cast<int>(std::ceil(span / std::max(1.0, spacing_cells - 1.0))) + 1);
  cell.lanes.push_back(first);
  for (int i = 1; i + 1 < n; ++i) {
    const int u = first.u + static_cast<int>(std::lround(i * span / (n - 1)));
    // The slice holding u (u within the cell's fine extent, so the index is in range).
    const int s = std::clamp(u / k - raw.first_slice, 0, slices - 1);
    cell.lanes.push_back(LaneAt(grid, raw.intervals[s], u, k));
  }
  cell.lanes.push_back(last);
  for (Lane& lane : cell.lanes) StretchLane(grid, 2 * k, &lane);
  return cell;
}

}  // namespace

bool SweepGrid::ColumnSafe(int u, int v0, int v1) const {
  for (int v = v0; v <= v1; ++v) {
    if (!Safe(u, v)) return false;
  }
  return true;
}

std::vector<CoverageCell> DecomposeBoustrophedon(const SweepGrid& grid, int block_cells,
                                                 double spacing_cells) {
  const int k = std::max(1, block_cells);
  const int nu = (grid.u_size() + k - 1) / k;
  const int nv = (grid.v_size() + k - 1) / k;
  const auto free = CoarseFree(grid, k, nu, nv);
  std::vector<CoverageCell> cells;
  for (const RawCell& raw : Decompose(free)) cells.push_back(LanesOf(grid, raw, k, spacing_cells));
  return cells;
}

}  // namespace vireloc::internal
