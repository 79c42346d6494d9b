// The SDK's two entry points end to end on photographs: a Mapper fed SLAM-posed frames
// writes one map file; a Relocalizer loaded from it finds where a view was taken; a
// reopened Mapper grows the map; bad input is an error naming what is wrong.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "sdk/map/photo_walk.hpp"
#include "vireloc/mapper.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/units.hpp"

namespace vireloc {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Vocabulary> DefaultVocabulary() {
  auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(vocabulary.ok());
  return std::make_shared<const Vocabulary>(std::move(*vocabulary));
}

CameraImage Camera(const cv::Mat& gray) {
  CameraImage view;
  view.camera.camera_id = 3;
  view.camera.name = "front";
  view.camera.intrinsics = {gray.cols, gray.rows, 500, 500, gray.cols / 2.0, gray.rows / 2.0};
  view.image = testing::View(gray);
  // Looking forward along the base's x axis (camera z), x right (-y_B), y down (-z_B).
  view.camera.X_BC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return view;
}

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "mapper_relocalizer" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The walk as a camera looking at the photograph would see it: to the robot's left
// (+y_B), x along the walk, the photo a plane 500 / kPixelsPerMetre = 2.5 m away, so the
// views are the geometry of a real walk along a wall (the forward Camera() is not).
CameraImage WallCamera(const cv::Mat& gray) {
  CameraImage view = Camera(gray);
  view.camera.X_BC.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return view;
}

// Maps the walk past one photograph, frame every 0.3 m; returns the saved map's path.
std::string MapWalk(const testing::PhotoWalk& walk, const fs::path& dir, MapperSummary* summary,
                    CameraImage (*camera)(const cv::Mat&) = Camera) {
  MapperOptions options;
  options.map_objects = false;
  auto mapper = Mapper::Create(options, DefaultVocabulary());
  REQUIRE(mapper.ok());
  for (double x = 0; x <= walk.length_m(); x += 0.3) {
    const cv::Mat view = walk.ViewAt(x);
    MappingFrame frame;
    frame.timestamp_s = x;
    frame.X_WB = testing::PhotoWalk::PoseAt(x);
    frame.cameras.push_back(camera(view));
    REQUIRE(mapper->AddFrame(frame).ok());
  }
  const std::string path = (dir / "walk.vmap").string();
  REQUIRE(mapper->Save(path).ok());
  *summary = mapper->Summary();
  return path;
}

RelocalizerOptions PointsOnly() {
  RelocalizerOptions options;
  options.use_objects = false;
  return options;
}

// A LiDAR localizer that accepts the first seed it is given, as it is: the kind that
// accepts an alias, for the visual check to catch.
class AcceptsFirstSeed : public PrimaryLocalizer {
 public:
  Result<PrimaryLocalization> Localize(const std::vector<Pose>& guesses_X_WB,
                                       const LidarPoints&) const override {
    PrimaryLocalization out;
    out.guesses_tried = guesses_X_WB.empty() ? 0 : 1;
    if (guesses_X_WB.empty()) return out;
    out.found = true;
    out.X_WB = guesses_X_WB.front();
    out.guess_index = 0;
    return out;
  }
  std::string Name() const override { return "accepts_first_seed"; }
};

PoseGuess GuessAt(const Pose& X_WB) {
  PoseGuess guess;
  guess.X_WB = X_WB;
  return guess;
}

}  // namespace

