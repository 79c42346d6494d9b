#include "sim/scenario/report/tum_trajectory.hpp"

#include <cstdio>
#include <sstream>

#include "vireloc/file_io.hpp"

namespace vireloc::sim {

std::string FormatTum(const std::vector<StampedPose>& poses) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  char line[256];
  for (const StampedPose& pose : poses) {
    const Eigen::Vector3d t = pose.X_WB.translation();
    Eigen::Quaterniond q(pose.X_WB.rotation());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign per rotation, for stable files
    std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", pose.time_s,
                  t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
    text += line;
  }
  return text;
}

Result<std::vector<StampedPose>> ParseTum(const std::string& text, const std::string& file) {
  std::vector<StampedPose> poses;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) {
      return Status::Error(file + ": line " + std::to_string(number) + " = '" + line +
                           "': must be 8 numbers t x y z qx qy qz qw");
    }
    StampedPose pose;
    pose.time_s = t;
    pose.X_WB = Pose::Identity();
    pose.X_WB.translation() = Eigen::Vector3d(x, y, z);
    pose.X_WB.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    poses.push_back(pose);
  }
  return poses;
}

Status WriteTum(const std::string& path, const std::vector<StampedPose>& poses) {
  const std::string text = FormatTum(poses);
  return WriteFileAtomically(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace vireloc::sim
