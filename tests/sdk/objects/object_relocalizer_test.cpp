// P3P and the object relocalizer on a synthetic map of 10 objects with 4 labels.
#include <catch2/catch.hpp>

#include "objects/p3p.hpp"
#include "synthetic_objects.hpp"
#include "vireloc/object_relocalizer.hpp"

namespace vireloc {
namespace {

// The boxes a perfect detector would report (clipped to the image), optionally noisy.
std::vector<Detection> Detect(const ObjectMap& map, const CameraInfo& camera, const Pose& X_WB,
                              double noise_px, std::mt19937_64& rng) {
  std::vector<Detection> out;
  const CameraIntrinsics& k = camera.intrinsics;
  for (const MapObject& o : map.objects()) {
    const auto p = ProjectEllipsoid(o.ellipsoid, k, X_WB * camera.X_BC);
    if (!p.ok()) continue;
    BoxPx box = noise_px > 0 ? test::Jitter(p->box, noise_px, rng) : p->box;
    box = ClipToImage(box, k.width_px, k.height_px);
    if (box.width_px() < 8 || box.height_px() < 8) continue;
    out.push_back(Detection{o.label, box, 0.9, camera.camera_id, 1.0});
  }
  return out;
}

const Pose kQueries[] = {PlanarPose(0.0, 0.0, 0.0), PlanarPose(1.0, 0.5, 0.15),
                         PlanarPose(2.0, -0.5, -0.1), PlanarPose(0.5, 1.0, -0.25)};

TEST_CASE("P3P on exact correspondences returns the true pose among its solutions") {
  const CameraIntrinsics k = test::TestIntrinsics();
  const Pose X_WC = test::LookAt({0.0, 0.0, 1.2}, {5.0, 0.5, 0.8});
  const std::array<Eigen::Vector3d, 3> points = {Eigen::Vector3d(5.0, -1.0, 0.5),
                                                 Eigen::Vector3d(6.0, 1.5, 1.1),
                                                 Eigen::Vector3d(4.0, 0.8, 0.3)};
  std::array<Eigen::Vector2d, 3> pixels;
  for (int i = 0; i < 3; ++i) pixels[i] = test::PixelOf(k, X_WC, points[i]);
  const std::vector<Pose> solutions = internal::SolveP3P(points, pixels, k);
  REQUIRE(!solutions.empty());
  CHECK(solutions.size() <= 4);
  double best_m = 1e9;
  for (const Pose& s : solutions) {
    best_m = std::min(best_m, (s.translation() - X_WC.translation()).norm() +
                                  AngleBetween(s, X_WC));
  }
  CHECK(best_m < 1e-6);
}

TEST_CASE("relocalizer recovers the pose within 2 cm from noise-free detections") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  auto relocalizer = ObjectRelocalizer::Create(map);
  REQUIRE(relocalizer.ok());
  std::mt19937_64 rng(1);
  for (const Pose& X_WB : kQueries) {
    const auto detections = Detect(map, camera, X_WB, 0.0, rng);
    REQUIRE(detections.size() >= 4);
    const auto result = (*relocalizer)->Relocalize(camera, detections);
    REQUIRE(result.ok());
    REQUIRE(!result->hypotheses.empty());
    const ObjectPoseHypothesis& best = result->hypotheses.front();
    INFO("query " << X_WB.translation().transpose() << ": best " << best.X_WB.translation().transpose()
                  << " score " << best.score << " of " << result->hypotheses.size());
    CHECK((best.X_WB.translation() - X_WB.translation()).norm() < 0.02);
    CHECK(AngleBetween(best.X_WB, X_WB) < 0.01);
    CHECK(best.score < 0.02);
    CHECK(best.inlier_count == static_cast<int>(detections.size()));
    // Ranked best first; matches name real detections and map objects.
    for (std::size_t i = 1; i < result->hypotheses.size(); ++i) {
      CHECK(result->hypotheses[i - 1].score <= result->hypotheses[i].score);
    }
    for (const ObjectMatch& match : best.matches) {
      REQUIRE(map.Find(match.object_id) != nullptr);
      CHECK(map.Find(match.object_id)->label == detections[match.detection_index].label);
    }
  }
}

TEST_CASE("relocalizer stays within 0.3 m with 2 px box noise") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  auto relocalizer = ObjectRelocalizer::Create(map);
  REQUIRE(relocalizer.ok());
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    for (const Pose& X_WB : kQueries) {
      const auto detections = Detect(map, camera, X_WB, 2.0, rng);
      const auto result = (*relocalizer)->Relocalize(camera, detections);
      REQUIRE(result.ok());
      REQUIRE(!result->hypotheses.empty());
      const Pose& guess = result->hypotheses.front().X_WB;
      INFO("query " << X_WB.translation().transpose() << " guess " << guess.translation().transpose());
      CHECK((guess.translation() - X_WB.translation()).norm() < 0.3);
    }
  }
}