TEST_CASE("a Relocalizer loaded from a Mapper's file finds where a view was taken",
          "[relocalizer][mapper]") {
  const testing::PhotoWalk walk("Path");
  const fs::path dir = Scratch("round_trip");
  MapperSummary summary;
  const std::string map_path = MapWalk(walk, dir, &summary);
  CHECK(summary.keyframes >= 3);
  CHECK(summary.keyframes == summary.keyframes_added);
  INFO("map points " << summary.triangulated_points);
  CHECK(summary.keyframes_added + summary.skipped_too_close + summary.skipped_too_few_features ==
        summary.camera_images);

  auto relocalizer = Relocalizer::Load(PointsOnly(), map_path, DefaultVocabulary());
  REQUIRE(relocalizer.ok());
  const double query_x_m = 0.5 * walk.length_m();
  const cv::Mat view = walk.ViewAt(query_x_m);
  RelocalizationQuery query;
  query.cameras.push_back(Camera(view));
  auto found = relocalizer->Relocalize(query);
  REQUIRE(found.ok());
  REQUIRE(found->status == RelocalizationStatus::kFound);
  const PoseGuess& top = found->guesses.front();
  CHECK(std::abs(top.X_WB.translation().x() - query_x_m) < 0.5);
  CHECK(top.source == GuessSource::kPoints);
  CHECK(top.camera_id == 3);
  CHECK(top.heading_known);  // a forward camera
  SECTION("an upward camera's guesses leave the heading open") {
    query.cameras[0].camera.X_BC = Pose::Identity();  // optical axis along the base's z: up
    auto upward = relocalizer->Relocalize(query);
    REQUIRE(upward.ok());
    REQUIRE_FALSE(upward->guesses.empty());
    CHECK_FALSE(upward->guesses.front().heading_known);
    CHECK(upward->guesses.front().covariance(5, 5) == Approx(kPi * kPi));
  }
  CHECK(top.covariance(0, 0) == Approx(4.0));  // the default 2 m point sigma
  CHECK(static_cast<int>(found->guesses.size()) <= relocalizer->options().top_k);
  CHECK_THAT(ToJson(*found), Catch::Contains("\"status\":\"found\""));
  // Every guess carries its credibility, the most credible place goes first (the top
  // guess lies within the window of the most credible guess), and what the model read is
  // there: the walk's keyframes lie around the top guess.
  const PoseGuess* most = &top;
  for (const PoseGuess& guess : found->guesses) {
    CHECK(guess.credibility > 0.0);
    CHECK(guess.credibility < 1.0);
    CHECK(guess.credibility ==
          Approx(Credibility(relocalizer->options().credibility.model, guess)));
    if (guess.credibility > most->credibility) most = &guess;
  }
  CHECK((most->X_WB.translation() - top.X_WB.translation()).norm() <= 5.0);
  CHECK(top.agreement.map_share > 0.0);
  CHECK_THAT(ToJson(*found), Catch::Contains("\"credibility\":"));
}

TEST_CASE("map points give a metric pose between the keyframes", "[relocalizer][mapper]") {
  const testing::PhotoWalk walk("Path");
  const fs::path dir = Scratch("metric");
  MapperSummary summary;
  const std::string map_path = MapWalk(walk, dir, &summary, WallCamera);
  INFO("map points " << summary.triangulated_points << " over " << summary.keyframes
                     << " keyframes");
  REQUIRE(summary.triangulated_points > 50 * summary.keyframes / 2);
  // Halfway between two keyframes (0.3 m apart): a keyframe pose is 0.15 m off.
  const double query_x_m = 0.3 * std::floor(0.5 * walk.length_m() / 0.3) + 0.15;
  RelocalizationQuery query;
  const cv::Mat view = walk.ViewAt(query_x_m);
  query.cameras.push_back(WallCamera(view));
  auto metric = Relocalizer::Load(PointsOnly(), map_path, DefaultVocabulary());
  REQUIRE(metric.ok());
  auto found = metric->Relocalize(query);
  REQUIRE(found.ok());
  REQUIRE_FALSE(found->guesses.empty());
  const PoseGuess& top = found->guesses.front();
  CHECK(top.metric);
  CHECK(top.inliers >= 15);
  CHECK(std::abs(top.X_WB.translation().x() - query_x_m) < 0.05);
  CHECK(std::abs(top.X_WB.translation().y()) < 0.05);
  CHECK(std::abs(YawOf(top.X_WB)) < DegToRad(1.0));
  CHECK(top.covariance(0, 0) < 0.5 * 0.5);  // its own, not the 2 m keyframe prior
  CHECK_THAT(ToJson(*found), Catch::Contains("\"metric\":true"));
  // Without: the recorded pose of the keyframe matched, 0.15 m away.
  RelocalizerOptions keyframe_poses = PointsOnly();
  keyframe_poses.metric_points.enabled = false;
  auto plain = Relocalizer::Load(keyframe_poses, map_path, DefaultVocabulary());
  REQUIRE(plain.ok());
  auto recorded = plain->Relocalize(query);
  REQUIRE(recorded.ok());
  REQUIRE_FALSE(recorded->guesses.empty());
  CHECK_FALSE(recorded->guesses.front().metric);
  CHECK(std::abs(recorded->guesses.front().X_WB.translation().x() - query_x_m) > 0.1);
}

