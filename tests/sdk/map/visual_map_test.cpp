#include "vireloc/visual_map.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstring>

#include "common/atomic_file.hpp"
#include "common/binary_io.hpp"
#include "map/keyframe_policy.hpp"
#include "map/map_codec.hpp"
#include "map/map_sections.hpp"
#include "sdk/map/photo_walk.hpp"

namespace vireloc {
namespace {

std::shared_ptr<const Vocabulary> DefaultVocabulary() {
  auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(vocabulary.ok());
  return std::make_shared<const Vocabulary>(std::move(vocabulary).value());
}

std::string TempPath(const std::string& name) {
  return std::string(VIRELOC_BINARY_DIR) + "/map_test_" + name;
}

// A map of a walk along one photo, a keyframe every 0.5 m from camera 0.
VisualMap MapOfWalk(std::shared_ptr<const Vocabulary> vocabulary, const std::string& photo,
                    double step_m, int camera_id = 0) {
  auto map = VisualMap::Create(std::move(vocabulary));
  REQUIRE(map.ok());
  const testing::PhotoWalk walk(photo);
  for (double x = 0; x <= walk.length_m(); x += step_m) {
    const cv::Mat view = walk.ViewAt(x);
    CameraFrame frame;
    frame.image = testing::View(view);
    frame.timestamp_s = 100 + x;
    frame.camera_id = camera_id;
    frame.X_WB = testing::PhotoWalk::PoseAt(x);
    auto result = map->AddFrame(frame);
    REQUIRE(result.ok());
  }
  return std::move(map).value();
}

}  // namespace

TEST_CASE("keyframe policy keeps the first frame, then on motion, turn or new words") {
  const KeyframePolicy policy{0.25, 10.0, 0.5, 100};
  const Pose origin = PlanarPose(0, 0, 0);
  CHECK(internal::DecideKeyframe(policy, nullptr, origin, 0.0).keep);
  CHECK_FALSE(internal::DecideKeyframe(policy, &origin, PlanarPose(0.2, 0, 0), 0.1).keep);
  CHECK(internal::DecideKeyframe(policy, &origin, PlanarPose(0.3, 0, 0), 0.1).keep);
  CHECK(internal::DecideKeyframe(policy, &origin, PlanarPose(0, 0, 11 * M_PI / 180), 0.1).keep);
  CHECK_FALSE(internal::DecideKeyframe(policy, &origin, PlanarPose(0, 0, 9 * M_PI / 180), 0.1).keep);
  const auto fresh = internal::DecideKeyframe(policy, &origin, origin, 0.6);
  CHECK(fresh.keep);
  CHECK(fresh.reason == "new words 0.60 >= 0.50");
  CHECK(internal::NewWordFraction({1, 2, 3, 4}, {2, 4, 9}) == Approx(0.5));
}

TEST_CASE("mapping a walk keeps keyframes by the policy, and blank frames are not indexed") {
  auto vocabulary = DefaultVocabulary();
  auto map = VisualMap::Create(vocabulary);
  REQUIRE(map.ok());
  const testing::PhotoWalk walk("Path");
  int added = 0, skipped = 0;
  for (double x = 0; x <= 2.0; x += 0.1) {
    const cv::Mat view = walk.ViewAt(x);
    auto result = map->AddFrame({testing::View(view), x, 0, testing::PhotoWalk::PoseAt(x)});
    REQUIRE(result.ok());
    (result->decision == FrameDecision::kKeyframeAdded ? added : skipped)++;
  }
  // 0.1 m steps on a 0.25 m policy: roughly every third frame (new words may add some).
  CHECK(added >= 6);
  CHECK(added <= 12);
  CHECK(skipped >= 9);
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(90));
  auto blank_result = map->AddFrame({testing::View(blank), 9.0, 0, PlanarPose(5, 0, 0)});
  REQUIRE(blank_result.ok());
  CHECK(blank_result->decision == FrameDecision::kSkippedTooFewFeatures);
  CHECK(map->keyframe_count() == static_cast<std::size_t>(added));
  auto info = map->keyframe(1);
  REQUIRE(info.ok());
  CHECK(info->feature_count >= 900);
  CHECK(info->X_WB.translation().x() >= 0.25);
  CHECK_FALSE(map->keyframe(1000).ok());

