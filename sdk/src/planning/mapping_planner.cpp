#include "vireloc/mapping_planner.hpp"

#include <chrono>
#include <cmath>

#include "planning/coverage_planner.hpp"
#include "planning/mapping_planner_impl.hpp"
#include "planning/ompl_connector.hpp"
#include "planning/path_builder.hpp"
#include "planning/path_metrics.hpp"

namespace vireloc {
namespace {

using internal::FormatPoint;

double ElapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

Status CheckPositive(const char* field, double value) {
  if (value > 0.0 && std::isfinite(value)) return Status::Ok();
  return Status::Error(std::string("planner options: ") + field + " = " + std::to_string(value) +
                       ": must be a positive number");
}

}  // namespace

Status ValidateMappingPlannerOptions(const MappingPlannerOptions& o) {
  for (const auto& [field, value] :
       {std::pair{"robot_radius_m", o.robot_radius_m}, {"inflation_decay_m", o.inflation_decay_m},
        {"pose_spacing_m", o.pose_spacing_m}, {"coverage_radius_m", o.coverage_radius_m}}) {
    if (Status s = CheckPositive(field, value); !s.ok()) return s;
  }
  if (!(o.spin_every_m >= 0.0) || !std::isfinite(o.spin_every_m)) {
    return Status::Error("planner options: spin_every_m = " + std::to_string(o.spin_every_m) +
                         ": must be >= 0 (0 = no spins)");
  }
  if (o.ompl_iterations <= 0 || o.ompl_connect_iterations <= 0) {
    return Status::Error("planner options: ompl_iterations and ompl_connect_iterations must be > 0");
  }
  if (!(o.clearance_weight >= 0.0) || !std::isfinite(o.clearance_weight)) {
    return Status::Error("planner options: clearance_weight = " + std::to_string(o.clearance_weight) +
                         ": must be >= 0");
  }
  return Status::Ok();
}

MappingPlanner::MappingPlanner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MappingPlanner::~MappingPlanner() = default;
MappingPlanner::MappingPlanner(MappingPlanner&&) noexcept = default;
MappingPlanner& MappingPlanner::operator=(MappingPlanner&&) noexcept = default;

Result<MappingPlanner> MappingPlanner::Create(const GridMap& map,
                                              const MappingPlannerOptions& options) {
  if (Status s = map.Validate(); !s.ok()) return s;
  if (Status s = ValidateMappingPlannerOptions(options); !s.ok()) return s;
  const long long cells = static_cast<long long>(map.width_cells()) * map.height_cells();
  if (cells > kMaxPlanningCells) {
    return Status::Error("mapping planner: the grid has " + std::to_string(map.width_cells()) +
                         " x " + std::to_string(map.height_cells()) + " = " +
                         std::to_string(cells) + " cells, more than the limit of " +
                         std::to_string(kMaxPlanningCells) +
                         " (kMaxPlanningCells, about 600 MB): crop the map or coarsen it");
  }
  return MappingPlanner(std::make_unique<Impl>(map, options));
}

const GridMap& MappingPlanner::map() const { return impl_->map; }
const MappingPlannerOptions& MappingPlanner::options() const { return impl_->options; }
bool MappingPlanner::IsSafe(const Eigen::Vector2d& p_W) const { return impl_->layer.IsSafe(p_W); }
double MappingPlanner::ClearanceAt(const Eigen::Vector2d& p_W) const {
  return impl_->layer.ObstacleDistanceM(p_W);
}

PathMetrics MappingPlanner::Evaluate(const MappingPath& path, double coverage_radius_m) const {
  return internal::ComputePathMetrics(impl_->layer, path, coverage_radius_m);
}

Result<MappingPath> MappingPlanner::PlanLane(const Eigen::Vector2d& from_W,
                                             const Eigen::Vector2d& to_W) const {
  const auto start = std::chrono::steady_clock::now();
  internal::ConnectionRequest request;
  request.kind = internal::ConnectionKind::kOptimal;
  request.iterations = impl_->options.ompl_iterations;
  request.seed = impl_->options.seed;
  request.clearance_weight = impl_->options.clearance_weight;
  auto polyline = internal::PlanConnection(impl_->layer, from_W, to_W, request);
  if (!polyline.ok()) return Status::Error("lane planner: " + polyline.message());
  internal::PathBuilder builder(impl_->options.pose_spacing_m, impl_->options.spin_every_m);
  builder.AppendPolyline(*polyline, SegmentReason::kCorridor,
                         FormatPoint(from_W) + " -> " + FormatPoint(to_W));
  MappingPath path = builder.Finish();
  if (Status s = internal::CheckPathSafe(impl_->layer, path); !s.ok()) return Status::Error("lane planner: " + s.message());
  path.metrics = Evaluate(path, impl_->options.coverage_radius_m);
  path.metrics.compute_time_ms = ElapsedMs(start);
  return path;
}

Result<MappingPath> MappingPlanner::PlanKeyPoints(const std::vector<Eigen::Vector2d>& keypoints_W,
                                                  bool reversed_round) const {
  const auto start = std::chrono::steady_clock::now();
  if (keypoints_W.size() < 2 || keypoints_W.size() > kMaxKeyPoints) {
    return Status::Error("key-point planner: " + std::to_string(keypoints_W.size()) +
                         " key points: need at least 2 and at most " +
                         std::to_string(kMaxKeyPoints) + " (kMaxKeyPoints)");
  }
  constexpr double kMaxMoveM = 2.0;
  std::vector<Eigen::Vector2d> points;
  std::vector<KeyPointAdjustment> adjustments;
  for (std::size_t i = 0; i < keypoints_W.size(); ++i) {
    const Eigen::Vector2d& p = keypoints_W[i];
    if (impl_->layer.IsSafe(p)) {
      points.push_back(p);
      continue;
    }
    const auto cell = impl_->layer.NearestSafeCell(p, kMaxMoveM);
    if (!cell) {
      return Status::Error("key-point planner: key point " + std::to_string(i) + " " +
                           FormatPoint(p) + " has no safe cell within 2 m (outside the map or "
                           "deep inside an obstacle)");
    }
    const Eigen::Vector2d used = impl_->map.CellCenter(*cell);
    adjustments.push_back(KeyPointAdjustment{i, p, used, (used - p).norm()});
    points.push_back(used);
  }
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::size_t legs_forward = order.size() - 1;
  if (reversed_round) {
    const std::vector<std::size_t> back(order.rbegin() + 1, order.rend());
    order.insert(order.end(), back.begin(), back.end());
  }

  internal::PathBuilder builder(impl_->options.pose_spacing_m, impl_->options.spin_every_m);
  for (std::size_t leg = 0; leg + 1 < order.size(); ++leg) {
    const std::size_t a = order[leg], b = order[leg + 1];
    internal::ConnectionRequest request;
    request.iterations = impl_->options.ompl_iterations;
    request.seed = impl_->options.seed + static_cast<std::uint32_t>(leg);
    request.clearance_weight = impl_->options.clearance_weight;
    auto polyline = internal::PlanConnection(impl_->layer, points[a], points[b], request);
    const std::string name = "key point " + std::to_string(a) + " -> " + std::to_string(b);
    if (!polyline.ok()) return Status::Error("key-point planner: " + name + ": " + polyline.message());
    builder.AppendPolyline(*polyline,
                           leg < legs_forward ? SegmentReason::kKeyPointLeg
                                              : SegmentReason::kKeyPointReverse,
                           name);
  }
  MappingPath path = builder.Finish();
  if (Status s = internal::CheckPathSafe(impl_->layer, path); !s.ok()) {
    return Status::Error("key-point planner: " + s.message());
  }
  path.keypoint_adjustments = std::move(adjustments);
  path.metrics = Evaluate(path, impl_->options.coverage_radius_m);
  path.metrics.compute_time_ms = ElapsedMs(start);
  return path;
}

Result<MappingPath> MappingPlanner::PlanCoverage(const CoverageOptions& coverage) const {
  const auto start = std::chrono::steady_clock::now();
  auto path = internal::PlanCoveragePath(impl_->layer, coverage, impl_->options);
  if (!path.ok()) return Status::Error("coverage planner: " + path.message());
  path->metrics.compute_time_ms = ElapsedMs(start);
  return path;
}

Result<MappingPlannerKind> ParseMappingPlannerKind(const std::string& name) {
  if (name == "lane") return MappingPlannerKind::kLane;
  if (name == "keypoints") return MappingPlannerKind::kKeyPoints;
  if (name == "coverage") return MappingPlannerKind::kCoverage;
  return Status::Error("planner = '" + name + "': must be lane, keypoints or coverage");
}

Result<MappingPath> PlanMappingPath(const GridMap& map, const MappingPlannerOptions& options,
                                    const MappingPathRequest& request) {
  auto planner = MappingPlanner::Create(map, options);
  if (!planner.ok()) return planner.status();
  switch (request.planner) {
    case MappingPlannerKind::kLane:
      if (!request.from_W) return Status::Error("lane planner: needs a start point (from_W)");
      return planner->PlanLane(*request.from_W, request.to_W);
    case MappingPlannerKind::kKeyPoints:
      return planner->PlanKeyPoints(request.keypoints_W, request.reversed_round);
    case MappingPlannerKind::kCoverage: {
      CoverageOptions coverage = request.coverage;
      if (!coverage.start_W) coverage.start_W = request.from_W;
      return planner->PlanCoverage(coverage);
    }
  }
  return Status::Error("unknown planner kind");
}

}  // namespace vireloc
