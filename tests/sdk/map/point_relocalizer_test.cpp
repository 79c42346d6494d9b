#include "vireloc/point_relocalizer.hpp"

#include <catch2/catch.hpp>
#include <thread>

#include "sdk/map/photo_walk.hpp"

namespace vireloc {
namespace {

constexpr double kStepM = 0.3;

struct Fixture {
  std::shared_ptr<const Vocabulary> vocabulary;
  std::shared_ptr<VisualMap> map;
  std::vector<std::string> photos = {"Path", "SafeLanding", "ColdRipple"};
  // Each photo is a wall of its own corridor, at y = 10 * index.
  std::vector<std::pair<int, double>> keyframe_place;  // photo index, x_m
};

// Built per test case (no state shared between tests).
Fixture BuildFixture(std::vector<std::string> photos = {"Path", "SafeLanding", "ColdRipple"}) {
    Fixture f;
    f.photos = std::move(photos);
    auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
    REQUIRE(vocabulary.ok());
    f.vocabulary = std::make_shared<const Vocabulary>(std::move(vocabulary).value());
    auto map = VisualMap::Create(f.vocabulary);
    REQUIRE(map.ok());
    f.map = std::make_shared<VisualMap>(std::move(map).value());
    for (int p = 0; p < static_cast<int>(f.photos.size()); ++p) {
      const testing::PhotoWalk walk(f.photos[p]);
      for (double x = 0; x <= walk.length_m(); x += kStepM) {
        const cv::Mat view = walk.ViewAt(x);
        auto added = f.map->AddFrame(
            {testing::View(view), 10.0 * p + x, 0, testing::PhotoWalk::PoseAt(x, 10.0 * p)});
        REQUIRE(added.ok());
        // Stretches of sky have too few features and are not keyframes.
        if (added->decision == FrameDecision::kKeyframeAdded) f.keyframe_place.emplace_back(p, x);
      }
    }
    REQUIRE(f.keyframe_place.size() == f.map->keyframe_count());
    return f;
}

PointRelocalizer MakeRelocalizer(const Fixture& f, const PointRelocalizerOptions& options = {}) {
  auto relocalizer = PointRelocalizer::Create(f.map, options);
  REQUIRE(relocalizer.ok());
  return std::move(relocalizer).value();
}

}  // namespace

TEST_CASE("a query from a mapped pose returns that keyframe first") {
  const Fixture f = BuildFixture();
  const PointRelocalizer relocalizer = MakeRelocalizer(f);
  int checked = 0;
  for (std::uint32_t id = 0; id < f.keyframe_place.size(); id += 3) {
    const auto [photo, x] = f.keyframe_place[id];
    // Same pose, other lighting and sensor noise.
    const cv::Mat query = testing::PhotoWalk(f.photos[photo]).ViewAt(x, {0, 1.0, 25, 3, id + 1u});
    auto result = relocalizer.Relocalize(testing::View(query));
    REQUIRE(result.ok());
    INFO("keyframe " << id << ": " << result->reason);
    REQUIRE(result->status == PointRelocalizationStatus::kFound);
    CHECK(result->guesses[0].keyframe_id == id);
    CHECK(result->guesses[0].X_WB.isApprox(testing::PhotoWalk::PoseAt(x, 10.0 * photo)));
    CHECK(result->guesses.size() <= 5);
    for (std::size_t i = 1; i < result->guesses.size(); ++i) {
      CHECK(result->guesses[i - 1].matches >= result->guesses[i].matches);
    }
    ++checked;
  }
  CHECK(checked >= 8);
}

TEST_CASE("a query offset from the mapping pass finds a keyframe within a step") {
  const Fixture f = BuildFixture();
  const PointRelocalizer relocalizer = MakeRelocalizer(f);
  int within = 0, total = 0;
  for (int photo = 0; photo < 3; ++photo) {
    const testing::PhotoWalk walk(f.photos[photo]);
    for (double x = 0.15; x < walk.length_m(); x += 0.6) {
      // 0.15 m between keyframes, turned 5 degrees, a little closer, other light.
      const cv::Mat query = walk.ViewAt(x, {5.0, 1.05, -20, 2, 9});
      auto result = relocalizer.Relocalize(testing::View(query));
      REQUIRE(result.ok());
      ++total;
      if (result->status != PointRelocalizationStatus::kFound) continue;
      const Eigen::Vector3d truth = testing::PhotoWalk::PoseAt(x, 10.0 * photo).translation();
      if ((result->guesses[0].X_WB.translation() - truth).norm() <= kStepM) ++within;
    }
  }
  INFO(within << " of " << total);
  CHECK(within >= 0.9 * total);
}

TEST_CASE("a place never mapped returns no accepted candidate and says why") {
  const Fixture f = BuildFixture();
  const PointRelocalizer relocalizer = MakeRelocalizer(f);
  for (const char* photo : {"BytheWater", "Patak", "Shell", "Elarun"}) {
    const testing::PhotoWalk walk(photo);
    for (double x : {0.5, 2.0}) {
      const cv::Mat query = walk.ViewAt(x);
      auto result = relocalizer.Relocalize(testing::View(query));
      REQUIRE(result.ok());
      INFO(photo << " " << x << ": " << result->reason);
      CHECK(result->status != PointRelocalizationStatus::kFound);
      CHECK(result->guesses.empty());
      CHECK_FALSE(result->reason.empty());
    }
  }
}

TEST_CASE("too few features and an empty map are reported as such") {
  const Fixture f = BuildFixture({"Path"});
  const PointRelocalizer relocalizer = MakeRelocalizer(f);
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(40));
  auto blank_result = relocalizer.Relocalize(testing::View(blank));
  REQUIRE(blank_result.ok());
  CHECK(blank_result->status == PointRelocalizationStatus::kTooFewFeatures);
  CHECK(blank_result->reason == "query frame has 0 ORB features < min_features 50");