  auto bad = map->AddFrame({testing::View(blank), std::nan(""), 0, Pose::Identity()});
  CHECK_FALSE(bad.ok());
}

TEST_CASE("map save and load round trip keeps keyframes, BoW and extra sections") {
  auto vocabulary = DefaultVocabulary();
  VisualMap map = MapOfWalk(vocabulary, "Path", 0.5, 3);
  REQUIRE(map.keyframe_count() >= 7);
  REQUIRE(map.SetSection("OBJM", {1, 2, 3, 4, 5}).ok());
  CHECK_FALSE(map.SetSection("KFRM", {}).ok());
  CHECK_FALSE(map.SetSection("SESS", {}).ok());
  CHECK_FALSE(map.SetSection("toolong", {}).ok());
  const std::string path = TempPath("roundtrip.vmap");
  REQUIRE(map.Save(path).ok());
  auto loaded = VisualMap::Load(path, vocabulary);
  REQUIRE(loaded.ok());
  REQUIRE(loaded->keyframe_count() == map.keyframe_count());
  CHECK(loaded->ToBytes() == map.ToBytes());
  for (std::uint32_t id = 0; id < map.keyframe_count(); ++id) {
    auto a = map.keyframe(id);
    auto b = loaded->keyframe(id);
    CHECK(b->camera_id == 3);
    CHECK(b->timestamp_s == a->timestamp_s);
    CHECK(b->X_WB.isApprox(a->X_WB));
    auto fa = map.keyframe_features(id);
    auto fb = loaded->keyframe_features(id);
    CHECK(fa->descriptors == fb->descriptors);
    auto bow_a = map.keyframe_bow(id);
    auto bow_b = loaded->keyframe_bow(id);
    REQUIRE(bow_a->size() == bow_b->size());
    CHECK(bow_a->size() == static_cast<std::size_t>(b->word_count));
  }
  auto section = loaded->Section("OBJM");
  REQUIRE(section.has_value());
  CHECK(*section == std::vector<std::uint8_t>{1, 2, 3, 4, 5});
  CHECK_FALSE(loaded->Section("NONE").has_value());
  std::remove(path.c_str());
}

TEST_CASE("incremental mapping: load, add keyframes, save, load again") {
  auto vocabulary = DefaultVocabulary();
  VisualMap first = MapOfWalk(vocabulary, "Path", 0.5, 0);
  const std::size_t first_count = first.keyframe_count();
  const std::string path = TempPath("incremental.vmap");
  REQUIRE(first.Save(path).ok());

  auto grown = VisualMap::Load(path, vocabulary);
  REQUIRE(grown.ok());
  const testing::PhotoWalk walk("Autumn");
  std::uint32_t last_id = 0;
  for (double x = 0; x <= 2.0; x += 0.5) {
    const cv::Mat view = walk.ViewAt(x);
    auto result = grown->AddFrame({testing::View(view), 500 + x, 1, PlanarPose(x, 10, 0)});
    REQUIRE(result.ok());
    REQUIRE(result->decision == FrameDecision::kKeyframeAdded);
    last_id = result->keyframe_id;
  }
  CHECK(last_id == first_count + 4);
  REQUIRE(grown->Save(path).ok());
  auto again = VisualMap::Load(path, vocabulary);
  REQUIRE(again.ok());
  CHECK(again->keyframe_count() == first_count + 5);
  CHECK(again->keyframe(0)->camera_id == 0);
  CHECK(again->keyframe(last_id)->camera_id == 1);
  std::remove(path.c_str());
}

