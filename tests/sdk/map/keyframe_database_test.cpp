#include "map/keyframe_database.hpp"

#include <catch2/catch.hpp>

#include "sdk/map/photo_walk.hpp"
#include "vireloc/orb_features.hpp"

namespace vireloc {

TEST_CASE("inverted-index scores equal the L1 score over full vectors") {
  auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(vocabulary.ok());
  internal::KeyframeDatabase database(vocabulary->word_count());
  std::vector<BowVector> bows;
  for (const char* photo : {"Path", "SafeLanding"}) {
    const testing::PhotoWalk walk(photo);
    for (double x = 0; x <= 3.0; x += 0.5) {
      auto features = ExtractOrbFeatures(testing::View(walk.ViewAt(x)), OrbOptions{});
      REQUIRE(features.ok());
      bows.emplace_back();
      vocabulary->Transform(features->descriptors, &bows.back());
      database.Add(internal::StoredKeyframe{}, bows.back());
    }
  }
  const testing::PhotoWalk walk("Path");
  auto query_features = ExtractOrbFeatures(testing::View(walk.ViewAt(1.2, {4, 1.0, 10, 2, 1})), {});
  REQUIRE(query_features.ok());
  BowVector query;
  vocabulary->Transform(query_features->descriptors, &query);

  // No filtering: every keyframe sharing a word comes back, best score first.
  internal::QueryOptions all{0.0, 0.0, 1000};
  internal::QueryStats stats;
  const auto candidates = database.Query(query, all, &stats);
  REQUIRE(candidates.size() == bows.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double expected = Vocabulary::Score(query, bows[candidates[i].keyframe]);
    CHECK(candidates[i].score == Approx(expected).margin(1e-5));
    if (i > 0) CHECK(candidates[i - 1].score >= candidates[i].score);
  }
  // The best is a view of the same photo near x = 1.2 (keyframe 2 or 3 of Path).
  CHECK((candidates[0].keyframe == 2 || candidates[0].keyframe == 3));
  CHECK(stats.best_score == Approx(candidates[0].score));

  // The shared-word filter and the cap.
  internal::QueryOptions strict{0.9, 0.0, 3};
  const auto few = database.Query(query, strict, nullptr);
  CHECK(few.size() <= 3);
  for (const auto& c : few) CHECK(c.shared_words >= 0.9 * stats.max_shared_words);

  // The rebuilt per-keyframe vectors equal what was indexed.
  const std::vector<BowVector> rebuilt = database.AllBowVectors();
  REQUIRE(rebuilt.size() == bows.size());
  for (std::size_t k = 0; k < bows.size(); ++k) {
    REQUIRE(rebuilt[k].size() == bows[k].size());
    for (std::size_t j = 0; j < bows[k].size(); ++j) {
      CHECK(rebuilt[k][j].word == bows[k][j].word);
      CHECK(rebuilt[k][j].weight == bows[k][j].weight);
    }
  }
}

}  // namespace vireloc