TEST_CASE("the visual check confirms the pose a view was taken at and refuses a shifted one",
          "[relocalizer][mapper]") {
  const testing::PhotoWalk walk("Path");
  const fs::path dir = Scratch("visual_check");
  MapperSummary summary;
  const std::string map_path = MapWalk(walk, dir, &summary, WallCamera);
  auto relocalizer = Relocalizer::Load(PointsOnly(), map_path, DefaultVocabulary());
  REQUIRE(relocalizer.ok());
  const double query_x_m = 0.5 * walk.length_m() + 0.1;
  const cv::Mat view = walk.ViewAt(query_x_m);
  RelocalizationQuery query;
  query.cameras.push_back(WallCamera(view));
  const Pose right = testing::PhotoWalk::PoseAt(query_x_m);
  // 1 m along the wall: 200 px at the photo's 2.5 m, the map shows other texture there.
  const Pose shifted = testing::PhotoWalk::PoseAt(query_x_m + 1.0);

  auto at_right = relocalizer->CheckPose(query, right);
  REQUIRE(at_right.ok());
  REQUIRE(at_right->cameras.size() == 1);
  const CameraCheck& seen = at_right->cameras.front();
  INFO("right pose: " << seen.matched_points << " of " << seen.predicted_points);
  CHECK(at_right->verdict == PoseCheckVerdict::kConsistent);
  CHECK(seen.camera_id == 3);
  CHECK(seen.predicted_points >= relocalizer->options().visual_check.min_predicted_points);
  CHECK(seen.matched_points >= seen.predicted_points / 2);

  auto at_shifted = relocalizer->CheckPose(query, shifted);
  REQUIRE(at_shifted.ok());
  INFO("shifted pose: " << at_shifted->cameras.front().matched_points << " of "
                        << at_shifted->cameras.front().predicted_points);
  CHECK(at_shifted->verdict == PoseCheckVerdict::kInconsistent);

  // Nowhere near a keyframe: nothing to tell, the localizer's call.
  auto far_away = relocalizer->CheckPose(query, testing::PhotoWalk::PoseAt(-50.0));
  REQUIRE(far_away.ok());
  CHECK(far_away->verdict == PoseCheckVerdict::kUnknown);
  CHECK(far_away->cameras.front().predicted_points == 0);

  SECTION("TryGuesses refuses the alias and goes on to the next guess") {
    Relocalization found;
    found.status = RelocalizationStatus::kFound;
    found.guesses = {GuessAt(shifted), GuessAt(right)};
    const AcceptsFirstSeed localizer;
    auto checked = relocalizer->TryGuesses(found, localizer, LidarPoints{}, &query);
    REQUIRE(checked.ok());
    CHECK(checked->guess_index == 1);
    CHECK(checked->localization.found);
    CHECK(checked->localization.guesses_tried == 2);
    REQUIRE(checked->check);
    CHECK(checked->check->verdict == PoseCheckVerdict::kConsistent);
    REQUIRE(checked->refused.size() == 1);
    CHECK(checked->refused.front().localization.guess_index == 0);
    CHECK(checked->refused.front().check.verdict == PoseCheckVerdict::kInconsistent);
    // Without the images the localizer's first accept stands.
    auto unchecked = relocalizer->TryGuesses(found, localizer, LidarPoints{});
    REQUIRE(unchecked.ok());
    CHECK(unchecked->guess_index == 0);
    CHECK(unchecked->refused.empty());
    CHECK_FALSE(unchecked->check);
    // Only the alias: refused, nothing left, not found.
    found.guesses = {GuessAt(shifted)};
    auto alone = relocalizer->TryGuesses(found, localizer, LidarPoints{}, &query);
    REQUIRE(alone.ok());
    CHECK_FALSE(alone->localization.found);
    CHECK(alone->guess_index == -1);
    CHECK(alone->refused.size() == 1);
  }
  SECTION("strict: a pose nothing can confirm is refused too") {
    RelocalizerOptions strict = PointsOnly();
    strict.visual_check.refuse_unverified = true;
    auto strict_relocalizer = Relocalizer::Load(strict, map_path, DefaultVocabulary());
    REQUIRE(strict_relocalizer.ok());
    Relocalization found;
    found.guesses = {GuessAt(testing::PhotoWalk::PoseAt(-50.0)), GuessAt(right)};
    auto checked = strict_relocalizer->TryGuesses(found, AcceptsFirstSeed(), LidarPoints{}, &query);
    REQUIRE(checked.ok());
    CHECK(checked->guess_index == 1);
    REQUIRE(checked->refused.size() == 1);
    CHECK(checked->refused.front().check.verdict == PoseCheckVerdict::kUnknown);
  }
  SECTION("several views: fused guesses, and the check looks through all of them") {
    // 0.6 m back along the wall a moment ago (odometry): the base then, from now.
    const cv::Mat earlier_view = walk.ViewAt(query_x_m - 0.6);
    const Pose X_BnowBthen = testing::PhotoWalk::PoseAt(-0.6);
    const std::vector<PastView> past = {
        {RelocalizationQuery{0.0, {WallCamera(earlier_view)}}, X_BnowBthen}};
    auto fused = relocalizer->Relocalize(query, past);
    REQUIRE(fused.ok());
    REQUIRE_FALSE(fused->guesses.empty());
    const PoseGuess& top = fused->guesses.front();
    CHECK(top.views == 2);
    CHECK(std::abs(top.X_WB.translation().x() - query_x_m) < 0.3);
    CHECK_THAT(fused->reason, Catch::Contains("2 views"));
    auto both = relocalizer->CheckPose(query, right, past);
    REQUIRE(both.ok());
    CHECK(both->cameras.size() == 2);
    CHECK(both->verdict == PoseCheckVerdict::kConsistent);
    CHECK(relocalizer->CheckPose(query, shifted, past)->verdict == PoseCheckVerdict::kInconsistent);
    // The past view alone, checked where the odometry puts it, agrees as well.
    CHECK(relocalizer->CheckPose(past[0].query, right * X_BnowBthen)->verdict ==
          PoseCheckVerdict::kConsistent);
    std::vector<PastView> lost_odometry = past;
    lost_odometry[0].X_BnowBthen.translation().x() = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(relocalizer->Relocalize(query, lost_odometry).message(),
               Catch::Contains("X_BnowBthen"));
  }
  SECTION("bad input is an error") {
    Pose lost = right;
    lost.translation().x() = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(relocalizer->CheckPose(query, lost).message(), Catch::Contains("not finite"));
    CHECK_THAT(relocalizer->CheckPose({}, right).message(), Catch::Contains("no camera"));
  }
}

