// The credibility model: its features, the fit (recovers a known model, calibrated on
// data drawn from it), the model file, and the ranking of a query's guesses by it.
#include "vireloc/credibility.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "relocalization/guess_credibility.hpp"
#include "vireloc/units.hpp"

namespace vireloc {
namespace {

PoseGuess APointGuess(int matches, bool metric = false, int inliers = 0) {
  PoseGuess guess;
  guess.source = GuessSource::kPoints;
  guess.matches = matches;
  guess.metric = metric;
  guess.inliers = inliers;
  guess.score = metric ? inliers : matches;
  return guess;
}

PoseGuess AnObjectGuess(double score, int explained) {
  PoseGuess guess;
  guess.source = GuessSource::kObjects;
  guess.metric = true;
  guess.score = score;
  guess.matches = explained;
  return guess;
}

PoseGuess At(PoseGuess guess, double x, double y, double yaw_deg = 0) {
  guess.X_WB = PlanarPose(x, y, DegToRad(yaw_deg));
  return guess;
}

// Samples whose outcome is drawn from a known logistic model of two features.
std::vector<CredibilitySample> DrawnFrom(const CredibilityModel& truth, int count,
                                         std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> matches(5, 400);
  std::uniform_real_distribution<double> share(0.0, 1.0), coin(0.0, 1.0);
  std::vector<CredibilitySample> samples;
  for (int i = 0; i < count; ++i) {
    CredibilitySample sample{APointGuess(matches(random)), false};
    sample.guess.agreement.rival_share = share(random);
    sample.within_window = coin(random) < Credibility(truth, sample.guess);
    samples.push_back(sample);
  }
  return samples;
}

std::string ScratchFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("vireloc_credibility_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

}  // namespace

TEST_CASE("credibility features: each pipeline's evidence in its own features",
          "[relocalizer][credibility]") {
  PoseGuess point = APointGuess(99, true, 63);
  point.heading_known = false;
  point.agreement = {true, 0.3, 0.4, 0.25};
  const CredibilityFeatureVector p = CredibilityFeatures(point);
  CHECK(p[0] == 1);
  CHECK(p[1] == 0);
  CHECK(p[2] == 1);
  CHECK(p[3] == Approx(std::log(100.0)));
  CHECK(p[4] == Approx(std::log(64.0)));
  CHECK(p[5] == 0);
  CHECK(p[6] == 0);
  CHECK(p[7] == 1);
  CHECK(p[8] == Approx(0.3));
  CHECK(p[9] == Approx(0.4));
  CHECK(p[10] == 1);
  CHECK(p[11] == Approx(0.25));
  const CredibilityFeatureVector o = CredibilityFeatures(AnObjectGuess(0.3, 4));
  CHECK(o[1] == 1);
  CHECK(o[2] == 0);  // objects are metric, but not metric points
  CHECK(o[3] == 0);
  CHECK(o[4] == 0);
  CHECK(o[5] == Approx(0.7));
  CHECK(o[6] == Approx(std::log(5.0)));
  CHECK(CredibilityFeatureNames()[8] == std::string("rival_share"));
}

TEST_CASE("credibility: a logistic model's probability, monotone in its evidence",
          "[relocalizer][credibility]") {
  CredibilityModel model;
  model.weights[0] = -3.0;
  model.weights[3] = 1.0;  // log_matches
  const double few = Credibility(model, APointGuess(10));
  const double many = Credibility(model, APointGuess(200));
  CHECK(few == Approx(1.0 / (1.0 + std::exp(3.0 - std::log(11.0)))));
  CHECK(many > few);
  // Extreme logits stay in (0, 1) without overflow.
  model.weights[0] = -1000;
  CHECK(Credibility(model, APointGuess(10)) >= 0.0);
  CHECK(Credibility(model, APointGuess(10)) < 1e-100);
  model.weights[0] = 1000;
  CHECK(Credibility(model, APointGuess(10)) == Approx(1.0));
}

TEST_CASE("credibility fit: recovers the model its samples were drawn from",
          "[relocalizer][credibility]") {
  CredibilityModel truth;
  truth.weights[0] = -2.0;
  truth.weights[3] = 0.8;  // log_matches
  truth.weights[8] = -2.5;  // rival_share
  auto fitted = FitCredibility(DrawnFrom(truth, 20000, 7), 1.0);
  REQUIRE(fitted.ok());
  CHECK(fitted->weights[0] == Approx(-2.0).margin(0.4));
  CHECK(fitted->weights[3] == Approx(0.8).margin(0.1));
  CHECK(fitted->weights[8] == Approx(-2.5).margin(0.3));
  // Features absent from the data get no weight from it.
  CHECK(std::abs(fitted->weights[1]) < 1e-6);
  CHECK(std::abs(fitted->weights[7]) < 1e-6);
  // Calibrated on fresh samples of the same model: predicted and observed agree per band.
  const std::vector<CredibilitySample> fresh = DrawnFrom(truth, 20000, 8);
  for (double low : {0.1, 0.4, 0.7}) {
    double predicted = 0, observed = 0;
    int n = 0;
    for (const CredibilitySample& sample : fresh) {
      const double p = Credibility(*fitted, sample.guess);
      if (p < low || p >= low + 0.2) continue;
      predicted += p;
      observed += sample.within_window;
      ++n;
    }
    REQUIRE(n > 500);
    CHECK(observed / n == Approx(predicted / n).margin(0.04));
  }
}

TEST_CASE("credibility fit: refuses what it cannot fit", "[relocalizer][credibility]") {
  CredibilityModel truth;
  truth.weights[0] = -1.0;
  std::vector<CredibilitySample> samples = DrawnFrom(truth, 50, 1);
  CHECK_FALSE(FitCredibility({samples.begin(), samples.begin() + 9}).ok());
  CHECK_FALSE(FitCredibility(samples, -1.0).ok());
  CHECK_FALSE(FitCredibility(samples, std::nan("")).ok());
  for (CredibilitySample& sample : samples) sample.within_window = false;
  const auto one_class = FitCredibility(samples);
  REQUIRE_FALSE(one_class.ok());
  CHECK_THAT(one_class.message(), Catch::Contains("outside the window"));
  // A separable feature: the penalty keeps the weights finite.
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].guess.agreement.corroborated = i % 2 == 0;
    samples[i].within_window = i % 2 == 0;
  }
  const auto separable = FitCredibility(samples, 1.0);
  REQUIRE(separable.ok());
  CHECK(std::isfinite(separable->weights[7]));
  CHECK(separable->weights[7] > 2.0);
}

