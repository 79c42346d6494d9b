// The assignment solver against brute force over all assignments.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

#include "objects/hungarian.hpp"

namespace vireloc {
namespace {

constexpr double kForbidden = 1e9;

// Minimal cost over injective partial assignments, each row assigned when it can be,
// by maximising the number of pairs first (as the solver does), then the cost.
std::pair<int, double> BruteForce(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  std::vector<int> perm(std::max(rows, cols));
  std::iota(perm.begin(), perm.end(), 0);
  std::pair<int, double> best{-1, 0.0};
  do {
    int pairs = 0;
    double total = 0;
    for (int r = 0; r < rows; ++r) {
      if (perm[r] < cols && cost(r, perm[r]) < kForbidden) {
        ++pairs;
        total += cost(r, perm[r]);
      }
    }
    if (pairs > best.first || (pairs == best.first && total < best.second)) best = {pairs, total};
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST_CASE("assignment matches brute force on random rectangular matrices") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 5, cols = 1 + (trial / 5) % 5;
    Eigen::MatrixXd cost(rows, cols);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) cost(r, c) = u(rng) < 0.25 ? kForbidden : u(rng);
    }
    const std::vector<int> a = internal::SolveAssignment(cost, kForbidden);
    REQUIRE(static_cast<int>(a.size()) == rows);
    int pairs = 0;
    double total = 0;
    std::vector<bool> used(cols, false);
    for (int r = 0; r < rows; ++r) {
      if (a[r] < 0) continue;
      REQUIRE(a[r] < cols);
      REQUIRE_FALSE(used[a[r]]);
      used[a[r]] = true;
      REQUIRE(cost(r, a[r]) < kForbidden);
      ++pairs;
      total += cost(r, a[r]);
    }
    const auto best = BruteForce(cost);
    INFO("trial " << trial << "\n" << cost);
    CHECK(pairs == best.first);
    CHECK(total == Approx(best.second).margin(1e-9));
  }
}

TEST_CASE("assignment of empty matrices") {
  CHECK(internal::SolveAssignment(Eigen::MatrixXd(0, 3), kForbidden).empty());
  CHECK(internal::SolveAssignment(Eigen::MatrixXd(2, 0), kForbidden) == std::vector<int>{-1, -1});
}

}  // namespace
}  // namespace vireloc