TEST_CASE("a reopened Mapper grows the map it was saved as", "[relocalizer][mapper]") {
  const testing::PhotoWalk walk("Path");
  const fs::path dir = Scratch("grow");
  MapperSummary first;
  const std::string map_path = MapWalk(walk, dir, &first);
  MapperOptions options;
  options.map_objects = false;
  auto grown = Mapper::Open(map_path, options, DefaultVocabulary());
  REQUIRE(grown.ok());
  CHECK(grown->Summary().keyframes == first.keyframes);
  // The same walk seen from 2 m to the side: a new place for the keyframe policy.
  const cv::Mat view = walk.ViewAt(0.25 * walk.length_m());
  MappingFrame frame;
  frame.X_WB = testing::PhotoWalk::PoseAt(0.25 * walk.length_m(), 2.0);
  frame.cameras.push_back(Camera(view));
  auto added = grown->AddFrame(frame);
  REQUIRE(added.ok());
  REQUIRE(added->points.size() == 1);
  CHECK(added->points[0].decision == FrameDecision::kKeyframeAdded);
  CHECK(added->points[0].keyframe_id ==
        static_cast<std::uint32_t>(first.keyframes));  // ids continue
  REQUIRE(grown->Save(map_path).ok());
  auto reloaded = Relocalizer::Load(PointsOnly(), map_path, DefaultVocabulary());
  REQUIRE(reloaded.ok());
  CHECK(static_cast<int>(reloaded->visual_map().keyframe_count()) == first.keyframes + 1);
}