  auto empty = VisualMap::Create(f.vocabulary);
  REQUIRE(empty.ok());
  auto on_empty = PointRelocalizer::Create(std::make_shared<const VisualMap>(std::move(empty).value()));
  REQUIRE(on_empty.ok());
  const cv::Mat query = testing::PhotoWalk("Path").ViewAt(1.0);
  auto result = on_empty->Relocalize(testing::View(query));
  REQUIRE(result.ok());
  CHECK(result->status == PointRelocalizationStatus::kNoCandidate);
  CHECK(result->reason == "the map has no keyframes");

  PointRelocalizerOptions bad;
  bad.top_k = 0;
  auto invalid = PointRelocalizer::Create(f.map, bad);
  REQUIRE_FALSE(invalid.ok());
  CHECK(invalid.message() == "relocalizer.top_k = 0.000000: must be >= 1");
}

TEST_CASE("the inverted index ranks like brute force over every keyframe") {
  const Fixture f = BuildFixture({"Path", "SafeLanding"});
  const PointRelocalizer relocalizer = MakeRelocalizer(f);
  const testing::PhotoWalk walk(f.photos[1]);
  const cv::Mat query = walk.ViewAt(1.0, {3.0, 1.0, 10, 2, 4});
  auto features = ExtractOrbFeatures(testing::View(query), relocalizer.options().orb);
  REQUIRE(features.ok());
  auto fast = relocalizer.RelocalizeFeatures(*features);
  auto brute = relocalizer.RelocalizeBruteForce(*features);
  REQUIRE(fast.ok());
  REQUIRE(brute.ok());
  REQUIRE(fast->status == PointRelocalizationStatus::kFound);
  REQUIRE(brute->status == PointRelocalizationStatus::kFound);
  CHECK(fast->guesses[0].keyframe_id == brute->guesses[0].keyframe_id);
  CHECK(fast->guesses[0].matches == brute->guesses[0].matches);
  CHECK(brute->candidates_matched == static_cast<int>(f.map->keyframe_count()));
  CHECK(fast->candidates_matched < brute->candidates_matched);
}

