#include "planning/ompl_connector.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace vireloc::internal {
namespace {

Eigen::Vector2d ToPoint(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return Eigen::Vector2d(s->values[0], s->values[1]);
}

class LayerValidityChecker : public ob::StateValidityChecker {
 public:
  LayerValidityChecker(const ob::SpaceInformationPtr& si, const InflationLayer& layer)
      : ob::StateValidityChecker(si), layer_(layer) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* state) const override { return layer_.IsSafe(ToPoint(state)); }
  double clearance(const ob::State* state) const override {
    const auto cell = layer_.CellOf(ToPoint(state));
    if (!cell) return 0.0;
    return layer_.ClearanceM(*cell) - layer_.options().robot_radius_m;
  }

 private:
  const InflationLayer& layer_;
};

// cost = integral over the motion of (1 + weight * inflation cost) ds, sampled every
// ~half a metre so long shortcuts that graze a wall mid-way are charged for it.
class InflationObjective : public ob::StateCostIntegralObjective {
 public:
  InflationObjective(const ob::SpaceInformationPtr& si, const InflationLayer& layer,
                     double weight)
      : ob::StateCostIntegralObjective(si, false), layer_(layer), weight_(weight) {}
  ob::Cost stateCost(const ob::State* state) const override {
    return ob::Cost(1.0 + weight_ * layer_.Cost(ToPoint(state)));
  }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const Eigen::Vector2d a = ToPoint(s1), b = ToPoint(s2);
    const double length = (b - a).norm();
    const int parts = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
    double sum = 0.0;
    for (int i = 0; i <= parts; ++i) {
      const double w = (i == 0 || i == parts) ? 0.5 : 1.0;
      sum += w * (1.0 + weight_ * layer_.Cost(a + (b - a) * (static_cast<double>(i) / parts)));
    }
    return ob::Cost(sum / parts * length);
  }

 private:
  const InflationLayer& layer_;
  double weight_;
};

// OMPL motions checked with the same exact grid traversal as the final path check, so
// whatever OMPL accepts passes it.
class LayerMotionValidator : public ob::MotionValidator {
 public:
  LayerMotionValidator(const ob::SpaceInformationPtr& si, const InflationLayer& layer)
      : ob::MotionValidator(si), layer_(layer) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = layer_.SegmentSafe(ToPoint(s1), ToPoint(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    const Eigen::Vector2d a = ToPoint(s1), b = ToPoint(s2);
    const double step = 0.25 * layer_.map().resolution_m() / std::max(1e-9, (b - a).norm());
    double t = 0.0;
    while (t + step < 1.0 && layer_.SegmentSafe(a, a + (b - a) * (t + step))) t += step;
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
    last_valid.second = t;
    return false;
  }

 private:
  const InflationLayer& layer_;
};

ob::SpaceInformationPtr MakeSpaceInformation(const InflationLayer& layer) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const auto& corner : layer.map().CornersW()) {
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  bounds.setLow(0, lo.x());
  bounds.setLow(1, lo.y());
  bounds.setHigh(0, hi.x());
  bounds.setHigh(1, hi.y());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<LayerValidityChecker>(si, layer));
  si->setMotionValidator(std::make_shared<LayerMotionValidator>(si, layer));
  // Check motions every quarter cell, like InflationLayer::SegmentSafe.
  si->setStateValidityCheckingResolution(0.25 * layer.map().resolution_m() /
                                         space->getMaximumExtent());
  si->setup();
  return si;
}

ob::ScopedState<ob::RealVectorStateSpace> MakeState(const ob::SpaceInformationPtr& si,
                                                    const Eigen::Vector2d& p) {
  ob::ScopedState<ob::RealVectorStateSpace> state(si->getStateSpace());
  state[0] = p.x();
  state[1] = p.y();
  return state;
}

std::vector<Eigen::Vector2d> ToPolyline(const og::PathGeometric& path) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) points.push_back(ToPoint(path.getState(i)));
  return points;
}

bool PolylineSafe(const InflationLayer& layer, const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (!layer.SegmentSafe(points[i], points[i + 1])) return false;
  }
  return !points.empty();
}

// Greedy visibility pass: from each kept vertex jump to the farthest later vertex in
// straight sight. Removes the zig-zags sampling planners leave in transit paths.
std::vector<Eigen::Vector2d> PullString(const InflationLayer& layer,
                                        const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> pulled = {points.front()};
  std::size_t i = 0;
  while (i + 1 < points.size()) {
    std::size_t next = i + 1;
    for (std::size_t j = points.size() - 1; j > i + 1; --j) {
      if (layer.SegmentSafe(points[i], points[j])) {
        next = j;
        break;
      }
    }
    pulled.push_back(points[next]);
    i = next;
  }
  return pulled;
}

