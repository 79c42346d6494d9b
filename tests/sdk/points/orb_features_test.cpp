#include "vireloc/orb_features.hpp"

#include <catch2/catch.hpp>

#include "points/guided_matcher.hpp"
#include "sdk/map/photo_walk.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc {

TEST_CASE("ORB on a real photograph finds the requested number of features") {
  const testing::PhotoWalk walk("Path");
  const cv::Mat view = walk.ViewAt(1.0);
  auto features = ExtractOrbFeatures(testing::View(view), OrbOptions{});
  REQUIRE(features.ok());
  CHECK(features->descriptors.size() >= 900);
  CHECK(features->descriptors.size() <= 1000);
  REQUIRE(features->keypoints.size() == features->descriptors.size());
  for (const Keypoint& k : features->keypoints) {
    CHECK(k.x_px >= 0);
    CHECK(k.x_px < 640);
    CHECK(k.angle_deg >= 0);
    CHECK(k.angle_deg < 360);
    CHECK(k.octave >= 0);
    CHECK(k.octave < 8);
  }
  // A textureless image has no features and is not an error.
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  auto none = ExtractOrbFeatures(testing::View(blank), OrbOptions{});
  REQUIRE(none.ok());
  CHECK(none->descriptors.empty());
}

TEST_CASE("ORB rejects bad input with a message naming the field") {
  OrbOptions options;
  options.feature_count = 0;
  const cv::Mat blank(48, 64, CV_8UC1, cv::Scalar(0));
  auto bad = ExtractOrbFeatures(testing::View(blank), options);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.message().find("orb.feature_count = 0") == 0);
  auto empty = ExtractOrbFeatures(ImageView{}, OrbOptions{});
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.message().find("empty") != std::string::npos);
}

TEST_CASE("direct-index matching finds most of the exhaustive matches, rotation consistent") {
  auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(vocabulary.ok());
  const testing::PhotoWalk walk("Path");
  const cv::Mat a = walk.ViewAt(1.0);
  const cv::Mat b = walk.ViewAt(1.1, {8.0, 1.0, 10, 2, 5});  // moved, turned 8 deg, re-lit
  const cv::Mat other = testing::PhotoWalk("Patak").ViewAt(1.0);
  auto fa = ExtractOrbFeatures(testing::View(a), {});
  auto fb = ExtractOrbFeatures(testing::View(b), {});
  auto fo = ExtractOrbFeatures(testing::View(other), {});
  REQUIRE((fa.ok() && fb.ok() && fo.ok()));

  auto grouped = [&](const OrbFeatures& f, BowVector* bow, FeatureGroups* groups) {
    vocabulary->Transform(f.descriptors, bow, groups, 3);
    internal::GroupedFeatures view;
    view.keypoints = f.keypoints.data();
    view.descriptors = f.descriptors.data();
    view.group_nodes = groups->node_ids.data();
    view.group_begin = groups->group_begin.data();
    view.group_count = static_cast<std::uint32_t>(groups->node_ids.size());
    view.order = groups->features.data();
    return view;
  };
  // The keyframe side must be in group order: reorder b's features.
  BowVector bow_a, bow_b, bow_o;
  FeatureGroups groups_a, groups_b, groups_o;
  const internal::GroupedFeatures query = grouped(*fa, &bow_a, &groups_a);
  grouped(*fb, &bow_b, &groups_b);
  OrbFeatures b_sorted;
  for (std::uint32_t i : groups_b.features) {
    b_sorted.keypoints.push_back(fb->keypoints[i]);
    b_sorted.descriptors.push_back(fb->descriptors[i]);
  }
  internal::GroupedFeatures keyframe;
  keyframe.keypoints = b_sorted.keypoints.data();
  keyframe.descriptors = b_sorted.descriptors.data();
  keyframe.group_nodes = groups_b.node_ids.data();
  keyframe.group_begin = groups_b.group_begin.data();
  keyframe.group_count = static_cast<std::uint32_t>(groups_b.node_ids.size());

  const internal::MatchOptions options;
  const auto guided = internal::MatchByDirectIndex(query, keyframe, options);
  const auto exhaustive = internal::MatchExhaustive(*fa, b_sorted, options);
  INFO("guided " << guided.size() << " exhaustive " << exhaustive.size());
  CHECK(guided.size() >= 100);
  CHECK(guided.size() >= exhaustive.size() / 2);
  // Every match agrees with the 8 degree turn (within the three bins kept).
  int consistent = 0;
  for (const auto& m : guided) {
    double delta = b_sorted.keypoints[m.keyframe].angle_deg - fa->keypoints[m.query].angle_deg;
    delta = std::fmod(delta + 720.0, 360.0);
    if (delta < 36.0 || delta > 324.0) ++consistent;
  }
  CHECK(consistent >= static_cast<int>(0.9 * guided.size()));

  // Unrelated photo: almost nothing survives.
  OrbFeatures o_sorted;
  grouped(*fo, &bow_o, &groups_o);
  for (std::uint32_t i : groups_o.features) {
    o_sorted.keypoints.push_back(fo->keypoints[i]);
    o_sorted.descriptors.push_back(fo->descriptors[i]);
  }
  keyframe.keypoints = o_sorted.keypoints.data();
  keyframe.descriptors = o_sorted.descriptors.data();
  keyframe.group_nodes = groups_o.node_ids.data();
  keyframe.group_begin = groups_o.group_begin.data();
  keyframe.group_count = static_cast<std::uint32_t>(groups_o.node_ids.size());
  const auto unrelated = internal::MatchByDirectIndex(query, keyframe, options);
  INFO("unrelated " << unrelated.size());
  CHECK(unrelated.size() < 20);
}

}  // namespace vireloc