TEST_CASE("sessions: each keyframe's session survives save and load") {
  auto vocabulary = DefaultVocabulary();
  VisualMap first = MapOfWalk(vocabulary, "Path", 0.5, 0);
  const std::uint32_t first_count = static_cast<std::uint32_t>(first.keyframe_count());
  CHECK(first.session_count() == 1);
  auto grown = VisualMap::FromBytes(first.ToBytes(), vocabulary);
  REQUIRE(grown.ok());
  CHECK(grown->BeginSession() == 1);
  CHECK(grown->session_count() == 2);
  const testing::PhotoWalk walk("Autumn");
  const cv::Mat view = walk.ViewAt(0.5);
  auto added = grown->AddFrame({testing::View(view), 900, 0, PlanarPose(0.5, 10, 0)});
  REQUIRE(added.ok());
  REQUIRE(added->decision == FrameDecision::kKeyframeAdded);
  auto again = VisualMap::FromBytes(grown->ToBytes(), vocabulary);
  REQUIRE(again.ok());
  CHECK(again->session_count() == 2);
  CHECK(again->keyframe(0)->session == 0);
  CHECK(again->keyframe(first_count - 1)->session == 0);
  CHECK(again->keyframe(first_count)->session == 1);

  SECTION("a new, empty map has no earlier session: BeginSession keeps session 0") {
    auto fresh = VisualMap::Create(vocabulary);
    REQUIRE(fresh.ok());
    CHECK(fresh->BeginSession() == 0);
    CHECK(fresh->session_count() == 1);
  }
  SECTION("a map from before sessions were recorded reads as one session") {
    const std::vector<std::uint8_t> bytes = first.ToBytes();
    auto sections = internal::ReadSections(bytes, VisualMap::kFormatVersion, "old");
    REQUIRE(sections.ok());
    std::vector<internal::SectionBytes> kept;
    for (const auto& section : *sections) {
      if (section.tag != "SESS")
        kept.push_back({section.tag, {section.data, section.data + section.size}});
    }
    REQUIRE(kept.size() + 1 == sections->size());
    auto old = VisualMap::FromBytes(internal::WriteSections(VisualMap::kFormatVersion, kept),
                                    vocabulary, "old.vmap");
    REQUIRE(old.ok());
    CHECK(old->session_count() == 1);
    CHECK(old->keyframe(first_count - 1)->session == 0);
    CHECK(old->BeginSession() == 1);
  }
  SECTION("a SESS section that disagrees with the keyframes is refused, naming it") {
    auto decode = [&](std::uint32_t count, std::vector<std::uint32_t> sessions) {
      const std::vector<std::uint8_t> bytes = internal::EncodeSessions(count, sessions);
      const internal::SectionView view{"SESS", bytes.data(), bytes.size()};
      std::uint32_t session_count = 0;
      std::vector<std::uint32_t> decoded;
      return internal::DecodeSessions(view, 3, "m.vmap", &session_count, &decoded);
    };
    CHECK(decode(2, {0, 1, 1}).ok());
    CHECK_THAT(decode(0, {0, 0, 0}).message(),
               Catch::Equals("m.vmap: section SESS: session count 0: must be >= 1"));
    CHECK_THAT(decode(2, {0, 1}).message(), Catch::Contains("2 keyframe sessions for 3 keyframes"));
    CHECK_THAT(decode(2, {0, 2, 1}).message(),
               Catch::Contains("keyframe 1 in session 2: must be in [0, 2)"));
    CHECK_THAT(decode(2, {1, 0, 1}).message(),
               Catch::Contains("keyframe 1 in session 0: must be in [1, 2)"));
    const std::vector<std::uint8_t> bytes = internal::EncodeSessions(2, {0, 1, 1});
    for (std::size_t size = 0; size < bytes.size(); ++size) {
      const internal::SectionView cut{"SESS", bytes.data(), size};
      std::uint32_t session_count = 0;
      std::vector<std::uint32_t> decoded;
      INFO("size " << size);
      CHECK_THAT(internal::DecodeSessions(cut, 3, "m.vmap", &session_count, &decoded).message(),
                 Catch::Contains("truncated"));
    }
  }
}

