#include "sim/localizer/ndt_localizer_3d.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_set>

#include "sim/localizer/dense_solver_options.hpp"
#include "sim/localizer/voxel_key_3d.hpp"

namespace vireloc::sim {
namespace {

constexpr double kChi2Inlier3Dof = 7.815;  // 95% of a 3-dof chi-square
// A re-association round that moves the pose less than this ends its pyramid level.
constexpr double kConvergedStepM = 2e-3;
constexpr double kConvergedStepRad = 2e-4;

// Point-to-distribution residual: L (R p_B + t - mean), Mahalanobis in the voxel.
struct PointToDistributionCost {
  Eigen::Vector3d p_B;
  Eigen::Vector3d mean_W;
  Eigen::Matrix3d sqrt_information;

  template <typename T>
  bool operator()(const T* const rotation, const T* const translation, T* residuals) const {
    const T p[3] = {T(p_B.x()), T(p_B.y()), T(p_B.z())};
    T q[3];
    ceres::AngleAxisRotatePoint(rotation, p, q);
    T d[3];
    for (int k = 0; k < 3; ++k) d[k] = q[k] + translation[k] - mean_W[k];
    for (int r = 0; r < 3; ++r) {
      residuals[r] = sqrt_information(r, 0) * d[0] + sqrt_information(r, 1) * d[1] +
                     sqrt_information(r, 2) * d[2];
    }
    return true;
  }
};

std::vector<Eigen::Vector3d> ThinnedPointsInBase(const LidarPoints& scan, double max_range_m,
                                                 double voxel_m) {
  std::vector<Eigen::Vector3d> points_B;
  std::unordered_set<std::uint64_t> seen;
  for (const Eigen::Vector3d& p_L : scan.points_L) {
    if (!p_L.allFinite() || p_L.norm() > max_range_m) continue;
    const Eigen::Vector3d p_B = scan.X_BL * p_L;
    if (!seen.insert(VoxelKey3D(p_B, voxel_m)).second) continue;
    points_B.push_back(p_B);
  }
  return points_B;
}

// One point per voxel of `voxel_m` (the first seen), for the coarse pyramid levels:
// a 6 m voxel's Gaussian gains nothing from a scan point every 0.3 m, and the fit
// costs time per point.
std::vector<Eigen::Vector3d> Thinned(const std::vector<Eigen::Vector3d>& points_B, double voxel_m) {
  std::vector<Eigen::Vector3d> thinned;
  std::unordered_set<std::uint64_t> seen;
  for (const Eigen::Vector3d& p_B : points_B) {
    if (seen.insert(VoxelKey3D(p_B, voxel_m)).second) thinned.push_back(p_B);
  }
  return thinned;
}

// One Ceres fit with the voxel associations of the current pose.
void RegisterOnce(const NdtMap3D& map, const std::vector<Eigen::Vector3d>& points_B,
                  double rotation[3], double translation[3]) {
  ceres::Problem problem;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(Eigen::Vector3d(rotation[0], rotation[1], rotation[2]).norm(),
                                              Eigen::Vector3d(rotation[0], rotation[1], rotation[2]).normalized())
                                .toRotationMatrix();
  const Eigen::Vector3d t(translation[0], translation[1], translation[2]);
  int residuals = 0;
  for (const Eigen::Vector3d& p_B : points_B) {
    const NdtMap3D::Cell* cell = map.Find(R * p_B + t);
    if (cell == nullptr) continue;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PointToDistributionCost, 3, 3, 3>(
            new PointToDistributionCost{p_B, cell->mean_W, cell->sqrt_information}),
        new ceres::CauchyLoss(1.0), rotation, translation);
    ++residuals;
  }
  if (residuals < 10) return;
  const ceres::Solver::Options options = DenseSolverOptions(5);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
}

Pose ToPose(const double rotation[3], const double translation[3]) {
  const Eigen::Vector3d aa(rotation[0], rotation[1], rotation[2]);
  Pose X = Pose::Identity();
  X.linear() = aa.norm() > 1e-12 ? Eigen::AngleAxisd(aa.norm(), aa.normalized()).toRotationMatrix()
                                 : Eigen::Matrix3d::Identity();
  X.translation() = Eigen::Vector3d(translation[0], translation[1], translation[2]);
  return X;
}

// Inlier ratios of all points and of the structure points (p_B.z above the floor).
struct InlierRatios {
  double all = 0.0;
  double structure = 0.0;
};

InlierRatios ComputeInlierRatios(const NdtMap3D& map, const std::vector<Eigen::Vector3d>& points_B,
                                 const Pose& X_WB, double structure_min_height_m) {
  int inliers = 0, structure = 0, structure_inliers = 0;
  for (const Eigen::Vector3d& p_B : points_B) {
    const bool is_structure = p_B.z() > structure_min_height_m;
    structure += is_structure ? 1 : 0;
    const Eigen::Vector3d p_W = X_WB * p_B;
    const NdtMap3D::Cell* cell = map.Find(p_W);
    if (cell == nullptr) continue;
    const Eigen::Vector3d d = p_W - cell->mean_W;
    const bool inlier = d.dot(cell->information * d) < kChi2Inlier3Dof;
    inliers += inlier ? 1 : 0;
    structure_inliers += inlier && is_structure ? 1 : 0;
  }
  InlierRatios ratios;
  ratios.all = static_cast<double>(inliers) / static_cast<double>(points_B.size());
  ratios.structure = structure > 0 ? static_cast<double>(structure_inliers) / structure : 0.0;
  return ratios;
}

int StructurePointCount(const std::vector<Eigen::Vector3d>& points_B, double structure_min_height_m) {
  return static_cast<int>(std::count_if(points_B.begin(), points_B.end(),
                                        [&](const Eigen::Vector3d& p_B) { return p_B.z() > structure_min_height_m; }));
}

}  // namespace