TEST_CASE("credibility model file: round trip and strict errors", "[relocalizer][credibility]") {
  CredibilityModel model;
  for (int i = 0; i < kCredibilityFeatureCount; ++i) model.weights[i] = 0.25 * i - 1.0;
  model.provenance = "test";
  const std::string path = ScratchFile("model.json");
  REQUIRE(SaveCredibilityModel(path, model).ok());
  auto loaded = LoadCredibilityModel(path);
  REQUIRE(loaded.ok());
  CHECK(loaded->weights == model.weights);
  CHECK(loaded->provenance == "test");
  const auto fails_with = [&](const std::string& text, const std::string& expected) {
    std::ofstream(path) << text;
    const auto result = LoadCredibilityModel(path);
    REQUIRE_FALSE(result.ok());
    CHECK_THAT(result.message(), Catch::Contains(path));
    CHECK_THAT(result.message(), Catch::Contains(expected));
  };
  std::ifstream in(path);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fails_with("{", "not valid JSON");
  fails_with(R"({"format": "other", "version": 1, "weights": {}})", "format");
  fails_with(R"({"format": "vireloc-credibility", "version": 2, "weights": {}})", "version");
  fails_with(R"({"format": "vireloc-credibility", "version": 1, "weights": {"bias": 1}})",
             "weights.objects: missing");
  std::string unknown = good;
  unknown.replace(unknown.find("\"bias\""), 6, "\"biass\"");
  fails_with(unknown, "weights.biass: not a credibility feature");
  std::string quoted = good;
  REQUIRE(quoted.find("\"bias\": -1.0") != std::string::npos);
  quoted.replace(quoted.find("\"bias\": -1.0"), 12, "\"bias\": \"-1.0\"");
  fails_with(quoted, "weights.bias = \"-1.0\": must be a number");
  std::string twice = good;
  twice.replace(twice.rfind('}'), 1, ", \"format\": \"vireloc-credibility\"}");
  fails_with(twice, "key 'format' given twice");
  model.weights[3] = std::nan("");
  CHECK_FALSE(SaveCredibilityModel(path, model).ok());
  std::filesystem::remove(path);
  CHECK_THAT(LoadCredibilityModel(path).message(), Catch::Contains(path));
}

