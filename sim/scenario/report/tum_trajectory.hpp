// TUM trajectory files (`t x y z qx qy qz qw` per line, space separated), the format
// `evo` reads: groundtruth.tum and estimate.tum of a run.
#pragma once

#include <string>
#include <vector>

#include "vireloc/frames.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

struct StampedPose {
  double time_s = 0;
  Pose X_WB = Pose::Identity();
};

// One line per pose, a header comment first; fixed precision so equal runs give
// byte-identical files.
std::string FormatTum(const std::vector<StampedPose>& poses);

// Parses FormatTum's output (or any TUM file); comment lines start with '#'.
Result<std::vector<StampedPose>> ParseTum(const std::string& text, const std::string& file);

// Writes FormatTum(poses) to `path` atomically.
Status WriteTum(const std::string& path, const std::vector<StampedPose>& poses);

}  // namespace vireloc::sim
