#include "relocalization/view_fusion.hpp"

#include <algorithm>
#include <set>

#include "relocalization/guess_credibility.hpp"
#include "relocalization/guess_merge.hpp"

namespace vireloc::internal {
namespace {

// Odometry this short is a turn in place.
constexpr double kInPlaceM = 0.1;

struct Candidate {
  PoseGuess guess;
  int view = 0;
  int rank = 0;
};

}  // namespace

std::optional<PoseGuess> MoveToNow(const PoseGuess& guess, const Pose& X_BnowBthen) {
  if (!guess.heading_known && X_BnowBthen.translation().norm() > kInPlaceM) return std::nullopt;
  PoseGuess moved = guess;
  moved.X_WB = guess.X_WB * X_BnowBthen.inverse();
  return moved;
}

std::vector<PoseGuess> FuseViews(const std::vector<std::vector<PoseGuess>>& per_view,
                                 const LocalizerWindow& window, int top_k,
                                 const CredibilityOptions& credibility) {
  std::vector<Candidate> pool;
  for (std::size_t v = 0; v < per_view.size(); ++v) {
    for (std::size_t r = 0; r < per_view[v].size(); ++r)
      pool.push_back({per_view[v][r], static_cast<int>(v), static_cast<int>(r)});
  }
  for (Candidate& c : pool) {
    std::set<int> agreeing = {c.view};
    for (const Candidate& other : pool) {
      if (GuessesAgree(c.guess, other.guess, window)) agreeing.insert(other.view);
    }
    c.guess.views = static_cast<int>(agreeing.size());
    c.guess.agreement.view_agreement =
        per_view.size() > 1 ? (c.guess.views - 1.0) / (per_view.size() - 1.0) : 0.0;
    c.guess.credibility = Credibility(credibility.model, c.guess);
  }
  std::stable_sort(pool.begin(), pool.end(), [](const Candidate& a, const Candidate& b) {
    if (a.guess.views != b.guess.views) return a.guess.views > b.guess.views;
    if (a.rank != b.rank) return a.rank < b.rank;
    return a.view < b.view;
  });
  std::vector<PoseGuess> ordered;
  for (const Candidate& c : pool) ordered.push_back(c.guess);
  if (credibility.order_guesses) ordered = OrderByPlaceCredibility(std::move(ordered), window);
  return Deduplicate(ordered, top_k);
}

}  // namespace vireloc::internal