struct NdtLocalizer3D::Impl {
  NdtLocalizerOptions3D options;
  std::vector<NdtMap3D> maps;  // coarse to fine
};

NdtLocalizer3D::NdtLocalizer3D(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
NdtLocalizer3D::~NdtLocalizer3D() = default;

Result<std::unique_ptr<NdtLocalizer3D>> NdtLocalizer3D::Create(
    const std::vector<Eigen::Vector3d>& map_points_W, const NdtLocalizerOptions3D& options) {
  if (options.voxel_sizes_m.empty()) {
    return Status::Error("ndt_localizer.voxel_sizes_m: empty: needs at least one size");
  }
  if (!(options.min_inlier_ratio > 0.0 && options.min_inlier_ratio <= 1.0)) {
    return Status::Error("ndt_localizer.min_inlier_ratio = " +
                         std::to_string(options.min_inlier_ratio) + ": must be in (0, 1]");
  }
  if (!(options.scan_voxel_size_m > 0.0) || options.iterations_per_level < 1) {
    return Status::Error("ndt_localizer: scan_voxel_size_m must be > 0 and iterations_per_level >= 1");
  }
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  for (double voxel_m : options.voxel_sizes_m) {
    auto map = NdtMap3D::Build(map_points_W, voxel_m, options.min_points_per_voxel);
    if (!map.ok()) return map.status();
    impl->maps.push_back(std::move(map.value()));
  }
  return std::unique_ptr<NdtLocalizer3D>(new NdtLocalizer3D(std::move(impl)));
}

std::vector<double> NdtLocalizer3D::CoarseScores(const std::vector<Pose>& candidates_X_WB,
                                                 const LidarPoints& scan) const {
  const NdtLocalizerOptions3D& options = impl_->options;
  std::vector<double> scores(candidates_X_WB.size(), 0.0);
  const std::vector<Eigen::Vector3d> points_B =
      ThinnedPointsInBase(scan, options.max_point_range_m, options.scan_voxel_size_m);
  if (static_cast<int>(points_B.size()) < options.min_points) return scores;
  const NdtMap3D& coarse = impl_->maps.front();
  const double voxel_m = coarse.voxel_size_m() / 4.0;
  const std::vector<Eigen::Vector3d> coarse_points_B =
      voxel_m > options.scan_voxel_size_m ? Thinned(points_B, voxel_m) : points_B;
  for (std::size_t i = 0; i < candidates_X_WB.size(); ++i) {
    const InlierRatios ratios = ComputeInlierRatios(coarse, coarse_points_B, candidates_X_WB[i],
                                                    options.structure_min_height_m);
    scores[i] = std::min(ratios.all, ratios.structure);
  }
  return scores;
}

Result<PrimaryLocalization> NdtLocalizer3D::Localize(const std::vector<Pose>& guesses_X_WB,
                                                     const LidarPoints& scan) const {
  const NdtLocalizerOptions3D& options = impl_->options;
  for (std::size_t i = 0; i < guesses_X_WB.size(); ++i) {
    if (!guesses_X_WB[i].matrix().allFinite()) {
      return Status::Error("ndt_localizer: guesses_X_WB[" + std::to_string(i) + "] is not finite");
    }
  }
  PrimaryLocalization result;
  result.min_score = options.min_inlier_ratio;
  const std::vector<Eigen::Vector3d> points_B =
      ThinnedPointsInBase(scan, options.max_point_range_m, options.scan_voxel_size_m);
  if (static_cast<int>(points_B.size()) < options.min_points) {
    result.reason = "scan has " + std::to_string(points_B.size()) +
                    " usable points, needs >= " + std::to_string(options.min_points);
    return result;
  }
  const int structure_points = StructurePointCount(points_B, options.structure_min_height_m);
  if (structure_points < options.min_structure_points) {
    result.reason = "scan has " + std::to_string(structure_points) + " points above the floor, needs >= " +
                    std::to_string(options.min_structure_points) + " to verify a pose";
    return result;
  }
  // Per pyramid level: the scan at a quarter of the level's voxel size (never finer
  // than scan_voxel_size_m).
  std::vector<std::vector<Eigen::Vector3d>> level_points_B;
  for (const NdtMap3D& map : impl_->maps) {
    const double voxel_m = map.voxel_size_m() / 4.0;
    level_points_B.push_back(voxel_m > options.scan_voxel_size_m ? Thinned(points_B, voxel_m) : points_B);
  }
  for (std::size_t i = 0; i < guesses_X_WB.size(); ++i) {
    ++result.guesses_tried;
    const Pose& guess = guesses_X_WB[i];
    const Eigen::AngleAxisd aa(guess.linear());
    const Eigen::Vector3d r = aa.angle() * aa.axis();
    double rotation[3] = {r.x(), r.y(), r.z()};
    double translation[3] = {guess.translation().x(), guess.translation().y(),
                             guess.translation().z()};
    for (std::size_t level = 0; level < impl_->maps.size(); ++level) {
      for (int k = 0; k < options.iterations_per_level; ++k) {
        const Pose before = ToPose(rotation, translation);
        RegisterOnce(impl_->maps[level], level_points_B[level], rotation, translation);
        // Converged at this level: the associations will not change, more rounds
        // only cost time.
        const Pose after = ToPose(rotation, translation);
        if ((after.translation() - before.translation()).norm() < kConvergedStepM &&
            Eigen::AngleAxisd(before.linear().transpose() * after.linear()).angle() < kConvergedStepRad) {
          break;
        }
      }
    }
    const Pose X_WB = ToPose(rotation, translation);
    const double correction_m = (X_WB.translation() - guess.translation()).norm();
    const InlierRatios ratios =
        ComputeInlierRatios(impl_->maps.back(), points_B, X_WB, options.structure_min_height_m);
    const double ratio = std::min(ratios.all, ratios.structure);
    result.score = std::max(result.score, ratio);
    if (ratio >= options.min_inlier_ratio && correction_m <= options.max_correction_m) {
      result.found = true;
      result.score = ratio;
      result.guess_index = static_cast<int>(i);
      result.X_WB = X_WB;
      return result;
    }
  }
  std::ostringstream reason;
  reason << "no guess of " << guesses_X_WB.size() << " reached inlier ratio (all and structure points) "
         << options.min_inlier_ratio << " within " << options.max_correction_m
         << " m (best " << result.score << ")";
  result.reason = reason.str();
  return result;
}

}  // namespace vireloc::sim
