// The calibration of the guesses' credibility (reliability bins, Brier, ECE) and the
// guesses.csv that carries the guesses to `vireloc credibility fit`.
#include "sim/scenario/evaluation/credibility_calibration.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "sim/scenario/evaluation/guesses_csv.hpp"

namespace vireloc::sim {

TEST_CASE("calibration: bins, Brier score and expected calibration error",
          "[scenario][credibility]") {
  // 0.15 predicted, 1 of 4 true; 0.85 predicted, 3 of 4 true: 0.1 off in both bins.
  const std::vector<double> p = {0.15, 0.15, 0.15, 0.15, 0.85, 0.85, 0.85, 0.85};
  const std::vector<bool> y = {true, false, false, false, true, true, true, false};
  const CredibilityCalibration c = Calibrate(p, y);
  CHECK(c.guesses == 8);
  CHECK(c.within == 4);
  REQUIRE(c.bins.size() == 10);
  CHECK(c.bins[1].guesses == 4);
  CHECK(c.bins[1].within == 1);
  CHECK(c.bins[1].mean_predicted == Approx(0.15));
  CHECK(c.bins[8].guesses == 4);
  CHECK(c.bins[8].within == 3);
  CHECK(c.bins[0].guesses == 0);
  CHECK(c.ece == Approx(0.1));
  // (0.85^2 + 3 x 0.15^2) / 4 per half, the same for both halves.
  CHECK(c.brier == Approx((0.85 * 0.85 + 3 * 0.15 * 0.15) / 4));
  CHECK(c.log_loss > 0);
  // Within: three at 0.85, one at 0.15; outside: three at 0.15, one at 0.85.
  // Right-ordered pairs: 3 x 3 (0.85 vs 0.15); ties: 3 x 1 + 1 x 3 at half; wrong: 1 x 1.
  CHECK(c.auc == Approx((9 + 0.5 * 6) / 16.0));
  CHECK(Calibrate({0.2, 0.9}, {false, true}).auc == 1.0);
  CHECK(Calibrate({0.9, 0.2}, {false, true}).auc == 0.0);
  CHECK(Calibrate({0.3, 0.3}, {true, true}).auc == 0.5);
  // A perfect, certain forecast; a probability of 1 lands in the last bin.
  const CredibilityCalibration sure = Calibrate({1.0, 0.0}, {true, false});
  CHECK(sure.brier == 0);
  CHECK(sure.ece == 0);
  CHECK(sure.bins[9].guesses == 1);
  CHECK(sure.bins[0].guesses == 1);
  // Out-of-range predictions are clamped, nothing is empty-divided.
  CHECK(Calibrate({1.5, -0.5}, {true, false}).ece == 0);
  CHECK(Calibrate({}, {}).guesses == 0);
}

TEST_CASE("guesses.csv: what a run writes reads back as samples", "[scenario][credibility]") {
  AttemptRecord attempt;
  attempt.index = 3;
  PoseGuess point;
  point.matches = 57;
  point.metric = true;
  point.inliers = 51;
  point.score = 51;
  point.heading_known = false;
  point.agreement = {true, 0.25, 0.125, 0.5};
  point.views = 3;
  point.credibility = 0.8;
  PoseGuess object;
  object.source = GuessSource::kObjects;
  object.score = 0.25;
  object.matches = 4;
  attempt.ranked = {{point, {1.5, 10.0}, true}, {object, {}, false}};
  const std::string csv = GuessesCsv({attempt});
  CHECK(csv.rfind(std::string(kGuessesCsvHeader) + "\n", 0) == 0);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vireloc_guesses_" + std::to_string(::getpid()) + ".csv"))
                               .string();
  std::ofstream(path) << csv;
  auto samples = ReadGuessesCsv(path);
  REQUIRE(samples.ok());
  REQUIRE(samples->size() == 2);
  const CredibilitySample& a = (*samples)[0];
  CHECK(a.within_window);
  CHECK(a.guess.source == GuessSource::kPoints);
  CHECK(a.guess.metric);
  CHECK_FALSE(a.guess.heading_known);
  CHECK(a.guess.matches == 57);
  CHECK(a.guess.inliers == 51);
  CHECK(a.guess.views == 3);
  CHECK(a.guess.agreement.corroborated);
  CHECK(a.guess.agreement.view_agreement == Approx(0.5));
  CHECK(a.guess.agreement.rival_share == Approx(0.25));
  CHECK(a.guess.agreement.map_share == Approx(0.125));
  CHECK(CredibilityFeatures(a.guess) == CredibilityFeatures(point));
  const CredibilitySample& b = (*samples)[1];
  CHECK_FALSE(b.within_window);  // no estimate: empty error cells, still a sample
  CHECK(CredibilityFeatures(b.guess) == CredibilityFeatures(object));
  // Errors name the file and the line.
  const auto fails_with = [&](const std::string& text, const std::string& expected) {
    std::ofstream(path) << text;
    const auto result = ReadGuessesCsv(path);
    REQUIRE_FALSE(result.ok());
    CHECK_THAT(result.message(), Catch::Contains(path));
    CHECK_THAT(result.message(), Catch::Contains(expected));
  };
  fails_with("attempt,rank\n", "line 1: not a guesses.csv header");
  const std::string header = std::string(kGuessesCsvHeader) + "\n";
  fails_with(header + "0,0,points,0\n", "line 2: 4 cells, expected 18");
  fails_with(header + "0,0,lidar,0,0,1,5,0,5,1,0,0,0,0,0.5,1,1,1\n", "source = 'lidar'");
  fails_with(header + "0,0,points,0,0,1,five,0,5,1,0,0,0,0,0.5,1,1,1\n", "column 7 = 'five'");
  std::filesystem::remove(path);
  CHECK_THAT(ReadGuessesCsv(path).message(), Catch::Contains("cannot open"));
}

}  // namespace vireloc::sim