// A corridor of photographs one after another along x, 3 m of each every 4 m (the
// same poses whatever the photographs): long enough that a share of its keyframes is
// a fine measure.
struct PhotoCorridor {
  static constexpr double kWallM = 3.0;  // every wallpaper's walk is longer
  std::vector<testing::PhotoWalk> walls;
  std::vector<double> start_m;
  explicit PhotoCorridor(const std::vector<std::string>& photos) {
    for (const std::string& photo : photos) {
      walls.emplace_back(photo);
      REQUIRE(walls.back().length_m() >= kWallM);
      start_m.push_back(4.0 * static_cast<double>(start_m.size()));
    }
  }
};

// Drives the corridor frame every 0.3 m from shift_m on each wall; returns the summary.
// `mirrored`: the photographs flipped left to right, as new to ORB as other ones.
MapperSummary DriveCorridor(Mapper& mapper, const PhotoCorridor& corridor, double shift_m,
                            const testing::ViewChange& change = {}, bool mirrored = false) {
  for (std::size_t w = 0; w < corridor.walls.size(); ++w) {
    const testing::PhotoWalk& wall = corridor.walls[w];
    for (double x = shift_m; x <= PhotoCorridor::kWallM; x += 0.3) {
      MappingFrame frame;
      frame.timestamp_s = corridor.start_m[w] + x;
      frame.X_WB = testing::PhotoWalk::PoseAt(corridor.start_m[w] + x);
      cv::Mat view = wall.ViewAt(x, change);
      if (mirrored) cv::flip(view, view, 1);
      frame.cameras.push_back(Camera(view));
      REQUIRE(mapper.AddFrame(frame).ok());
    }
  }
  return mapper.Summary();
}

