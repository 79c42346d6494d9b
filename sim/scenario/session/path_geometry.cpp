#include "sim/scenario/session/path_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vireloc::sim {
namespace {

Eigen::Vector2d LeftNormal(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d direction = (to - from).normalized();
  return {-direction.y(), direction.x()};
}

// The pose at arc length s along the path.
Pose PoseAt(const Polyline2d& path_W, double s_m) {
  double walked_m = 0.0;
  for (std::size_t i = 0; i + 1 < path_W.size(); ++i) {
    const Eigen::Vector2d segment = path_W[i + 1] - path_W[i];
    const double length_m = segment.norm();
    if (length_m < 1e-12) continue;
    const bool last = i + 2 == path_W.size();
    if (s_m <= walked_m + length_m || last) {
      const double t = std::clamp((s_m - walked_m) / length_m, 0.0, 1.0);
      const Eigen::Vector2d p_W = path_W[i] + t * segment;
      return PlanarPose(p_W.x(), p_W.y(), std::atan2(segment.y(), segment.x()));
    }
    walked_m += length_m;
  }
  return PlanarPose(path_W.front().x(), path_W.front().y(), 0.0);
}

}  // namespace

double PathLength(const Polyline2d& path_W) {
  double length_m = 0.0;
  for (std::size_t i = 0; i + 1 < path_W.size(); ++i)
    length_m += (path_W[i + 1] - path_W[i]).norm();
  return length_m;
}

double DistanceToPath(const Polyline2d& path_W, const Eigen::Vector2d& p_W) {
  double best_m =
      path_W.empty() ? std::numeric_limits<double>::infinity() : (p_W - path_W[0]).norm();
  for (std::size_t i = 0; i + 1 < path_W.size(); ++i) {
    const Eigen::Vector2d a = path_W[i], ab = path_W[i + 1] - a;
    const double t =
        ab.squaredNorm() > 0.0 ? std::clamp((p_W - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best_m = std::min(best_m, (p_W - (a + t * ab)).norm());
  }
  return best_m;
}

std::vector<Polyline2d> OffsetPieces(const Polyline2d& path_W, double offset_m) {
  if (path_W.size() < 2) return {path_W};
  std::vector<Polyline2d> pieces;
  Polyline2d piece{path_W[0] + offset_m * LeftNormal(path_W[0], path_W[1])};
  for (std::size_t i = 1; i + 1 < path_W.size(); ++i) {
    const Eigen::Vector2d n_in = LeftNormal(path_W[i - 1], path_W[i]);
    const Eigen::Vector2d n_out = LeftNormal(path_W[i], path_W[i + 1]);
    if (n_in.dot(n_out) < 0.0) {  // sharper than 90 deg: one piece per side
      piece.push_back(path_W[i] + offset_m * n_in);
      pieces.push_back(std::move(piece));
      piece = {path_W[i] + offset_m * n_out};
      continue;
    }
    const Eigen::Vector2d bisector = (n_in + n_out).normalized();
    // Mitre length so both neighbouring segments end up exactly offset_m away
    // (cos of half the turn is at least cos 45 deg here).
    piece.push_back(path_W[i] + (offset_m / bisector.dot(n_in)) * bisector);
  }
  const std::size_t last = path_W.size() - 1;
  piece.push_back(path_W[last] + offset_m * LeftNormal(path_W[last - 1], path_W[last]));
  pieces.push_back(std::move(piece));
  return pieces;
}

std::vector<Pose> SamplePosesAlong(const Polyline2d& path_W, int count) {
  std::vector<Pose> poses;
  if (path_W.empty() || count <= 0) return poses;
  const double length_m = PathLength(path_W);
  for (int i = 0; i < count; ++i) {
    const double s_m = count == 1 ? 0.5 * length_m : length_m * i / (count - 1);
    poses.push_back(PoseAt(path_W, s_m));
  }
  return poses;
}

std::vector<Pose> SamplePosesAlong(const std::vector<Polyline2d>& pieces_W, int count) {
  std::vector<Pose> poses;
  double total_m = 0.0;
  for (const Polyline2d& piece : pieces_W) total_m += PathLength(piece);
  if (pieces_W.empty() || count <= 0) return poses;
  for (int i = 0; i < count; ++i) {
    double s_m = count == 1 ? 0.5 * total_m : total_m * i / (count - 1);
    std::size_t k = 0;
    while (k + 1 < pieces_W.size() && s_m > PathLength(pieces_W[k]))
      s_m -= PathLength(pieces_W[k++]);
    poses.push_back(PoseAt(pieces_W[k], s_m));
  }
  return poses;
}

std::vector<Pose> PosesEvery(const Polyline2d& path_W, double spacing_m) {
  std::vector<Pose> poses;
  if (path_W.empty() || spacing_m <= 0.0) return poses;
  const double length_m = PathLength(path_W);
  for (double s_m = 0.0; s_m <= length_m + 1e-9; s_m += spacing_m)
    poses.push_back(PoseAt(path_W, s_m));
  return poses;
}

Status CheckOffsetPathInsideMap(const std::string& scenario_file, double offset_m,
                                const std::vector<Pose>& poses_W, const MapBounds& bounds,
                                const FreeSpaceTest& is_free, double clearance_m) {
  for (std::size_t i = 0; i < poses_W.size(); ++i) {
    const Eigen::Vector2d p_W = poses_W[i].translation().head<2>();
    const bool inside = bounds.Contains(p_W);
    const bool free = inside && (!is_free || is_free(p_W.x(), p_W.y(), clearance_m));
    if (free) continue;
    char where[160];
    std::snprintf(where, sizeof(where), "attempt %zu at (%.2f, %.2f) m is %s", i, p_W.x(), p_W.y(),
                  inside ? "inside an obstacle" : "outside the map bounds");
    char value[32];
    std::snprintf(value, sizeof(value), "%g", offset_m);
    return Status::Error(scenario_file + ": relocalization.offset_m = " + value +
                         ": the offset path leaves the map's free space (" + where + ")");
  }
  return Status::Ok();
}

}  // namespace vireloc::sim
