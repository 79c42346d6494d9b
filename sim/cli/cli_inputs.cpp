#include "sim/cli/cli_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "vireloc/file_io.hpp"

namespace vireloc::cli {

Result<std::vector<double>> ParseNumberList(const std::string& flag, const std::string& text,
                                            std::size_t count, const std::string& rule) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value)) {
      return Status::Error(flag + " = " + text + ": " + rule);
    }
    values.push_back(value);
    start = comma + 1;
  }
  if (values.size() != count) return Status::Error(flag + " = " + text + ": " + rule);
  return values;
}

Result<Pose> ParseMountingPose(const std::string& text) {
  const std::string rule = "must be x,y,z,qx,qy,qz,qw with a unit quaternion";
  auto v = ParseNumberList("--X_BC", text, 7, rule);
  if (!v.ok()) return v.status();
  const Eigen::Quaterniond q((*v)[6], (*v)[3], (*v)[4], (*v)[5]);
  if (std::abs(q.norm() - 1.0) > 1e-3) return Status::Error("--X_BC = " + text + ": " + rule);
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  return X;
}

}  // namespace vireloc::cli
