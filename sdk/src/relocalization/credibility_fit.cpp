// Logistic regression of "within the window" on the credibility features, by Ceres'
// L-BFGS on the exact gradient (the log-loss is smooth and convex: no autodiff needed).
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "relocalization/logistic.hpp"
#include "vireloc/credibility.hpp"

namespace vireloc {
namespace {

constexpr int kMinSamples = 10;

struct Row {
  CredibilityFeatureVector x;
  double y = 0;
};

// ln(1 + e^z) without overflow.
double Softplus(double z) { return z > 0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)); }

class PenalizedLogLoss final : public ceres::FirstOrderFunction {
 public:
  PenalizedLogLoss(std::vector<Row> rows, double l2) : rows_(std::move(rows)), l2_(l2) {}

  // Mean log-loss plus l2 |w|^2 / n over the weights but the bias: the penalty is the
  // same prior whatever the number of samples.
  bool Evaluate(const double* w, double* cost, double* gradient) const override {
    const double n = static_cast<double>(rows_.size());
    *cost = 0;
    if (gradient) std::fill(gradient, gradient + kCredibilityFeatureCount, 0.0);
    for (const Row& row : rows_) {
      CredibilityFeatureVector weights;
      std::copy(w, w + kCredibilityFeatureCount, weights.begin());
      const double z = internal::Logit(weights, row.x);
      // -y ln p - (1 - y) ln(1 - p) = softplus(z) - y z
      *cost += (Softplus(z) - row.y * z) / n;
      if (gradient) {
        const double residual = (internal::Sigmoid(z) - row.y) / n;
        for (int i = 0; i < kCredibilityFeatureCount; ++i) gradient[i] += residual * row.x[i];
      }
    }
    for (int i = 1; i < kCredibilityFeatureCount; ++i) {
      *cost += l2_ * w[i] * w[i] / n;
      if (gradient) gradient[i] += 2 * l2_ * w[i] / n;
    }
    return std::isfinite(*cost);
  }
  int NumParameters() const override { return kCredibilityFeatureCount; }

 private:
  std::vector<Row> rows_;
  double l2_;
};

}  // namespace

Result<CredibilityModel> FitCredibility(const std::vector<CredibilitySample>& samples, double l2) {
  if (!std::isfinite(l2) || l2 < 0)
    return Status::Error("credibility fit: l2 = " + std::to_string(l2) +
                         ": must be finite and >= 0");
  if (static_cast<int>(samples.size()) < kMinSamples)
    return Status::Error("credibility fit: " + std::to_string(samples.size()) +
                         " samples: need at least " + std::to_string(kMinSamples));
  std::vector<Row> rows;
  int positives = 0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    Row row{CredibilityFeatures(samples[s].guess), samples[s].within_window ? 1.0 : 0.0};
    for (int i = 0; i < kCredibilityFeatureCount; ++i) {
      if (!std::isfinite(row.x[i]))
        return Status::Error("credibility fit: sample " + std::to_string(s) + ": feature " +
                             CredibilityFeatureNames()[i] + " is not finite");
    }
    positives += samples[s].within_window ? 1 : 0;
    rows.push_back(row);
  }
  if (positives == 0 || positives == static_cast<int>(rows.size()))
    return Status::Error("credibility fit: all " + std::to_string(rows.size()) + " samples are " +
                         (positives == 0 ? "outside" : "within") +
                         " the window: nothing to tell apart");
  CredibilityModel model;
  ceres::GradientProblem problem(new PenalizedLogLoss(std::move(rows), l2));
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = 1000;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-10;
  options.parameter_tolerance = 1e-12;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, model.weights.data(), &summary);
  if (!summary.IsSolutionUsable())
    return Status::Error("credibility fit: the solver failed: " + summary.message);
  model.provenance = "fitted to " + std::to_string(samples.size()) + " guesses (" +
                     std::to_string(positives) + " within the window)";
  return model;
}

}  // namespace vireloc
