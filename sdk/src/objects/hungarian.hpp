// Minimum-cost assignment of rows to columns (the Hungarian method with potentials,
// O(n^2 m)), used to associate detections with object tracks.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vireloc::internal {

// `cost` is rows x cols; entries >= `forbidden` may not be assigned. Returns for each
// row the column it is assigned to, or -1 (more rows than columns, or only forbidden
// columns left). The total cost of the allowed pairs is minimal.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost, double forbidden);

}  // namespace vireloc::internal
