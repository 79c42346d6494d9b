// The logistic model's arithmetic, shared by the credibility and its fit.
#pragma once

#include <cmath>

#include "vireloc/credibility.hpp"

namespace vireloc::internal {

// 1 / (1 + e^-z); either branch keeps exp() from overflowing.
inline double Sigmoid(double z) {
  if (z >= 0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

// weights . features
inline double Logit(const CredibilityFeatureVector& weights, const CredibilityFeatureVector& x) {
  double z = 0;
  for (int i = 0; i < kCredibilityFeatureCount; ++i) z += weights[i] * x[i];
  return z;
}

}  // namespace vireloc::internal
