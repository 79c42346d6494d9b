#include "vireloc/vocabulary.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include "common/atomic_file.hpp"
#include "common/binary_io.hpp"
#include "sdk/map/photo_walk.hpp"
#include "vireloc/orb_features.hpp"

namespace vireloc {
namespace {

OrbDescriptor RandomDescriptor(std::mt19937_64* rng) {
  return {(*rng)(), (*rng)(), (*rng)(), (*rng)()};
}

OrbDescriptor FlipBits(OrbDescriptor d, int bits, std::mt19937_64* rng) {
  std::uniform_int_distribution<int> bit(0, 255);
  std::set<int> flipped;
  while (static_cast<int>(flipped.size()) < bits) flipped.insert(bit(*rng));
  for (int b : flipped) d[b / 64] ^= std::uint64_t{1} << (b % 64);
  return d;
}

// 3 well separated groups x 3 sub-clusters x 20 samples; each sub-cluster is one
// training image, except that image 1 also holds 5 samples of sub-cluster 0.
struct KnownSet {
  std::vector<std::vector<OrbDescriptor>> images;
  std::vector<std::vector<OrbDescriptor>> clusters;
};

KnownSet MakeKnownSet() {
  std::mt19937_64 rng(7);
  KnownSet set;
  for (int g = 0; g < 3; ++g) {
    const OrbDescriptor group = RandomDescriptor(&rng);
    for (int s = 0; s < 3; ++s) {
      const OrbDescriptor centre = FlipBits(group, 40, &rng);
      std::vector<OrbDescriptor> cluster;
      for (int i = 0; i < 20; ++i) cluster.push_back(FlipBits(centre, 3, &rng));
      set.clusters.push_back(cluster);
      set.images.push_back(cluster);
    }
  }
  set.images[1].insert(set.images[1].end(), set.clusters[0].begin(), set.clusters[0].begin() + 5);
  return set;
}

std::vector<OrbDescriptor> PhotoDescriptors(const std::string& wallpaper, double x_m) {
  const testing::PhotoWalk walk(wallpaper);
  const cv::Mat view = walk.ViewAt(x_m);
  auto features = ExtractOrbFeatures(testing::View(view), OrbOptions{});
  REQUIRE(features.ok());
  return features->descriptors;
}

std::string DefaultVocabularyPath() { return VIRELOC_DEFAULT_VOCABULARY_PATH; }

}  // namespace

TEST_CASE("training on a known descriptor set gives the expected tree and weights") {
  const KnownSet set = MakeKnownSet();
  auto vocabulary = Vocabulary::Train(set.images, {3, 2, 10}, 42);
  REQUIRE(vocabulary.ok());
  CHECK(vocabulary->branching() == 3);
  CHECK(vocabulary->levels() == 2);
  CHECK(vocabulary->node_count() == 1 + 3 + 9);
  REQUIRE(vocabulary->word_count() == 9);

  std::set<std::uint32_t> words;
  for (std::size_t c = 0; c < set.clusters.size(); ++c) {
    const std::uint32_t word = vocabulary->WordOf(set.clusters[c][0]);
    for (const OrbDescriptor& d : set.clusters[c]) CHECK(vocabulary->WordOf(d) == word);
    words.insert(word);
    // IDF: sub-cluster 0 appears in 2 of the 9 images, every other one in 1.
    const double expected = std::log(9.0 / (c == 0 ? 2.0 : 1.0));
    CHECK(vocabulary->WordWeight(word) == Approx(expected).epsilon(1e-5));
  }
  CHECK(words.size() == 9);
}

TEST_CASE("fewer descriptors than k become one leaf each") {
  std::mt19937_64 rng(3);
  std::vector<OrbDescriptor> few = {RandomDescriptor(&rng), RandomDescriptor(&rng),
                                    RandomDescriptor(&rng), RandomDescriptor(&rng)};
  auto vocabulary = Vocabulary::Train({few}, {10, 5, 10}, 1);
  REQUIRE(vocabulary.ok());
  CHECK(vocabulary->word_count() == 4);
  CHECK(vocabulary->node_count() == 5);
  std::set<std::uint32_t> words;
  for (const auto& d : few) words.insert(vocabulary->WordOf(d));
  CHECK(words.size() == 4);
}

TEST_CASE("training is deterministic for a seed and validates its options") {
  const KnownSet set = MakeKnownSet();
  auto a = Vocabulary::Train(set.images, {3, 3, 5}, 11);
  auto b = Vocabulary::Train(set.images, {3, 3, 5}, 11);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->ToBytes() == b->ToBytes());