// OMPL planners call the condition once per iteration: counting calls makes the budget
// deterministic, unlike wall time.
ob::PlannerTerminationCondition IterationBudget(int iterations) {
  auto count = std::make_shared<int>(0);
  return ob::PlannerTerminationCondition([count, iterations] { return ++*count > iterations; });
}

}  // namespace

std::string FormatPoint(const Eigen::Vector2d& p_W) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "(%.2f, %.2f)", p_W.x(), p_W.y());
  return buffer;
}

Result<std::vector<Eigen::Vector2d>> PlanConnection(const InflationLayer& layer,
                                                    const Eigen::Vector2d& a_W,
                                                    const Eigen::Vector2d& b_W,
                                                    const ConnectionRequest& request) {
  if (!layer.IsSafe(a_W)) {
    return Status::Error("start " + FormatPoint(a_W) +
                         " is outside the map or within the robot radius of an obstacle");
  }
  if (!layer.IsSafe(b_W)) {
    return Status::Error("goal " + FormatPoint(b_W) +
                         " is outside the map or within the robot radius of an obstacle");
  }
  if (layer.Component(a_W) != layer.Component(b_W)) {
    return Status::Error("goal " + FormatPoint(b_W) + " is unreachable from " + FormatPoint(a_W) +
                         ": no obstacle-free connection exists for the robot radius");
  }
  if ((a_W - b_W).norm() < 1e-9) return std::vector<Eigen::Vector2d>{a_W, b_W};

  // OMPL's seed generator is process-global: reseeding it right before the objects
  // are built makes their RNGs (planner, sampler, simplifier) depend on this seed only.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(std::max<std::uint32_t>(1, request.seed));
  const ob::SpaceInformationPtr si = MakeSpaceInformation(layer);
  const auto start = MakeState(si, a_W);
  const auto goal = MakeState(si, b_W);
  if (request.kind == ConnectionKind::kTransit && si->checkMotion(start.get(), goal.get())) {
    return std::vector<Eigen::Vector2d>{a_W, b_W};
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  ob::OptimizationObjectivePtr objective =
      std::make_shared<InflationObjective>(si, layer, request.clearance_weight);
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner;
  const double span_m = si->getStateSpace()->getMaximumExtent();
  if (request.kind == ConnectionKind::kOptimal) {
    auto rrt_star = std::make_shared<og::RRTstar>(si);
    rrt_star->setRange(std::clamp(0.05 * span_m, 0.5, 2.0));
    planner = rrt_star;
  } else {
    auto rrt_connect = std::make_shared<og::RRTConnect>(si);
    rrt_connect->setRange(std::clamp(0.05 * span_m, 0.5, 5.0));
    planner = rrt_connect;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(IterationBudget(request.iterations));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    return Status::Error("no collision-free path from " + FormatPoint(a_W) + " to " +
                         FormatPoint(b_W) + " found within " + std::to_string(request.iterations) +
                         " OMPL iterations");
  }
  auto* solution = pdef->getSolutionPath()->as<og::PathGeometric>();
  og::PathGeometric path(*solution);
  std::vector<Eigen::Vector2d> raw = ToPolyline(path);
  if (!request.smooth) {
    if (!PolylineSafe(layer, raw)) return Status::Error("OMPL path failed the grid check");
    return raw;
  }
  og::PathSimplifier simplifier(si, pdef->getGoal(),
                                request.kind == ConnectionKind::kOptimal ? objective : nullptr);
  // Fixed step counts: bounded and seed-deterministic.
  simplifier.reduceVertices(path, 200, 50);
  simplifier.shortcutPath(path, 200, 50);
  std::vector<Eigen::Vector2d> shortcut = ToPolyline(path);
  if (request.kind == ConnectionKind::kTransit) shortcut = PullString(layer, shortcut);
  std::vector<Eigen::Vector2d> smooth = shortcut;
  if (request.kind == ConnectionKind::kOptimal) {
    simplifier.smoothBSpline(path, 3);
    smooth = ToPolyline(path);
  }
  // The spline only keeps changes OMPL found valid; re-check on the fine grid anyway
  // and fall back to the less processed path if needed.
  for (auto* candidate : {&smooth, &shortcut, &raw}) {
    if (PolylineSafe(layer, *candidate)) return *candidate;
  }
  return Status::Error("OMPL path from " + FormatPoint(a_W) + " to " + FormatPoint(b_W) +
                       " failed the grid collision check");
}

}  // namespace vireloc::internal
