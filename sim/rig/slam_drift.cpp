#include "sim/rig/slam_drift.hpp"

#include <cmath>
#include <sstream>

#include "sim/rig/sensor_seeds.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

Eigen::Vector2d Rotate(double yaw_rad, const Eigen::Vector2d& v) {
  return Eigen::Rotation2Dd(yaw_rad) * v;
}

// E composed with D (first D, then E).
PlanarError Compose(const PlanarError& E, const PlanarError& D) {
  return {E.yaw_rad + D.yaw_rad, Rotate(E.yaw_rad, D.t_m) + E.t_m};
}

// A turn by dyaw about p_W followed by a shift d_W: an error made at p_W, not about
// W's origin (where a small turn would move far points by metres).
PlanarError LocalError(const Eigen::Vector2d& p_W, double dyaw_rad, const Eigen::Vector2d& d_W) {
  return {dyaw_rad, p_W + d_W - Rotate(dyaw_rad, p_W)};
}

// One step's scan-matching error: body-frame noise dX at the new pose X, i.e. the
// error X * dX * X^-1 in W.
PlanarError StepError(const Pose& X_WB, double ds_m, const SlamDriftOptions& options,
                      SeededRandom& random) {
  const double scale = std::sqrt(ds_m);
  const Eigen::Vector2d d_B(options.drift_m_per_m * scale * random.Normal(),
                            options.drift_m_per_m * scale * random.Normal());
  const double dyaw_rad = DegToRad(options.drift_deg_per_m) * scale * random.Normal();
  return LocalError(X_WB.translation().head<2>(), dyaw_rad, Rotate(YawOf(X_WB), d_B));
}

// The earlier state this one closes a loop with, or -1: the *earliest* one within
// reach, as the map there was made on the first pass. Matching the most recent pass
// instead would chain each closure's residual onto the last and let them random-walk.
int LoopPartner(const std::vector<RobotState>& states, const std::vector<double>& travel_m,
                int i, const SlamDriftOptions& options) {
  const Eigen::Vector2d p = states[i].X_WB.translation().head<2>();
  const double radius2 = options.loop_closure_radius_m * options.loop_closure_radius_m;
  for (int j = 0; j < i && travel_m[i] - travel_m[j] >= options.loop_closure_min_travel_m; ++j) {
    if ((states[j].X_WB.translation().head<2>() - p).squaredNorm() <= radius2) return j;
  }
  return -1;
}

// Spreads the correction that moves errors[i] to `target` linearly over the travel
// since the previous closure `from` (whose error stays).
void DistributeCorrection(const std::vector<double>& travel_m, int from, int i,
                          const PlanarError& target, std::vector<PlanarError>* errors) {
  const double dyaw = target.yaw_rad - (*errors)[i].yaw_rad;
  const Eigen::Vector2d dt = target.t_m - (*errors)[i].t_m;
  const double span_m = travel_m[i] - travel_m[from];
  for (int k = from + 1; k <= i; ++k) {
    const double w = span_m > 0 ? (travel_m[k] - travel_m[from]) / span_m : 1.0;
    (*errors)[k].yaw_rad += w * dyaw;
    (*errors)[k].t_m += w * dt;
  }
}

}  // namespace

Eigen::Vector2d PlanarError::Apply(const Eigen::Vector2d& p_W) const {
  return Rotate(yaw_rad, p_W) + t_m;
}

Pose PlanarError::Apply(const Pose& X_WB) const {
  Pose X_MB = X_WB;
  X_MB.translation().head<2>() = Apply(Eigen::Vector2d(X_WB.translation().head<2>()));
  X_MB.linear() =
      Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * X_WB.linear();
  return X_MB;
}

Status ValidateSlamDrift(const SlamDriftOptions& options) {
  const std::pair<const char*, double> fields[] = {
      {"drift_m_per_m", options.drift_m_per_m},
      {"drift_deg_per_m", options.drift_deg_per_m},
      {"loop_closure_radius_m", options.loop_closure_radius_m},
      {"loop_closure_min_travel_m", options.loop_closure_min_travel_m},
      {"loop_closure_spacing_m", options.loop_closure_spacing_m},
      {"loop_closure_residual_m", options.loop_closure_residual_m},
      {"loop_closure_residual_deg", options.loop_closure_residual_deg}};
  for (const auto& [name, value] : fields) {
    if (!std::isfinite(value) || value < 0.0) {
      std::ostringstream out;
      out << name << " = " << value << ": must be finite and >= 0";
      return Status::Error(out.str());
    }
  }
  return Status::Ok();
}

SlamDriftTrajectory SimulateSlamDrift(const std::vector<RobotState>& states,
                                      const SlamDriftOptions& options,
                                      std::uint64_t scenario_seed) {
  SlamDriftTrajectory out;
  if (states.empty()) return out;
  const int n = static_cast<int>(states.size());
  std::vector<double> travel_m(n, 0.0);
  for (int i = 1; i < n; ++i) {
    travel_m[i] =
        travel_m[i - 1] + (states[i].X_WB.translation() - states[i - 1].X_WB.translation()).norm();
  }
  out.errors.assign(n, PlanarError{});
  int last_closure = 0;
  for (int i = 1; i < n; ++i) {
    SeededRandom random(DeriveSeed(scenario_seed, static_cast<std::uint64_t>(states[i].frame_index),
                                   kSlamDriftStream));
    const double ds_m = travel_m[i] - travel_m[i - 1];
    out.errors[i] = Compose(out.errors[i - 1], StepError(states[i].X_WB, ds_m, options, random));
    if (options.loop_closure_radius_m <= 0.0 ||
        travel_m[i] - travel_m[last_closure] < options.loop_closure_spacing_m) {
      continue;
    }
    const int partner = LoopPartner(states, travel_m, i, options);
    if (partner < 0) continue;
    // Registered against the map around the partner: its error, plus what the scan
    // matcher leaves.
    const PlanarError residual = LocalError(
        states[i].X_WB.translation().head<2>(),
        DegToRad(options.loop_closure_residual_deg) * random.Normal(),
        options.loop_closure_residual_m * Eigen::Vector2d(random.Normal(), random.Normal()));
    const PlanarError target = Compose(out.errors[partner], residual);
    DistributeCorrection(travel_m, last_closure, i, target, &out.errors);
    out.loop_closures.push_back(i);
    last_closure = i;
  }
  return out;
}

}  // namespace vireloc::sim