TEST_CASE("a later session adds keyframes only where the place looks different",
          "[relocalizer][mapper][sessions]") {
  // Textured photographs: on plain ones most features are the sensor's noise, which
  // no second pass repeats (the last section is about them).
  const PhotoCorridor corridor({"Path", "Autumn", "FallenLeaf", "Canopee"});
  const fs::path dir = Scratch("sessions");
  MapperOptions options;
  options.map_objects = false;
  const std::string map_path = (dir / "corridor.vmap").string();
  MapperSummary first;
  {
    auto mapper = Mapper::Create(options, DefaultVocabulary());
    REQUIRE(mapper.ok());
    testing::ViewChange sensor_noise;  // both passes: the camera's own noise
    sensor_noise.noise_sigma = 3;
    first = DriveCorridor(*mapper, corridor, 0.0, sensor_noise);
    REQUIRE(mapper->Save(map_path).ok());
  }
  REQUIRE(first.keyframes >= 40);
  CHECK(first.session == 0);
  CHECK(first.sessions == 1);

  SECTION("an unchanged place revisited adds under 5 % keyframes") {
    auto revisit = Mapper::Open(map_path, options, DefaultVocabulary());
    REQUIRE(revisit.ok());
    // Frames between the first session's, re-lit, other noise: a second pass.
    testing::ViewChange second_pass;
    second_pass.brightness = 12;
    second_pass.noise_sigma = 3;
    second_pass.seed = 2;
    const MapperSummary summary = DriveCorridor(*revisit, corridor, 0.12, second_pass);
    INFO("added " << summary.keyframes_added << " of " << first.keyframes << ", known "
                  << summary.skipped_known_view << ", close " << summary.skipped_too_close
                  << ", few features " << summary.skipped_too_few_features);
    CHECK(summary.session == 1);
    CHECK(summary.sessions == 2);
    CHECK(summary.keyframes_added < 0.05 * first.keyframes);
    CHECK(summary.skipped_known_view > 0.8 * first.keyframes);
  }
  SECTION("a changed place gets keyframes of the new session beside the old") {
    auto changed = Mapper::Open(map_path, options, DefaultVocabulary());
    REQUIRE(changed.ok());
    // Other photographs at the same poses: the walls were repainted.
    const PhotoCorridor repainted({"Kite", "Flow", "Shell", "Volna"});  // as below
    const MapperSummary summary = DriveCorridor(*changed, repainted, 0.12);
    INFO("added " << summary.keyframes_added << ", known " << summary.skipped_known_view);
    CHECK(summary.keyframes_added > 0.8 * (summary.frames - summary.skipped_too_few_features));
    CHECK(summary.skipped_known_view < 0.1 * summary.frames);
    REQUIRE(changed->Save(map_path).ok());
    auto reloaded = VisualMap::Load(map_path, DefaultVocabulary());
    REQUIRE(reloaded.ok());
    CHECK(reloaded->session_count() == 2);
    REQUIRE(static_cast<int>(reloaded->keyframe_count()) == summary.keyframes);
    for (std::uint32_t id = 0; id < reloaded->keyframe_count(); ++id) {
      INFO("keyframe " << id);
      CHECK(reloaded->keyframe(id)->session == (id < std::uint32_t(first.keyframes) ? 0u : 1u));
    }
    // A third session counts on.
    auto third = Mapper::Open(map_path, options, DefaultVocabulary());
    REQUIRE(third.ok());
    CHECK(third->Summary().session == 2);
    CHECK(third->Summary().sessions == 3);
  }
  SECTION("with the revisit policy off, every frame the keyframe policy keeps is added") {
    options.points.revisit.enabled = false;
    auto unchecked = Mapper::Open(map_path, options, DefaultVocabulary());
    REQUIRE(unchecked.ok());
    const MapperSummary summary = DriveCorridor(*unchecked, corridor, 0.12);
    CHECK(summary.skipped_known_view == 0);
    CHECK(summary.keyframes_added > 0.8 * first.keyframes);
  }
  SECTION("a place that never matches stops growing after max_sessions_per_place looks") {
    // Every session sees other textured walls at the same poses: nothing ever matches.
    const PhotoCorridor other({"Kite", "Flow", "Shell", "Volna"});
    const std::vector<std::pair<const PhotoCorridor*, bool>> repaintings = {
        {&other, false}, {&corridor, true}, {&other, true}};
    std::vector<int> added;
    for (const auto& [walls, mirrored] : repaintings) {
      auto session = Mapper::Open(map_path, options, DefaultVocabulary());
      REQUIRE(session.ok());
      added.push_back(DriveCorridor(*session, *walls, 0.12, {}, mirrored).keyframes_added);
      REQUIRE(session->Save(map_path).ok());
    }
    INFO("keyframes added per session: " << added[0] << ", " << added[1] << ", " << added[2]);
    CHECK(added[0] > 0.5 * first.keyframes);
    CHECK(added[1] > 0.5 * first.keyframes);
    // Sessions 0-2 hold every place now (the default max_sessions_per_place is 3).
    CHECK(added[2] < 0.05 * first.keyframes);
  }
  SECTION("a bad revisit policy is refused with its name") {
    options.points.revisit.min_match_share = 0;
    auto refused = Mapper::Open(map_path, options, DefaultVocabulary());
    REQUIRE_FALSE(refused.ok());
    CHECK_THAT(refused.message(), Catch::Contains("revisit.min_match_share"));
  }
}