  auto bad = Vocabulary::Train(set.images, {1, 3, 5}, 11);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.message() == "vocabulary.branching = 1: must be in [2, 64]");
  auto empty = Vocabulary::Train({{}, {}}, {}, 1);
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.message().find("no descriptors") != std::string::npos);
}

TEST_CASE("the default vocabulary loads and has the build's shape") {
  auto vocabulary = Vocabulary::Load(DefaultVocabularyPath());
  REQUIRE(vocabulary.ok());
  CHECK(vocabulary->branching() == 10);
  CHECK(vocabulary->levels() == 5);
  CHECK(vocabulary->word_count() > 20000);
  CHECK(vocabulary->word_count() <= 100000);
}

TEST_CASE("save and load round trip is bit-identical and transforms the same") {
  auto vocabulary = Vocabulary::Load(DefaultVocabularyPath());
  REQUIRE(vocabulary.ok());
  const std::string path = std::string(VIRELOC_BINARY_DIR) + "/points_test_roundtrip.vvoc";
  REQUIRE(vocabulary->Save(path).ok());
  auto original_bytes = internal::ReadWholeFile(DefaultVocabularyPath());
  auto saved_bytes = internal::ReadWholeFile(path);
  REQUIRE(saved_bytes.ok());
  CHECK(*saved_bytes == *original_bytes);
  auto reloaded = Vocabulary::Load(path);
  REQUIRE(reloaded.ok());
  CHECK(reloaded->checksum() == vocabulary->checksum());

  const std::vector<OrbDescriptor> descriptors = PhotoDescriptors("Path", 1.0);
  REQUIRE(descriptors.size() > 500);
  BowVector a, b;
  FeatureGroups ga, gb;
  vocabulary->Transform(descriptors, &a, &ga, 3);
  reloaded->Transform(descriptors, &b, &gb, 3);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].word == b[i].word);
    CHECK(a[i].weight == b[i].weight);
  }
  CHECK(ga.node_ids == gb.node_ids);
  CHECK(ga.features == gb.features);
  std::remove(path.c_str());
}

TEST_CASE("corrupted, truncated and wrong-version vocabulary files are errors") {
  const KnownSet set = MakeKnownSet();
  auto vocabulary = Vocabulary::Train(set.images, {3, 2, 10}, 42);
  REQUIRE(vocabulary.ok());
  const std::vector<std::uint8_t> good = vocabulary->ToBytes();
  REQUIRE(Vocabulary::FromBytes(good.data(), good.size(), "good").ok());

  std::vector<std::uint8_t> flipped = good;
  flipped[100] ^= 0x10;
  auto corrupted = Vocabulary::FromBytes(flipped.data(), flipped.size(), "flipped.vvoc");
  REQUIRE_FALSE(corrupted.ok());
  CHECK(corrupted.message() == "flipped.vvoc: payload checksum mismatch (corrupted file)");

  for (std::size_t size : {std::size_t{0}, std::size_t{10}, std::size_t{64}, good.size() - 1}) {
    auto truncated = Vocabulary::FromBytes(good.data(), size, "short.vvoc");
    REQUIRE_FALSE(truncated.ok());
    CHECK(truncated.message().find("short.vvoc: truncated") == 0);
  }

  std::vector<std::uint8_t> versioned = good;
  versioned[4] = 99;  // version field; the header checksum no longer matches either
  auto wrong_version = Vocabulary::FromBytes(versioned.data(), versioned.size(), "v99.vvoc");
  REQUIRE_FALSE(wrong_version.ok());
  CHECK(wrong_version.message() == "v99.vvoc: vocabulary format version 99: this build reads version 1");

  std::vector<std::uint8_t> magic = good;
  magic[0] = 'X';
  auto not_vocabulary = Vocabulary::FromBytes(magic.data(), magic.size(), "x.vvoc");
  REQUIRE_FALSE(not_vocabulary.ok());
  CHECK(not_vocabulary.message().find("bad magic") != std::string::npos);

  auto missing = Vocabulary::Load("/nonexistent/vocabulary.vvoc");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.message().find("/nonexistent/vocabulary.vvoc: cannot open") == 0);
}