TEST_CASE("credibility in a query: agreement between pipelines and among rivals",
          "[relocalizer][credibility]") {
  std::vector<PoseGuess> points = {At(APointGuess(80), 0, 0), At(APointGuess(40), 20, 0)};
  std::vector<PoseGuess> objects = {At(AnObjectGuess(0.3, 4), 2, 1)};
  CredibilityModel model;
  model.weights[7] = 2.0;  // corroborated
  model.weights[8] = -1.0;  // rival_share
  // Keyframes: three near the origin, one 20 m off.
  const std::vector<Eigen::Vector2d> keyframes = {{0, 0}, {1, 0}, {0, 3}, {20, 1}};
  internal::AnnotateGuesses(&points, &objects, keyframes, LocalizerWindow{}, model);
  CHECK(points[0].agreement.corroborated);
  CHECK_FALSE(points[1].agreement.corroborated);
  CHECK(objects[0].agreement.corroborated);
  // Each point guess's rival is the other place (80 vs 40 matches); the lone object has none.
  CHECK(points[0].agreement.rival_share == Approx(40.0 / 120.0));
  CHECK(points[1].agreement.rival_share == Approx(80.0 / 120.0));
  CHECK(objects[0].agreement.rival_share == 0);
  CHECK(points[0].agreement.map_share == Approx(0.75));
  CHECK(points[1].agreement.map_share == Approx(0.25));
  CHECK(objects[0].agreement.map_share == Approx(0.75));
  CHECK(points[0].credibility == Approx(1.0 / (1.0 + std::exp(-(2.0 - 1.0 / 3.0)))));
  CHECK(points[1].credibility == Approx(1.0 / (1.0 + std::exp(2.0 / 3.0))));
}

TEST_CASE("credibility orders places and within a place the pipelines' order stands",
          "[relocalizer][credibility]") {
  // A metric guess and a keyframe pose 1.5 m apart are one place for the localizer;
  // the keyframe pose happens to score higher. Another place 20 m off lies between them.
  PoseGuess metric = At(APointGuess(60, true, 55), 0, 0);
  metric.credibility = 0.3;
  PoseGuess elsewhere = At(APointGuess(70), 20, 0);
  elsewhere.credibility = 0.6;
  PoseGuess keyframe = At(APointGuess(80), 1.5, 0);
  keyframe.credibility = 0.9;
  const std::vector<PoseGuess> ordered =
      internal::OrderByPlaceCredibility({metric, elsewhere, keyframe}, LocalizerWindow{});
  REQUIRE(ordered.size() == 3);
  CHECK(ordered[0].metric);  // the place's most precise guess leads it
  CHECK(ordered[1].matches == 80);
  CHECK(ordered[2].matches == 70);
  // Another heading is another place (the localizer's window is 30 deg).
  PoseGuess turned = keyframe;
  turned.X_WB = PlanarPose(1.5, 0, DegToRad(90));
  const std::vector<PoseGuess> apart =
      internal::OrderByPlaceCredibility({metric, elsewhere, turned}, LocalizerWindow{});
  CHECK(apart[0].matches == 80);
  CHECK(apart[1].matches == 70);
  CHECK(apart[2].metric);
}

}  // namespace vireloc