TEST_CASE("CountUsable counts what Relocalize uses: confident boxes of labels the map holds") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  auto relocalizer = ObjectRelocalizer::Create(map);
  REQUIRE(relocalizer.ok());
  std::mt19937_64 rng(1);
  std::vector<Detection> detections = Detect(map, camera, kQueries[1], 0.0, rng);
  REQUIRE(detections.size() >= 5);
  const int all = static_cast<int>(detections.size());
  CHECK((*relocalizer)->CountUsable(detections) == all);
  const auto found = (*relocalizer)->Relocalize(camera, detections);
  REQUIRE(found.ok());
  CHECK(found->usable_detections == all);
  // Three that the pipeline must pass over: a label the map lacks, a doubtful one, a
  // box with no area.
  Detection unknown = detections[0], doubtful = detections[1], empty = detections[2];
  unknown.label = "unicorn";
  doubtful.confidence = 0.01;
  empty.box.x_max_px = empty.box.x_min_px;
  detections.insert(detections.end(), {unknown, doubtful, empty});
  CHECK((*relocalizer)->CountUsable(detections) == all);
  const auto again = (*relocalizer)->Relocalize(camera, detections);
  REQUIRE(again.ok());
  CHECK(again->usable_detections == all);
  CHECK((*relocalizer)->CountUsable({}) == 0);
}

TEST_CASE("degenerate relocalization input returns a status") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  auto relocalizer = ObjectRelocalizer::Create(map);
  REQUIRE(relocalizer.ok());
  std::mt19937_64 rng(1);
  const auto all = Detect(map, camera, kQueries[0], 0.0, rng);
  REQUIRE(all.size() >= 4);

  SECTION("two detections") {
    const std::vector<Detection> two(all.begin(), all.begin() + 2);
    const auto r = (*relocalizer)->Relocalize(camera, two);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.message(), Catch::Contains("P3P needs 3"));
  }
  SECTION("all one label with only two such objects in the map") {
    std::vector<Detection> same = all;
    for (auto& d : same) d.label = "table";
    const auto r = (*relocalizer)->Relocalize(camera, same);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.message(), Catch::Contains("2 distinct map objects"));
  }
  SECTION("labels the map does not know") {
    std::vector<Detection> unknown = all;
    for (auto& d : unknown) d.label = "unicorn";
    const auto r = (*relocalizer)->Relocalize(camera, unknown);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.message(), Catch::Contains("0 of"));
  }
  SECTION("invalid intrinsics") {
    CameraInfo bad = camera;
    bad.intrinsics.fx_px = 0;
    CHECK_FALSE((*relocalizer)->Relocalize(bad, all).ok());
  }
  SECTION("inconsistent boxes give no hypothesis, with a note, not a crash") {
    std::vector<Detection> scrambled = all;
    for (std::size_t i = 0; i < scrambled.size(); ++i) {
      scrambled[i].box = BoxPx{10.0 + 150 * (i % 4), 400.0 - 100 * (i % 3), 30.0 + 150 * (i % 4),
                               420.0 - 100 * (i % 3)};
    }
    const auto r = (*relocalizer)->Relocalize(camera, scrambled);
    REQUIRE(r.ok());
    for (const auto& h : r->hypotheses) CHECK(h.score > 0.5);
    if (r->hypotheses.empty()) CHECK_FALSE(r->note.empty());
  }
  SECTION("every matched object of every hypothesis lies in front of the camera") {
    const auto r = (*relocalizer)->Relocalize(camera, all);
    REQUIRE(r.ok());
    for (const auto& h : r->hypotheses) {
      for (const auto& match : h.matches) {
        CHECK((h.X_WC.inverse() * map.Find(match.object_id)->ellipsoid.center_W).z() > 0);
      }
    }
  }
}

double TiltOf(const Pose& X_WB) { return std::acos(std::clamp(X_WB.linear()(2, 2), -1.0, 1.0)); }

std::unique_ptr<ObjectRelocalizer> PlanarRelocalizer(const ObjectMap& map) {
  ObjectRelocalizerOptions planar;
  planar.planar_base = true;
  auto relocalizer = ObjectRelocalizer::Create(map, planar);
  REQUIRE(relocalizer.ok());
  return std::move(*relocalizer);
}