TEST_CASE("corrupted, truncated, wrong-version and other-vocabulary maps are errors") {
  auto vocabulary = DefaultVocabulary();
  VisualMap map = MapOfWalk(vocabulary, "Path", 1.0);
  const std::vector<std::uint8_t> good = map.ToBytes();
  REQUIRE(VisualMap::FromBytes(good, vocabulary, "good").ok());

  std::vector<std::uint8_t> flipped = good;
  flipped[good.size() / 2] ^= 0x01;
  auto corrupted = VisualMap::FromBytes(flipped, vocabulary, "a.vmap");
  REQUIRE_FALSE(corrupted.ok());
  CHECK(corrupted.message() == "a.vmap: section 'KFRM' checksum mismatch (corrupted file)");

  for (std::size_t size : {std::size_t{0}, std::size_t{15}, std::size_t{40}, good.size() / 3,
                           good.size() - 1}) {
    std::vector<std::uint8_t> truncated(good.begin(), good.begin() + size);
    auto result = VisualMap::FromBytes(truncated, vocabulary, "t.vmap");
    REQUIRE_FALSE(result.ok());
    INFO(result.message());
    CHECK(result.message().find("t.vmap: truncated") == 0);
  }

  std::vector<std::uint8_t> versioned = good;
  versioned[4] = 7;
  auto damaged_header = VisualMap::FromBytes(versioned, vocabulary, "h.vmap");
  REQUIRE_FALSE(damaged_header.ok());
  CHECK(damaged_header.message() == "h.vmap: header checksum mismatch (corrupted file)");
  // A consistent header of another version (as a future writer would make it).
  const std::uint32_t crc = internal::Crc32(versioned.data(), 12);
  std::memcpy(versioned.data() + 12, &crc, 4);
  auto wrong_version = VisualMap::FromBytes(versioned, vocabulary, "v.vmap");
  REQUIRE_FALSE(wrong_version.ok());
  CHECK(wrong_version.message() == "v.vmap: map format version 7: this build reads version 1");

  auto other = Vocabulary::Train({map.keyframe_features(0)->descriptors}, {10, 2, 5}, 1);
  REQUIRE(other.ok());
  auto mismatch = VisualMap::FromBytes(
      good, std::make_shared<const Vocabulary>(std::move(other).value()), "m.vmap");
  REQUIRE_FALSE(mismatch.ok());
  CHECK(mismatch.message().find("m.vmap: built with another vocabulary") == 0);

  auto missing = VisualMap::Load("/nonexistent/x.vmap", vocabulary);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.message().find("/nonexistent/x.vmap") == 0);
}

}  // namespace vireloc

namespace vireloc {
namespace {

// The offset of section `tag`'s payload in a map file's bytes (0 when absent).
std::size_t SectionPayload(const std::vector<std::uint8_t>& bytes, const char* tag) {
  std::size_t at = 16;
  while (at + 16 <= bytes.size()) {
    std::uint64_t length = 0;
    std::memcpy(&length, bytes.data() + at + 4, 8);
    if (std::memcmp(bytes.data() + at, tag, 4) == 0) return at + 16;
    at += 16 + length;
  }
  return 0;
}

}  // namespace

// Issue 20: a keypoint angle of -1000 deg (or NaN) in a map with valid checksums
// overflowed the matcher's orientation histogram; AddKeyframe could write one.
TEST_CASE("keypoint angles out of range are refused on load and on AddKeyframe") {
  auto vocabulary = DefaultVocabulary();
  VisualMap map = MapOfWalk(vocabulary, "Path", 1.0);
  const std::vector<std::uint8_t> good = map.ToBytes();
  const std::size_t payload = SectionPayload(good, "KFRM");
  REQUIRE(payload > 0);
  for (float angle : {-1000.0f, NAN, 361.0f}) {
    std::vector<std::uint8_t> bad = good;
    // count (4), then record 0: keypoints at 212, angle_deg 8 bytes into the first.
    std::memcpy(bad.data() + payload + 4 + 212 + 8, &angle, 4);
    std::uint64_t length = 0;
    std::memcpy(&length, bad.data() + payload - 12, 8);
    const std::uint32_t crc = internal::Crc32(bad.data() + payload, length);
    std::memcpy(bad.data() + payload - 4, &crc, 4);
    auto loaded = VisualMap::FromBytes(bad, vocabulary, "a.vmap");
    REQUIRE_FALSE(loaded.ok());
    CHECK_THAT(loaded.message(), Catch::Contains("keyframe 0: keypoint 0: angle_deg"));
  }
  auto features = map.keyframe_features(0);
  REQUIRE(features.ok());
  OrbFeatures broken = *features;
  broken.keypoints[3].angle_deg = -1000.0f;
  auto added = map.AddKeyframe(1.0, 0, Pose::Identity(), Pose::Identity(), broken);
  REQUIRE_FALSE(added.ok());
  CHECK(added.message().find("keyframe: keypoint 3: angle_deg") == 0);
}

}  // namespace vireloc