TEST_CASE("relocalization runs while another thread extends the map") {
  auto loaded = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(loaded.ok());
  auto vocabulary = std::make_shared<const Vocabulary>(std::move(loaded).value());
  auto map = VisualMap::Create(vocabulary);
  REQUIRE(map.ok());
  auto shared = std::make_shared<VisualMap>(std::move(map).value());
  const testing::PhotoWalk walk("Path");
  std::vector<cv::Mat> views;
  for (double x = 0; x <= 3.0; x += 0.3) views.push_back(walk.ViewAt(x));
  REQUIRE(shared->AddFrame({testing::View(views[0]), 0, 0, PlanarPose(0, 0, 0)}).ok());
  auto relocalizer = PointRelocalizer::Create(shared);
  REQUIRE(relocalizer.ok());
  std::thread mapper([&] {
    for (std::size_t i = 1; i < views.size(); ++i) {
      auto added = shared->AddFrame({testing::View(views[i]), double(i), 0, PlanarPose(0.3 * i, 0, 0)});
      REQUIRE(added.ok());
    }
  });
  int found = 0;
  for (int i = 0; i < 8; ++i) {
    auto result = relocalizer->Relocalize(testing::View(views[i % views.size()]));
    REQUIRE(result.ok());
    if (result->status == PointRelocalizationStatus::kFound) ++found;
  }
  mapper.join();
  CHECK(found >= 1);
  CHECK(shared->keyframe_count() == views.size());
  auto last = relocalizer->Relocalize(testing::View(views.back()));
  REQUIRE(last.ok());
  REQUIRE(last->status == PointRelocalizationStatus::kFound);
  CHECK(last->guesses[0].keyframe_id == views.size() - 1);
}

}  // namespace vireloc

namespace vireloc {
namespace {

// The view from nearer the wall: the central part of the image enlarged by `zoom`,
// so its features are found about log(zoom)/log(1.2) pyramid octaves from the map's.
cv::Mat Zoomed(const cv::Mat& view, double zoom) {
  const int w = static_cast<int>(view.cols / zoom), h = static_cast<int>(view.rows / zoom);
  cv::Mat enlarged;
  cv::resize(view(cv::Rect((view.cols - w) / 2, (view.rows - h) / 2, w, h)), enlarged, view.size(), 0, 0,
             cv::INTER_LINEAR);
  return enlarged;
}

}  // namespace

TEST_CASE("a place seen from another distance is recognized on matches across octaves") {
  const Fixture f = BuildFixture();
  const PointRelocalizer relocalizer = MakeRelocalizer(f);
  int found = 0, queries = 0, cross_octave = 0;
  for (std::uint32_t id = 1; id < f.keyframe_place.size(); id += 3) {
    const auto [photo, x] = f.keyframe_place[id];
    const cv::Mat query = Zoomed(testing::PhotoWalk(f.photos[photo]).ViewAt(x, {0, 1.0, 25, 3, id + 7u}), 1.44);
    auto result = relocalizer.Relocalize(testing::View(query));
    REQUIRE(result.ok());
    ++queries;
    if (result->status != PointRelocalizationStatus::kFound) continue;
    const PointGuess& best = result->guesses[0];
    INFO("keyframe " << id << ": " << result->reason << ", all matches " << best.all_matches);
    CHECK(best.all_matches >= PointRelocalizerOptions{}.min_matches);
    CHECK(best.all_matches >= best.matches);
    CHECK(std::abs(best.X_WB.translation().y() - 10.0 * photo) < 1e-9);  // the right corridor
    cross_octave += best.matches < PointRelocalizerOptions{}.min_matches;
    ++found;
  }
  INFO(found << " of " << queries << " found, " << cross_octave << " on mostly cross-octave matches");
  REQUIRE(queries >= 5);
  CHECK(found >= 0.8 * queries);
  // The case the all-match gate exists for: too few same-octave matches on their own.
  CHECK(cross_octave >= 1);
}

}  // namespace vireloc