TEST_CASE("a planar base keeps guesses upright on the floor and refines x, y, yaw") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  const auto relocalizer = PlanarRelocalizer(map);
  std::mt19937_64 rng(7);
  for (const Pose& X_WB : kQueries) {
    const auto result = relocalizer->Relocalize(camera, Detect(map, camera, X_WB, 2.0, rng));
    REQUIRE(result.ok());
    REQUIRE(!result->hypotheses.empty());
    for (const ObjectPoseHypothesis& h : result->hypotheses) {
      CHECK(std::abs(h.X_WB.translation().z()) < 1e-9);
      CHECK(TiltOf(h.X_WB) < 1e-6);  // acos resolves no finer near 1
      CHECK((h.X_WC.matrix() - (h.X_WB * camera.X_BC).matrix()).norm() < 1e-9);
    }
    const Pose& guess = result->hypotheses.front().X_WB;
    INFO("query " << X_WB.translation().transpose() << " guess "
                  << guess.translation().transpose());
    CHECK((guess.translation() - X_WB.translation()).norm() < 0.15);
    CHECK(std::abs(YawOf(guess) - YawOf(X_WB)) < 0.02);
    CHECK(result->hypotheses.front().refined);
  }
}

TEST_CASE("a planar base drops poses off the floor: a camera lifted 1 m is not found") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  Pose lifted = kQueries[0];
  lifted.translation().z() = 1.0;  // e.g. the robot carried up a step: not a floor pose
  std::mt19937_64 rng(1);
  const auto detections = Detect(map, camera, lifted, 0.0, rng);
  REQUIRE(detections.size() >= 4);
  auto free_pose = ObjectRelocalizer::Create(map);
  REQUIRE(free_pose.ok());
  const auto found = (*free_pose)->Relocalize(camera, detections);
  REQUIRE(found.ok());
  REQUIRE(!found->hypotheses.empty());
  CHECK((found->hypotheses.front().X_WB.translation() - lifted.translation()).norm() < 0.02);

  const auto dropped = PlanarRelocalizer(map)->Relocalize(camera, detections);
  REQUIRE(dropped.ok());
  for (const ObjectPoseHypothesis& h : dropped->hypotheses) {
    CHECK(h.inlier_count < static_cast<int>(detections.size()));  // no pose explains them all
  }
}

TEST_CASE("a planar base finds the pose from two detections, where P3P needs three") {
  const ObjectMap map = test::TenObjectMap();
  const CameraInfo camera = test::RobotCamera();
  const auto relocalizer = PlanarRelocalizer(map);
  std::mt19937_64 rng(1);
  int found = 0;
  for (const Pose& X_WB : kQueries) {
    const auto all = Detect(map, camera, X_WB, 0.0, rng);
    REQUIRE(all.size() >= 3);
    // The first two detections of distinct labels.
    std::vector<Detection> two;
    for (const Detection& d : all) {
      if (two.empty() || (two.size() == 1 && d.label != two[0].label)) two.push_back(d);
    }
    REQUIRE(two.size() == 2);
    const auto result = relocalizer->Relocalize(camera, two);
    REQUIRE(result.ok());
    CHECK(result->pairs_tried > 0);
    CHECK(result->triples_tried == 0);
    double best_m = 1e9;
    for (const auto& h : result->hypotheses)
      best_m = std::min(best_m, (h.X_WB.translation() - X_WB.translation()).norm());
    INFO("query " << X_WB.translation().transpose() << ": " << result->hypotheses.size()
                  << " hypotheses, nearest " << best_m << " m");
    // Two boxes may fit elsewhere too (another pair of like objects): the true pose is
    // among the hypotheses, refined onto the boxes.
    CHECK(best_m < 0.05);
    found += (result->hypotheses.front().X_WB.translation() - X_WB.translation()).norm() < 0.05;
  }
  CHECK(found >= 2);
  auto p3p = ObjectRelocalizer::Create(map);
  REQUIRE(p3p.ok());
  const auto all = Detect(map, camera, kQueries[0], 0.0, rng);
  CHECK_THAT((*p3p)->Relocalize(camera, {all[0], all[1]}).message(),
             Catch::Contains("P3P needs 3"));
  CHECK_THAT(relocalizer->Relocalize(camera, {all[0]}).message(),
             Catch::Contains("a planar base needs 2"));
}

TEST_CASE("invalid relocalizer options are rejected with the field name") {
  ObjectRelocalizerOptions o;
  o.inlier_iou = 1.5;
  const auto r = ObjectRelocalizer::Create(ObjectMap{}, o);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("inlier_iou = 1.5"));
  ObjectRelocalizerOptions tilt;
  tilt.max_base_tilt_deg = 120;
  CHECK_THAT(ObjectRelocalizer::Create(ObjectMap{}, tilt).message(),
             Catch::Contains("max_base_tilt_deg = 120"));
}

}  // namespace
}  // namespace vireloc
