#include "relocalization/guess_credibility.hpp"

#include <algorithm>

#include "relocalization/guess_merge.hpp"

namespace vireloc::internal {
namespace {

// Support is matched features for points, detections explained for objects.
void SetRivalShare(std::vector<PoseGuess>* guesses, const LocalizerWindow& window) {
  for (PoseGuess& guess : *guesses) {
    int rival = 0;
    for (const PoseGuess& other : *guesses) {
      if (!GuessesAgree(guess, other, window)) rival = std::max(rival, other.matches);
    }
    const int both = rival + guess.matches;
    guess.agreement.rival_share = both > 0 ? static_cast<double>(rival) / both : 0.0;
  }
}

void SetMapShare(std::vector<PoseGuess>* guesses, const std::vector<Eigen::Vector2d>& keyframes_W,
                 const LocalizerWindow& window) {
  for (PoseGuess& guess : *guesses) {
    const Eigen::Vector2d at = guess.X_WB.translation().head<2>();
    const auto near = std::count_if(keyframes_W.begin(), keyframes_W.end(), [&](const auto& p) {
      return (p - at).norm() <= window.distance_m;
    });
    guess.agreement.map_share =
        keyframes_W.empty() ? 0.0 : static_cast<double>(near) / keyframes_W.size();
  }
}

void SetCorroborated(std::vector<PoseGuess>* guesses, const std::vector<PoseGuess>& others,
                     const LocalizerWindow& window) {
  for (PoseGuess& guess : *guesses) {
    guess.agreement.corroborated =
        std::any_of(others.begin(), others.end(),
                    [&](const PoseGuess& other) { return GuessesAgree(guess, other, window); });
  }
}

}  // namespace

void AnnotateGuesses(std::vector<PoseGuess>* points, std::vector<PoseGuess>* objects,
                     const std::vector<Eigen::Vector2d>& keyframes_W, const LocalizerWindow& window,
                     const CredibilityModel& model) {
  for (std::vector<PoseGuess>* list : {points, objects}) {
    SetRivalShare(list, window);
    SetMapShare(list, keyframes_W, window);
  }
  SetCorroborated(points, *objects, window);
  SetCorroborated(objects, *points, window);
  for (std::vector<PoseGuess>* list : {points, objects}) {
    for (PoseGuess& guess : *list) guess.credibility = Credibility(model, guess);
  }
}

std::vector<PoseGuess> OrderByPlaceCredibility(std::vector<PoseGuess> ordered,
                                               const LocalizerWindow& window) {
  std::vector<double> place(ordered.size(), 0.0);
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    for (const PoseGuess& other : ordered) {
      if (GuessesAgree(ordered[i], other, window)) place[i] = std::max(place[i], other.credibility);
    }
  }
  std::vector<std::size_t> order(ordered.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return place[a] > place[b]; });
  std::vector<PoseGuess> out;
  for (std::size_t i : order) out.push_back(ordered[i]);
  return out;
}

}  // namespace vireloc::internal
