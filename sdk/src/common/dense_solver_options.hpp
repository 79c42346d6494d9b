// Ceres settings for the SDK's small dense fits (an ellipsoid, a camera pose): a few
// to a few dozen parameters, so dense QR on one thread, and no logging.
#pragma once

#include <ceres/ceres.h>

namespace vireloc::internal {

inline ceres::Solver::Options DenseSolverOptions(int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

}  // namespace vireloc::internal