TEST_CASE("BoW vectors are normalised and the L1 score matches brute force over full vectors") {
  auto vocabulary = Vocabulary::Load(DefaultVocabularyPath());
  REQUIRE(vocabulary.ok());
  const std::vector<std::vector<OrbDescriptor>> images = {
      PhotoDescriptors("Path", 1.0), PhotoDescriptors("Path", 1.3), PhotoDescriptors("Autumn", 2.0)};
  std::vector<BowVector> bows(images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    FeatureGroups groups;
    vocabulary->Transform(images[i], &bows[i], &groups, 3);
    double sum = 0;
    for (std::size_t j = 0; j < bows[i].size(); ++j) {
      sum += bows[i][j].weight;
      if (j > 0) CHECK(bows[i][j - 1].word < bows[i][j].word);
    }
    CHECK(sum == Approx(1.0).epsilon(1e-5));
    // The direct index partitions the features, and each group is one node.
    std::vector<std::uint32_t> all = groups.features;
    std::sort(all.begin(), all.end());
    for (std::uint32_t f = 0; f < all.size(); ++f) CHECK(all[f] == f);
    CHECK(groups.group_begin.back() == images[i].size());
    CHECK(std::is_sorted(groups.node_ids.begin(), groups.node_ids.end()));
  }
  for (std::size_t i = 0; i < bows.size(); ++i) {
    for (std::size_t j = 0; j < bows.size(); ++j) {
      std::vector<double> a(vocabulary->word_count(), 0.0), b(vocabulary->word_count(), 0.0);
      for (const BowEntry& e : bows[i]) a[e.word] = e.weight;
      for (const BowEntry& e : bows[j]) b[e.word] = e.weight;
      double l1 = 0;
      for (std::size_t w = 0; w < a.size(); ++w) l1 += std::abs(a[w] - b[w]);
      CHECK(Vocabulary::Score(bows[i], bows[j]) == Approx(1.0 - 0.5 * l1).margin(1e-5));
    }
  }
  // Overlapping views of one photo score higher than views of different photos.
  CHECK(Vocabulary::Score(bows[0], bows[1]) > 2 * Vocabulary::Score(bows[0], bows[2]));
}

}  // namespace vireloc

namespace vireloc {

// Issue 20: a header whose L is shallower than the tree (its CRC recomputed, so only
// the shape check can catch it) made descent stop at an inner node and index word
// weights with kNoWord; non-zero padding passed unchecked.
TEST_CASE("a header that contradicts the tree or has non-zero padding is an error") {
  auto loaded = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(loaded.ok());
  const std::vector<std::uint8_t> good = loaded->ToBytes();
  const auto with_header_crc = [](std::vector<std::uint8_t> bytes) {
    const std::uint32_t crc = internal::Crc32(bytes.data(), 36);
    std::memcpy(bytes.data() + 36, &crc, 4);
    return bytes;
  };
  for (std::uint32_t levels = 1; levels < static_cast<std::uint32_t>(loaded->levels()); ++levels) {
    std::vector<std::uint8_t> shallow = good;
    std::memcpy(shallow.data() + 12, &levels, 4);
    shallow = with_header_crc(shallow);
    auto result = Vocabulary::FromBytes(shallow.data(), shallow.size(), "l.vvoc");
    REQUIRE_FALSE(result.ok());
    CHECK_THAT(result.message(),
               Catch::Contains("has children, but the header says L = " + std::to_string(levels)));
  }
  std::vector<std::uint8_t> padded = good;
  padded[50] = 0x7f;  // padding is outside the header CRC
  auto result = Vocabulary::FromBytes(padded.data(), padded.size(), "p.vvoc");
  REQUIRE_FALSE(result.ok());
  CHECK(result.message() == "p.vvoc: header byte 50 is not zero padding (corrupted file)");
}

}  // namespace vireloc