TEST_CASE("the entry points reject bad input with the field or camera named",
          "[relocalizer][mapper]") {
  MapperOptions bad_mapper;
  bad_mapper.points.policy.min_features = 0;
  auto invalid = Mapper::Create(bad_mapper, DefaultVocabulary());
  REQUIRE_FALSE(invalid.ok());
  CHECK_THAT(invalid.message(), Catch::Contains("mapper.points.policy.min_features = 0"));

  RelocalizerOptions bad_relocalizer;
  bad_relocalizer.top_k = 0;
  CHECK_THAT(Validate(bad_relocalizer).message(), Catch::Contains("relocalizer.top_k = 0"));
  bad_relocalizer = {};
  bad_relocalizer.window.angle_deg = 0;
  CHECK_THAT(Validate(bad_relocalizer).message(), Catch::Contains("window.angle_deg"));
  bad_relocalizer = {};
  bad_relocalizer.metric_points.min_inliers = 4;
  CHECK_THAT(Validate(bad_relocalizer).message(),
             Catch::Contains("relocalizer.metric_points.min_inliers = 4"));
  bad_relocalizer = {};
  bad_relocalizer.visual_check.min_matched_fraction = 0;
  CHECK_THAT(Validate(bad_relocalizer).message(),
             Catch::Contains("relocalizer.visual_check.min_matched_fraction = 0"));
  bad_relocalizer = {};
  bad_relocalizer.visual_check.max_hamming_distance = 300;
  CHECK_THAT(Validate(bad_relocalizer).message(),
             Catch::Contains("visual_check.max_hamming_distance"));
  bad_relocalizer = {};
  bad_relocalizer.metric_points.max_tilt_deg = 0;
  CHECK_THAT(Validate(bad_relocalizer).message(), Catch::Contains("metric_points.max_tilt_deg"));
  MapperOptions bad_triangulation;
  bad_triangulation.triangulation.partners = 0;
  CHECK_THAT(Validate(bad_triangulation).message(),
             Catch::Contains("mapper.triangulation.partners = 0"));
  bad_triangulation = {};
  bad_triangulation.triangulation.max_baseline_m = bad_triangulation.triangulation.min_baseline_m;
  CHECK_THAT(Validate(bad_triangulation).message(),
             Catch::Contains("mapper.triangulation.max_baseline_m"));

  auto mapper = Mapper::Create({}, DefaultVocabulary());
  REQUIRE(mapper.ok());
  MappingFrame empty;
  CHECK_THAT(mapper->AddFrame(empty).message(), Catch::Contains("no camera"));
  const testing::PhotoWalk walk("Path");
  const cv::Mat view = walk.ViewAt(0.0);
  MappingFrame lost;
  lost.cameras.push_back(Camera(view));
  lost.X_WB.translation().x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(mapper->AddFrame(lost).message(), Catch::Contains("X_WB"));
  MappingFrame good;
  good.cameras.push_back(Camera(view));
  REQUIRE(mapper->AddFrame(good).ok());
  // The wall prior shapes tracks from their first fit: too late now.
  CHECK_FALSE(mapper->SetWallGrid(GridMap()).ok());

  const fs::path dir = Scratch("bad_input");
  MapperSummary summary;
  const std::string map_path = MapWalk(walk, dir, &summary);
  auto relocalizer = Relocalizer::Load(PointsOnly(), map_path, DefaultVocabulary());
  REQUIRE(relocalizer.ok());
  CHECK_THAT(relocalizer->Relocalize({}).message(), Catch::Contains("no camera"));
  RelocalizationQuery mismatched;
  mismatched.cameras.push_back(Camera(view));
  mismatched.cameras[0].camera.intrinsics.width_px += 10;
  CHECK_THAT(relocalizer->Relocalize(mismatched).message(),
             Catch::Contains("front") && Catch::Contains("intrinsics"));
  CHECK_THAT(Relocalizer::Load(PointsOnly(), (dir / "missing.vmap").string(), DefaultVocabulary())
                 .message(),
             Catch::Contains("missing.vmap"));

  // A map-point section cut short (its section checksum intact, as if written so) is an
  // error naming the section for the Relocalizer and for a Mapper growing the map.
  auto loaded = VisualMap::Load(map_path, DefaultVocabulary());
  REQUIRE(loaded.ok());
  const auto points = loaded->Section("LMKS");
  REQUIRE(points);
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, points->size() / 2, points->size() - 1}) {
    INFO("cut to " << cut << " of " << points->size() << " bytes");
    auto reloaded = VisualMap::Load(map_path, DefaultVocabulary());
    REQUIRE(reloaded.ok());
    auto damaged = std::make_shared<VisualMap>(std::move(*reloaded));
    REQUIRE(damaged->SetSection("LMKS", {points->begin(), points->begin() + cut}).ok());
    CHECK_THAT(Relocalizer::Create(PointsOnly(), damaged).message(), Catch::Contains("LMKS"));
    const std::string damaged_path = (dir / "damaged.vmap").string();
    REQUIRE(damaged->Save(damaged_path).ok());
    CHECK_THAT(Mapper::Open(damaged_path, {}, DefaultVocabulary()).message(),
               Catch::Contains("LMKS"));
  }
}

}  // namespace vireloc
