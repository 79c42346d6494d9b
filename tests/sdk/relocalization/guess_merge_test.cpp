#include "relocalization/guess_merge.hpp"

#include <catch2/catch.hpp>

namespace vireloc::internal {
namespace {

// Object guesses explain `support` detections (3: a P3P pose's own three).
PoseGuess Guess(double x_m, GuessSource source, double score, int support = 3) {
  PoseGuess guess;
  guess.X_WB = PlanarPose(x_m, 0, 0);
  guess.source = source;
  guess.score = score;
  guess.matches = support;
  return guess;
}

std::vector<double> Xs(const std::vector<PoseGuess>& guesses) {
  std::vector<double> xs;
  for (const auto& guess : guesses) xs.push_back(guess.X_WB.translation().x());
  return xs;
}

TEST_CASE("trusted object guesses come first, the rest interleave from points",
          "[relocalizer][merge]") {
  const auto points =
      SortPointGuesses({Guess(2, GuessSource::kPoints, 40), Guess(1, GuessSource::kPoints, 80),
                        Guess(3, GuessSource::kPoints, 30)});
  const auto objects = SortObjectGuesses(
      {Guess(20, GuessSource::kObjects, 0.7), Guess(4.5, GuessSource::kObjects, 0.4)});
  CHECK(Xs(points) == std::vector<double>{1, 2, 3});
  // 4.5 is well scored and within 5 m of point guess 3: first.
  CHECK(Xs(MergeGuesses(points, objects, 0.5, 10)) == std::vector<double>{4.5, 1, 20, 2, 3});
  // No object is trusted: plain interleave starting with points.
  CHECK(Xs(MergeGuesses(points, objects, 0.3, 10)) == std::vector<double>{1, 4.5, 2, 20, 3});
  CHECK(Xs(MergeGuesses(points, objects, 0.3, 2)) == std::vector<double>{1, 4.5});
  CHECK(Xs(MergeGuesses({}, objects, 0.3, 5)) == std::vector<double>{4.5, 20});
  CHECK(MergeGuesses({}, {}, 0.3, 5).empty());
}

TEST_CASE("object guesses explaining two detections come after all others",
          "[relocalizer][merge]") {
  const auto points =
      SortPointGuesses({Guess(1, GuessSource::kPoints, 80), Guess(2, GuessSource::kPoints, 40)});
  const auto objects = SortObjectGuesses(
      {Guess(30, GuessSource::kObjects, 0.1, 2), Guess(40, GuessSource::kObjects, 0.6)});
  CHECK(Xs(MergeGuesses(points, objects, 0.5, 10)) == std::vector<double>{1, 40, 2, 30});
  CHECK(Xs(MergeGuesses(points, objects, 0.5, 3)) == std::vector<double>{1, 40, 2});
  // Corroborated by a point guess and well scored, a two-detection pose still goes first.
  CHECK(Xs(MergeGuesses(points, {Guess(4, GuessSource::kObjects, 0.1, 2)}, 0.5, 10)) ==
        std::vector<double>{4, 1, 2});
  CHECK(Xs(MergeGuesses({}, objects, 0.5, 10)) == std::vector<double>{40, 30});
}

TEST_CASE("a well-scored object guess goes first only when a point guess agrees",
          "[relocalizer][merge]") {
  const auto points =
      SortPointGuesses({Guess(1, GuessSource::kPoints, 80), Guess(2, GuessSource::kPoints, 40)});
  // Nowhere near a point guess: interleaved, however good its score.
  CHECK(Xs(MergeGuesses(points, {Guess(30, GuessSource::kObjects, 0.05)}, 0.5, 10)) ==
        std::vector<double>{1, 30, 2});
  // The same score within 5 m of a point guess: first.
  CHECK(Xs(MergeGuesses(points, {Guess(5.5, GuessSource::kObjects, 0.05)}, 0.5, 10)) ==
        std::vector<double>{5.5, 1, 2});
  // A point guess in the window but turned 90 degrees does not agree.
  PoseGuess turned = Guess(5.5, GuessSource::kObjects, 0.05);
  turned.X_WB = PlanarPose(5.5, 0, M_PI / 2);
  CHECK(Xs(MergeGuesses(points, {turned}, 0.5, 10)) == std::vector<double>{1, 5.5, 2});
}

TEST_CASE("duplicates are dropped before cutting to top-K", "[relocalizer][merge]") {
  const std::vector<PoseGuess> guesses = {
      Guess(1, GuessSource::kPoints, 9), Guess(1.1, GuessSource::kObjects, 0.2),
      Guess(2, GuessSource::kPoints, 8), Guess(3, GuessSource::kPoints, 7)};
  CHECK(Xs(Deduplicate(guesses, 2)) == std::vector<double>{1, 2});
  PoseGuess turned = Guess(1, GuessSource::kPoints, 5);
  turned.X_WB = PlanarPose(1, 0, 0.5);  // same place, another heading: kept
  CHECK(Deduplicate({guesses[0], turned}, 5).size() == 2);
}

}  // namespace
}  // namespace vireloc::internal
