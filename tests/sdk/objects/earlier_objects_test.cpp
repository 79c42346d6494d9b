// The objects of an earlier session kept current by a later one (Mapper::Open): seen,
// missed, behind a wall, moved, removed and new objects, on synthetic projected boxes.
#include "mapping/earlier_objects.hpp"

#include <catch2/catch.hpp>
#include <map>

#include "synthetic_objects.hpp"

namespace vireloc {
namespace {

using Outcome = EarlierObjectUpdate::Outcome;

// The room of TenObjectMap as it stands in the later session: `moved` by id, `gone`
// removed.
std::vector<MapObject> SceneNow(const std::map<int, Eigen::Vector3d>& moved,
                                const std::vector<int>& gone) {
  std::vector<MapObject> scene;
  const ObjectMap room = test::TenObjectMap();  // alive through the loop
  for (MapObject object : room.objects()) {
    if (std::find(gone.begin(), gone.end(), object.id) != gone.end()) continue;
    if (auto it = moved.find(object.id); it != moved.end()) object.ellipsoid.center_W += it->second;
    scene.push_back(object);
  }
  return scene;
}

// The robot turns a full circle at four spots of the room, a frame every 15 deg; every
// object of `scene` it can see fully is detected (noise-free boxes). `with_tracks`: each
// detection is handed with its object's id as its track (a tracker that never errs).
void Tour(internal::EarlierObjects* earlier, const std::vector<MapObject>& scene,
          bool with_tracks = false) {
  const CameraInfo camera = test::RobotCamera();
  for (const Eigen::Vector2d& spot : {Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(5.5, 1.8),
                                     Eigen::Vector2d(7.0, -0.5), Eigen::Vector2d(3.5, -1.0)}) {
    for (int step = 0; step < 24; ++step) {
      const Pose X_WB = PlanarPose(spot.x(), spot.y(), step * M_PI / 12);
      std::vector<Detection> detections;
      std::vector<int> tracks;
      for (const MapObject& object : scene) {
        auto image = ProjectEllipsoid(object.ellipsoid, camera.intrinsics, X_WB * camera.X_BC);
        if (!image.ok()) continue;
        const BoxPx box = ClipToImage(image->box, 640, 480);
        if (box.width_px() < 12 || box.height_px() < 12) continue;
        detections.push_back({object.label, box, 0.9, camera.camera_id, 0.0});
        tracks.push_back(object.id);
      }
      earlier->Observe(camera, X_WB, detections, with_tracks ? tracks : std::vector<int>{});
    }
  }
}

MapObject Estimate(int id, const MapObject& truth, const Eigen::Vector3d& offset) {
  MapObject estimate = truth;
  estimate.id = id;
  estimate.ellipsoid.center_W += offset;
  estimate.observation_count = 20;
  return estimate;
}

std::map<int, EarlierObjectUpdate> ById(const std::vector<EarlierObjectUpdate>& updates) {
  std::map<int, EarlierObjectUpdate> by_id;
  for (const EarlierObjectUpdate& update : updates) by_id[update.id] = update;
  return by_id;
}

}  // namespace

TEST_CASE("a later session re-estimates, retires and adds objects") {
  const ObjectMap before = test::TenObjectMap();  // ids 100..109
  const Eigen::Vector3d moved_far(1.5, 0, 0);
  internal::EarlierObjects earlier(before, ObjectUpdateOptions{}, 0.3, 2.0);
  // Chair 100 moved 1.5 m, chair 101 taken away, table 103 nudged 0.2 m.
  const auto scene = SceneNow({{100, moved_far}, {103, {0.2, 0, 0}}}, {101});
  Tour(&earlier, scene);
  // This session's own reconstruction: the chair where it stands now, the table and a
  // new plant.
  ObjectMap added;
  REQUIRE(added.Add(Estimate(0, *before.Find(100), moved_far)).ok());
  REQUIRE(added.Add(Estimate(1, *before.Find(103), {0.2, 0, 0})).ok());
  MapObject plant = Estimate(2, *before.Find(105), {0, 0, 0});
  plant.ellipsoid.center_W = {3.5, -1.0, 0.6};
  REQUIRE(added.Add(plant).ok());

  std::vector<EarlierObjectUpdate> updates;
  const ObjectMap after = earlier.Merge(added, &updates);
  auto by_id = ById(updates);
  REQUIRE(by_id.size() == 10);
  for (const auto& [id, update] : by_id) {
    INFO("object " << id << " " << update.label << ": expected " << update.expected_views
                   << ", seen " << update.seen_views << ", " << ToString(update.outcome));
    if (id == 100 || id == 101) {
      CHECK(update.outcome == Outcome::kRetired);
      CHECK(update.expected_views >= 5);
    } else if (id == 103) {
      CHECK(update.outcome == Outcome::kReestimated);
      CHECK(update.moved_m == Approx(0.2).margin(1e-9));
    } else {
      CHECK(update.outcome == Outcome::kKept);
      CHECK(update.seen_views > 0.8 * update.expected_views);
    }
  }
  CHECK(after.size() == 10);  // 10 - 2 retired + 2 new
  CHECK(after.Find(100) == nullptr);
  CHECK(after.Find(101) == nullptr);
  REQUIRE(after.Find(103) != nullptr);
  CHECK(after.Find(103)->ellipsoid.center_W.x() ==
        Approx(before.Find(103)->ellipsoid.center_W.x() + 0.2));
  CHECK(after.Find(103)->observation_count == 30 + 20);
  // The moved chair and the plant are new objects with ids past the earlier ones.
  int chairs_at_new_place = 0;
  for (const MapObject& object : after.objects()) {
    if (object.id < 110) continue;
    chairs_at_new_place +=
        object.label == "chair" &&
        (object.ellipsoid.center_W - before.Find(100)->ellipsoid.center_W - moved_far).norm() <
            1e-9;
  }
  CHECK(chairs_at_new_place == 1);
  CHECK(after.Find(110) != nullptr);  // tracker id 0 + 110
  CHECK(after.Find(112) != nullptr);
}

TEST_CASE("an object whose detections fell on an earlier one is that one, however far its fit") {
  const ObjectMap before = test::TenObjectMap();
  internal::EarlierObjects earlier(before, ObjectUpdateOptions{}, 0.3, 2.0);
  Tour(&earlier, SceneNow({}, {}), /*with_tracks=*/true);
  ObjectMap added;  // this session's fit of table 103 (its track) 0.9 m off: no 3D overlap
  MapObject far_fit = Estimate(103, *before.Find(103), {0, 0.9, 0});
  far_fit.observation_count = 10;
  REQUIRE(added.Add(far_fit).ok());
  std::vector<EarlierObjectUpdate> updates;
  const ObjectMap after = earlier.Merge(added, &updates);
  CHECK(after.size() == before.size());
  CHECK(ById(updates).at(103).outcome == Outcome::kReestimated);
  CHECK(ById(updates).at(103).moved_m == Approx(0.9));

  // Without the votes the same fit is a new object beside the old table.
  internal::EarlierObjects unvoted(before, ObjectUpdateOptions{}, 0.3, 2.0);
  Tour(&unvoted, SceneNow({}, {}));
  CHECK(unvoted.Merge(added, nullptr).size() == before.size() + 1);
}

TEST_CASE("a new map keeps every object of its session, however close") {
  internal::EarlierObjects none(ObjectMap{}, ObjectUpdateOptions{}, 0.3, 2.0);
  const ObjectMap room = test::TenObjectMap();
  ObjectMap added;  // two like chairs side by side, 0.2 m apart: the ObjectMapper's call
  REQUIRE(added.Add(Estimate(0, *room.Find(100), {0, 0, 0})).ok());
  REQUIRE(added.Add(Estimate(1, *room.Find(100), {0.2, 0, 0})).ok());
  CHECK(none.Merge(added, nullptr).size() == 2);
}

TEST_CASE("a second fit of an object the map holds is not added as a new one") {
  const ObjectMap before = test::TenObjectMap();
  internal::EarlierObjects earlier(before, ObjectUpdateOptions{}, 0.3, 2.0);
  Tour(&earlier, SceneNow({}, {}));
  ObjectMap added;  // the tracker split table 103 in two fits 0.1 and 0.35 m off
  REQUIRE(added.Add(Estimate(0, *before.Find(103), {0.1, 0, 0})).ok());
  REQUIRE(added.Add(Estimate(1, *before.Find(103), {0, 0.35, 0})).ok());
  std::vector<EarlierObjectUpdate> updates;
  const ObjectMap after = earlier.Merge(added, &updates);
  CHECK(after.size() == before.size());
  CHECK(ById(updates).at(103).outcome == Outcome::kReestimated);
  CHECK(ById(updates).at(103).moved_m == Approx(0.1));
}

TEST_CASE("an object behind a wall of the robot's grid is not expected, so not retired") {
  const ObjectMap before = test::TenObjectMap();
  // Plant 107 at (4, -3) hidden from every spot by a wall the detector cannot see through.
  const auto scene = SceneNow({}, {107});
  GridMap grid(200, 200, 0.05, -1.0, -5.0, 0.0, GridMap::kFree);
  for (int col = 0; col < 200; ++col) {
    const auto cell = grid.WorldToCell({-1.0 + 0.05 * col + 0.025, -2.4});
    if (cell && std::abs(-1.0 + 0.05 * col - 4.0) < 1.0) grid.set_value(*cell, GridMap::kOccupied);
  }
  internal::EarlierObjects with_grid(before, ObjectUpdateOptions{}, 0.3, 2.0);
  with_grid.SetGrid(grid);
  Tour(&with_grid, scene);
  std::vector<EarlierObjectUpdate> updates;
  with_grid.Merge({}, &updates);
  const auto hidden = ById(updates).at(107);
  CHECK(hidden.expected_views == 0);
  CHECK(hidden.outcome == Outcome::kKept);

  // Without the grid nothing says a wall is there: the plant counts as missed.
  internal::EarlierObjects without_grid(before, ObjectUpdateOptions{}, 0.3, 2.0);
  Tour(&without_grid, scene);
  updates.clear();
  without_grid.Merge({}, &updates);
  CHECK(ById(updates).at(107).outcome == Outcome::kRetired);
}

TEST_CASE("a few misses retire nothing, and updates can be turned off") {
  const ObjectMap before = test::TenObjectMap();
  ObjectUpdateOptions options;
  SECTION("one spot's misses of a removed chair are fewer than min_expected_views") {
    options.min_expected_views = 1000;
    internal::EarlierObjects earlier(before, options, 0.3, 2.0);
    Tour(&earlier, SceneNow({}, {101}));
    std::vector<EarlierObjectUpdate> updates;
    earlier.Merge({}, &updates);
    CHECK(ById(updates).at(101).outcome == Outcome::kKept);
  }
  SECTION("disabled: earlier objects stay as they are, a new one where one stands is not added") {
    options.enabled = false;
    internal::EarlierObjects earlier(before, options, 0.3, 2.0);
    Tour(&earlier, SceneNow({}, {101}));
    ObjectMap added;
    REQUIRE(added.Add(Estimate(0, *before.Find(103), {0.2, 0, 0})).ok());
    std::vector<EarlierObjectUpdate> updates;
    const ObjectMap after = earlier.Merge(added, &updates);
    CHECK(after.size() == 10);
    for (const EarlierObjectUpdate& update : updates) CHECK(update.outcome == Outcome::kKept);
    CHECK(after.Find(103)->ellipsoid.center_W == before.Find(103)->ellipsoid.center_W);
  }
  SECTION("a low-confidence detection does not count as seen") {
    internal::EarlierObjects earlier(before, options, 0.95, 2.0);  // the tour's are 0.9
    Tour(&earlier, SceneNow({}, {}));
    std::vector<EarlierObjectUpdate> updates;
    earlier.Merge({}, &updates);
    for (const EarlierObjectUpdate& update : updates) CHECK(update.seen_views == 0);
  }
}

}  // namespace vireloc
