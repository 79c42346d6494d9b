#include "relocalization/alias_arbitration.hpp"

#include <algorithm>
#include <cmath>

#include "relocalization/guess_merge.hpp"
#include "relocalization/visual_pose_check.hpp"

namespace vireloc::internal {
namespace {

constexpr double kMinZ = 2.0;

// Two-proportion z statistic of share a (of n_a) over share b (of n_b).
double ZOver(double a, int n_a, double b, int n_b) {
  const double pooled = (a * n_a + b * n_b) / (n_a + n_b);
  const double variance = pooled * (1 - pooled) * (1.0 / n_a + 1.0 / n_b);
  if (variance <= 0) return a > b ? INFINITY : 0.0;
  return (a - b) / std::sqrt(variance);
}

}  // namespace

bool AtAcceptedPose(const Pose& seed_X_WB, const Pose& accepted_X_WB) {
  return IsDuplicate(seed_X_WB, accepted_X_WB);
}

double MatchedShare(const PoseCheck& check, int* predicted) {
  const PooledEvidence pooled = Pool(check.cameras);
  if (predicted) *predicted = pooled.predicted;
  return pooled.predicted > 0 ? static_cast<double>(pooled.matched) / pooled.predicted : -1.0;
}

Arbitration Arbitrate(const std::vector<CheckedAccept>& accepts, const LocalizerWindow& window,
                      const VisualCheckOptions& options) {
  Arbitration out;
  std::vector<int> places;  // one accept per distinct place, the earliest
  for (int i = 0; i < static_cast<int>(accepts.size()); ++i) {
    if (!Believable(accepts[i].check, options)) {
      const bool inconsistent = accepts[i].check.verdict == PoseCheckVerdict::kInconsistent;
      out.set_aside.push_back({i, inconsistent ? "inconsistent" : "unverified"});
      continue;
    }
    const bool known_place = std::any_of(places.begin(), places.end(), [&](int p) {
      return WithinWindow(accepts[p].localization.X_WB, accepts[i].localization.X_WB, window);
    });
    if (!known_place) places.push_back(i);
  }
  if (places.size() == 1) {
    out.chosen = places.front();
    return out;
  }
  std::vector<int> consistent;
  for (int p : places) {
    if (accepts[p].check.verdict == PoseCheckVerdict::kConsistent) consistent.push_back(p);
  }
  std::stable_sort(consistent.begin(), consistent.end(), [&](int a, int b) {
    return MatchedShare(accepts[a].check) > MatchedShare(accepts[b].check);
  });
  bool clear = consistent.size() == 1;
  if (consistent.size() >= 2) {
    int n_best = 0, n_second = 0;
    const double best = MatchedShare(accepts[consistent[0]].check, &n_best);
    const double second = MatchedShare(accepts[consistent[1]].check, &n_second);
    clear = ZOver(best, n_best, second, n_second) >= kMinZ;
  }
  if (clear) out.chosen = consistent.front();
  for (int p : places) {
    if (p != out.chosen) out.set_aside.push_back({p, clear ? "outranked" : "ambiguous"});
  }
  std::sort(out.set_aside.begin(), out.set_aside.end());
  return out;
}

}  // namespace vireloc::internal
