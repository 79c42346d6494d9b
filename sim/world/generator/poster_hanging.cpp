#include "sim/world/generator/poster_hanging.hpp"

#include <cmath>

namespace vireloc::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEndClearance_m = 0.3;  // from a face's ends (corners, wall joints)
constexpr double kSpacing_m = 0.8;       // free wall between two posters on one face
constexpr double kFaceOffset_m = 0.01;   // in front of the surface: no depth fighting
constexpr int kTriesPerPoster = 60;

double UsableLength(const WallFace& face) {
  double length_m = face.length_m();
  for (const auto& [from_m, to_m] : face.openings_m) length_m -= to_m - from_m;
  return std::max(0.0, length_m);
}

struct Hung {
  std::size_t face;
  double along_m;
  double width_m;
};

// The space in front of the poster a robot looks through: nothing may stand in it.
OrientedBox ViewBox(const WallFace& face, double along_m, double width_m, double z_m,
                    double height_m) {
  OrientedBox box;
  box.center_m = face.At(along_m) + face.normal * 0.27;
  box.yaw_rad = face.facing_deg() * kPi / 180.0;
  box.size_m = Eigen::Vector3d(0.5, width_m + 0.2, height_m);
  box.z_min_m = z_m - 0.5 * height_m;
  return box;
}

// A face drawn with probability proportional to its usable length.
std::size_t DrawFace(const std::vector<WallFace>& faces, double total_m, SeededRandom& rng) {
  double target_m = rng.Uniform(0.0, total_m);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    target_m -= UsableLength(faces[i]);
    if (target_m < 0.0) return i;
  }
  return faces.size() - 1;
}

}  // namespace

PosterStats HangPosters(LayoutCanvas& canvas, const std::vector<std::string>& photo_materials,
                        double posters_per_10m, SeededRandom& rng) {
  PosterStats stats;
  const std::vector<WallFace>& faces = canvas.faces();
  for (const WallFace& face : faces) stats.wall_length_m += UsableLength(face);
  stats.wanted = static_cast<int>(std::lround(posters_per_10m * stats.wall_length_m / 10.0));
  if (stats.wanted == 0 || stats.wall_length_m <= 0.0) return stats;
  std::vector<Hung> hung;
  for (int poster = 0; poster < stats.wanted; ++poster) {
    for (int attempt = 0; attempt < kTriesPerPoster; ++attempt) {
      const std::size_t f = DrawFace(faces, stats.wall_length_m, rng);
      const WallFace& face = faces[f];
      const double width_m = RoundToMillimetre(rng.UniformStep(0.6, 1.4, 0.1));
      const double height_m = RoundToMillimetre(width_m * rng.UniformStep(0.6, 0.8, 0.05));
      const double z_m = RoundToMillimetre(
          std::min(rng.UniformStep(1.3, 1.7, 0.05), face.height_m - 0.5 * height_m - 0.2));
      const double low_m = kEndClearance_m + 0.5 * width_m;
      const double high_m = face.length_m() - low_m;
      if (high_m <= low_m) continue;
      const double along_m = rng.Uniform(low_m, high_m);
      if (face.InOpening(along_m - 0.5 * width_m - 0.2, along_m + 0.5 * width_m + 0.2)) continue;
      bool crowded = false;
      for (const Hung& other : hung) {
        crowded |= other.face == f &&
                   std::abs(other.along_m - along_m) < 0.5 * (other.width_m + width_m) + kSpacing_m;
      }
      if (crowded || canvas.Blocked(ViewBox(face, along_m, width_m, z_m, height_m))) continue;
      const Eigen::Vector2d p = face.At(along_m) + face.normal * kFaceOffset_m;
      Poster item;
      item.name = canvas.UniqueName("poster");
      item.center_m = Eigen::Vector3d(RoundToMillimetre(p.x()), RoundToMillimetre(p.y()), z_m);
      item.facing_deg = RoundToMillimetre(face.facing_deg());
      item.size_m = Eigen::Vector2d(width_m, height_m);
      item.material = rng.Pick(photo_materials);
      canvas.scene().posters.push_back(item);
      hung.push_back({f, along_m, width_m});
      ++stats.hung;
      break;
    }
  }
  return stats;
}

}  // namespace vireloc::sim
