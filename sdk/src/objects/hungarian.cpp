// Hungarian method with row/column potentials on a square matrix padded from the
// rectangular one: forbidden pairs and padding get a cost larger than any sum of
// allowed costs, so they are used only when nothing else fits and are dropped after.
#include "objects/hungarian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vireloc::internal {

std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost, double forbidden) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  std::vector<int> row_to_col(rows, -1);
  if (rows == 0 || cols == 0) return row_to_col;
  const int n = std::max(rows, cols);
  double max_allowed = 0.0;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      if (cost(i, j) < forbidden) max_allowed = std::max(max_allowed, std::abs(cost(i, j)));
    }
  }
  const double big = (max_allowed + 1.0) * (n + 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Constant(n, n, big);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      if (cost(i, j) < forbidden) a(i, j) = cost(i, j);
    }
  }
  // 1-based arrays; column 0 is the virtual start of each augmenting path.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> col_owner(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    col_owner[0] = i;
    int j0 = 0;
    std::vector<double> min_slack(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const int i0 = col_owner[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double slack = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (slack < min_slack[j]) {
          min_slack[j] = slack;
          way[j] = j0;
        }
        if (min_slack[j] < delta) {
          delta = min_slack[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[col_owner[j]] += delta;
          v[j] -= delta;
        } else {
          min_slack[j] -= delta;
        }
      }
      j0 = j1;
    } while (col_owner[j0] != 0);
    do {  // flip the augmenting path
      const int j1 = way[j0];
      col_owner[j0] = col_owner[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= n; ++j) {
    const int i = col_owner[j] - 1;
    if (i < rows && j - 1 < cols && cost(i, j - 1) < forbidden) row_to_col[i] = j - 1;
  }
  return row_to_col;
}

}  // namespace vireloc::internal
