// ObjectMapper on synthetic projected-box sequences: reconstruction while driving,
// object ids kept through a 30 deg/s turn (10 Hz camera, 3 degrees between frames)
// and across leaving and re-entering the view, plus bad input.
#include "vireloc/object_mapper.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <map>
#include <set>

#include "synthetic_objects.hpp"

namespace vireloc {
namespace {

CameraInfo ForwardCamera() {
  CameraInfo c;
  c.camera_id = 1;
  c.intrinsics = test::TestIntrinsics();
  c.X_BC = test::ForwardMount({0.1, 0, 0.9});
  return c;
}

struct TrueObject {
  std::string label;
  Ellipsoid ellipsoid;
};

std::vector<TrueObject> Scene() {
  return {
      {"chair", test::MakeEllipsoid({5.5, 1.2, 0.45}, {0.3, 0.28, 0.45}, 0.4)},
      {"chair", test::MakeEllipsoid({6.0, -0.6, 0.45}, {0.3, 0.28, 0.45}, 1.0)},
      {"table", test::MakeEllipsoid({7.0, 0.4, 0.4}, {0.7, 0.45, 0.4}, 0.2)},
      {"plant", test::MakeEllipsoid({5.0, -1.8, 0.6}, {0.25, 0.25, 0.6}, 0.0)},
      {"plant", test::MakeEllipsoid({1.5, 2.5, 0.6}, {0.25, 0.25, 0.6}, 0.0)},   // seen in the turn
      {"monitor", test::MakeEllipsoid({0.5, -2.5, 1.0}, {0.05, 0.3, 0.2}, 1.57)}, // seen in the turn
  };
}

struct Frame {
  Pose X_WB;
  std::vector<Detection> detections;
  std::vector<int> truth;  // index into Scene() per detection (the test's ground truth)
};

Frame Render(const std::vector<TrueObject>& scene, const CameraInfo& camera, const Pose& X_WB,
             double t_s, double noise_px, std::mt19937_64& rng) {
  Frame f{X_WB, {}, {}};
  const CameraIntrinsics& k = camera.intrinsics;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const auto p = ProjectEllipsoid(scene[i].ellipsoid, k, X_WB * camera.X_BC);
    if (!p.ok()) continue;
    const BoxPx box = ClipToImage(test::Jitter(p->box, noise_px, rng), k.width_px, k.height_px);
    if (box.width_px() < 12 || box.height_px() < 12) continue;
    f.detections.push_back(Detection{scene[i].label, box, 0.8, camera.camera_id, t_s});
    f.truth.push_back(static_cast<int>(i));
  }
  return f;
}

// Drive 3 m along x at 0.5 m/s (5 Hz), then turn in place a full circle and a bit
// more at 30 deg/s (10 Hz: 3 degrees, about 26 px, between frames).
std::vector<Frame> DriveThenTurn(double noise_px, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto scene = Scene();
  const CameraInfo camera = ForwardCamera();
  std::vector<Frame> frames;
  const double dt_s = 0.2;
  for (int i = 0; i <= 30; ++i) {
    const double y = 0.9 * std::sin(0.2 * i);  // a weave gives parallax on objects ahead
    frames.push_back(Render(scene, camera, PlanarPose(0.1 * i, y, 0.15 * std::cos(0.2 * i)),
                            i * dt_s, noise_px, rng));
  }
  const Pose start = frames.back().X_WB;
  const double rate_rad_s = 30.0 * M_PI / 180.0;
  const double turn_dt_s = 0.1;
  for (int i = 1; i <= 132; ++i) {
    const double yaw = YawOf(start) + rate_rad_s * turn_dt_s * i;
    frames.push_back(Render(scene, camera,
                            PlanarPose(start.translation().x(), start.translation().y(), yaw),
                            30 * dt_s + i * turn_dt_s, noise_px, rng));
  }
  return frames;
}

TEST_CASE("mapper reconstructs objects and keeps ids through a 30 deg/s turn") {
  const auto scene = Scene();
  const CameraInfo camera = ForwardCamera();
  auto mapper = ObjectMapper::Create(ObjectMapperOptions{});
  REQUIRE(mapper.ok());
  std::map<int, std::set<int>> ids_of_truth;
  std::map<int, std::set<int>> truths_of_id;
  int frames_after_drive = 0;
  for (const Frame& f : DriveThenTurn(1.0, 3)) {
    const auto ids = (*mapper)->AddFrame(camera, f.X_WB, f.detections);
    REQUIRE(ids.ok());
    REQUIRE(ids->size() == f.detections.size());
    for (std::size_t d = 0; d < ids->size(); ++d) {
      REQUIRE((*ids)[d] >= 0);
      ids_of_truth[f.truth[d]].insert((*ids)[d]);
      truths_of_id[(*ids)[d]].insert(f.truth[d]);
    }
    if (++frames_after_drive == 31) {
      // After the drive, the four objects ahead are ellipsoids near the truth.
      const ObjectMap map = (*mapper)->BuildMap();
      CHECK(map.size() == 4);
      for (const MapObject& o : map.objects()) {
        double best_m = 1e9;
        for (const TrueObject& t : scene) {
          if (t.label == o.label) best_m = std::min(best_m, (t.ellipsoid.center_W - o.ellipsoid.center_W).norm());
        }
        INFO(o.label << " " << o.id << " off by " << best_m << " m");
        CHECK(best_m < 0.05);
      }
    }
  }
  // No id ever mixes two true objects.
  for (const auto& [id, truths] : truths_of_id) {
    INFO("id " << id);
    CHECK(truths.size() == 1);
  }
  // The objects reconstructed while driving keep one id through the turn although
  // they leave the view for seconds, far beyond the last-box window (10 frames):
  // the projected ellipsoid brings them back.
  for (int t = 0; t < 4; ++t) {
    INFO("true object " << t << " (" << scene[t].label << ")");
    CHECK(ids_of_truth[t].size() == 1);
  }
  // Objects seen only while turning (pure rotation: no triangulation) keep their id
  // across the turn's consecutive frames: the 3 degree steps are bridged by box IoU.
  for (int t = 4; t < 6; ++t) {
    INFO("true object " << t << " (" << scene[t].label << ")");
    CHECK(ids_of_truth[t].size() == 1);
  }
}

TEST_CASE("a fit that outgrows its sphere is not taken as the object") {
  // The table's 0.7 m semi-axis is 1.5 x its first sphere's radius: a limit of 1.2 x
  // turns it away (it stays a track, saying why), the default 3 x keeps it.
  const CameraInfo camera = ForwardCamera();
  const auto frames = DriveThenTurn(0.0, 3);
  ObjectMapperOptions tight;
  tight.max_fit_growth = 1.2;
  for (const ObjectMapperOptions& options : {ObjectMapperOptions{}, tight}) {
    auto mapper = ObjectMapper::Create(options);
    REQUIRE(mapper.ok());
    for (std::size_t i = 0; i < 31; ++i)
      REQUIRE((*mapper)->AddFrame(camera, frames[i].X_WB, frames[i].detections).ok());
    bool table_mapped = false, said_why = false;
    for (const ObjectTrackInfo& t : (*mapper)->Tracks()) {
      if (t.label != "table") continue;
      table_mapped = table_mapped || t.reconstructed;
      said_why = said_why || t.last_fit_error.find("outgrew its sphere") != std::string::npos;
    }
    INFO("max_fit_growth " << options.max_fit_growth);
    CHECK(table_mapped == (options.max_fit_growth > 2.0));
    CHECK(said_why == !table_mapped);
  }
}

TEST_CASE("mapper output is deterministic and round-trips through bytes") {
  const CameraInfo camera = ForwardCamera();
  auto run = [&] {
    auto mapper = ObjectMapper::Create(ObjectMapperOptions{});
    for (const Frame& f : DriveThenTurn(2.0, 9)) REQUIRE((*mapper)->AddFrame(camera, f.X_WB, f.detections).ok());
    return (*mapper)->BuildMap().Serialize();
  };
  const auto bytes = run();
  CHECK(bytes == run());
  const auto map = ObjectMap::Deserialize(bytes.data(), bytes.size());
  REQUIRE(map.ok());
  CHECK(map->size() >= 4);
}

TEST_CASE("mapper rejects bad input with a status") {
  auto mapper = ObjectMapper::Create(ObjectMapperOptions{});
  REQUIRE(mapper.ok());
  CameraInfo camera = ForwardCamera();
  camera.intrinsics.fx_px = -1;
  CHECK_FALSE((*mapper)->AddFrame(camera, Pose::Identity(), {}).ok());
  camera = ForwardCamera();
  Pose bad = Pose::Identity();
  bad.translation().x() = std::nan("");
  CHECK_FALSE((*mapper)->AddFrame(camera, bad, {}).ok());
  // Invalid boxes and weak detections are ignored (-1), not tracked.
  const std::vector<Detection> junk = {Detection{"chair", BoxPx{10, 10, 5, 20}, 0.9, 1, 0},
                                       Detection{"chair", BoxPx{10, 10, 50, 60}, 0.01, 1, 0}};
  const auto ids = (*mapper)->AddFrame(camera, Pose::Identity(), junk);
  REQUIRE(ids.ok());
  CHECK((*ids)[0] == -1);
  CHECK((*ids)[1] == -1);
  ObjectMapperOptions o;
  o.min_init_observations = 1;
  const auto r = ObjectMapper::Create(o);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.message(), Catch::Contains("min_init_observations = 1"));
  ObjectMapperOptions wall;
  wall.wall_yaw_rad = std::numeric_limits<double>::infinity();
  const auto infinite_wall = ObjectMapper::Create(wall);
  REQUIRE_FALSE(infinite_wall.ok());
  CHECK_THAT(infinite_wall.message(), Catch::Contains("wall_yaw_rad = inf"));
  wall = ObjectMapperOptions{};
  wall.wall_alignment_px = -1;
  CHECK_THAT(ObjectMapper::Create(wall).message(),
             Catch::Contains("wall_alignment_px = -1: must be >= 0"));
  ObjectMapperOptions floor;
  floor.floor_contact_px_per_m = std::nan("");
  CHECK_THAT(ObjectMapper::Create(floor).message(),
             Catch::Contains("floor_contact_px_per_m = nan: must be >= 0"));
  floor = ObjectMapperOptions{};
  floor.objects_on_floor = true;  // without upright_objects there is no vertical axis to stand on
  CHECK_THAT(ObjectMapper::Create(floor).message(),
             Catch::Contains("objects_on_floor = true: needs upright_objects"));
  floor.upright_objects = true;
  CHECK(ObjectMapper::Create(floor).ok());
  ObjectMapperOptions flat;
  flat.max_fit_flattening = 0.5;
  CHECK_THAT(ObjectMapper::Create(flat).message(),
             Catch::Contains("max_fit_flattening = 0.5: must be >= 1"));
  flat.max_fit_flattening = std::numeric_limits<double>::infinity();
  CHECK(ObjectMapper::Create(flat).ok());
}


// Two passes far from an object, one from each side: each pass alone spans too few
// viewing directions to triangulate (about 4 degrees), the two are 30 s apart so box
// IoU cannot link them, and only the 3D join makes one object of them.
std::vector<Frame> TwoFarPasses(const std::vector<TrueObject>& scene, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const CameraInfo camera = ForwardCamera();
  std::vector<Frame> frames;
  double t_s = 0;
  for (int i = 0; i <= 20; ++i, t_s += 0.2) {  // heading +x from x = -16 to -12
    frames.push_back(Render(scene, camera, PlanarPose(-16.0 + 0.2 * i, 0.0, 0.0), t_s, 1.0, rng));
  }
  for (int i = 0; i < 60; ++i, t_s += 0.5) {  // a long stretch looking away
    frames.push_back(Render(scene, camera, PlanarPose(0.0, -8.0, -M_PI / 2), t_s, 1.0, rng));
  }
  for (int i = 0; i <= 20; ++i, t_s += 0.2) {  // heading -x from x = 16 to 12
    frames.push_back(Render(scene, camera, PlanarPose(16.0 - 0.2 * i, 0.0, M_PI), t_s, 1.0, rng));
  }
  return frames;
}

TEST_CASE("mapper joins two one-sided tracks of one object in 3D") {
  const std::vector<TrueObject> scene = {{"desk", test::MakeEllipsoid({0.0, 3.0, 0.5}, {0.8, 0.4, 0.4}, 0.3)}};
  auto mapper = ObjectMapper::Create(ObjectMapperOptions{});
  REQUIRE(mapper.ok());
  int detections = 0;
  for (const Frame& f : TwoFarPasses(scene, 11)) {
    detections += static_cast<int>(f.detections.size());
    REQUIRE((*mapper)->AddFrame(ForwardCamera(), f.X_WB, f.detections).ok());
  }
  REQUIRE(detections >= 30);
  const ObjectMap map = (*mapper)->BuildMap();
  REQUIRE(map.size() == 1);
  const MapObject& object = map.objects()[0];
  CHECK(object.observation_count == detections);
  CHECK((object.ellipsoid.center_W - scene[0].ellipsoid.center_W).norm() < 0.1);
}

TEST_CASE("mapper does not join one-sided tracks of two objects of one label") {
  // Pass one sees only the first desk, pass two only the second: no ellipsoid explains both.
  const std::vector<TrueObject> first = {{"desk", test::MakeEllipsoid({0.0, 3.0, 0.5}, {0.8, 0.4, 0.4}, 0.3)}};
  const std::vector<TrueObject> second = {{"desk", test::MakeEllipsoid({2.0, -3.0, 0.5}, {0.8, 0.4, 0.4}, 0.3)}};
  const std::vector<Frame> pass_one = TwoFarPasses(first, 12);
  const std::vector<Frame> pass_two = TwoFarPasses(second, 13);
  auto mapper = ObjectMapper::Create(ObjectMapperOptions{});
  REQUIRE(mapper.ok());
  for (std::size_t i = 0; i < pass_one.size(); ++i) {
    const bool first_half = i < pass_one.size() / 2;
    const Frame& f = first_half ? pass_one[i] : pass_two[i];
    REQUIRE((*mapper)->AddFrame(ForwardCamera(), f.X_WB, f.detections).ok());
  }
  const auto tracks = (*mapper)->Tracks();
  int with_views = 0;
  for (const ObjectTrackInfo& t : tracks) {
    with_views += t.observation_count >= 10;
    CHECK_FALSE(t.reconstructed);
  }
  CHECK(with_views == 2);
  CHECK((*mapper)->BuildMap().empty());
}

// Passes too short to triangulate on their own, as on each lane of a coverage sweep:
// `views` frames heading +x from x = -16, a long stretch looking away, `views` frames
// heading -x from x = 16, then looking away again, so the second track ends too.
std::vector<Frame> ShortPasses(const std::vector<TrueObject>& first_pass,
                               const std::vector<TrueObject>& second_pass, int views,
                               std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const CameraInfo camera = ForwardCamera();
  std::vector<Frame> frames;
  double t_s = 0;
  const auto look_away = [&](int count) {
    for (int i = 0; i < count; ++i, t_s += 0.5)
      frames.push_back(Render(first_pass, camera, PlanarPose(0.0, -8.0, -M_PI / 2), t_s, 1.0, rng));
  };
  for (int i = 0; i < views; ++i, t_s += 0.2)
    frames.push_back(
        Render(first_pass, camera, PlanarPose(-16.0 + 0.2 * i, 0.0, 0.0), t_s, 1.0, rng));
  look_away(60);
  for (int i = 0; i < views; ++i, t_s += 0.2)
    frames.push_back(
        Render(second_pass, camera, PlanarPose(16.0 - 0.2 * i, 0.0, M_PI), t_s, 1.0, rng));
  look_away(15);
  return frames;
}

TEST_CASE("mapper joins short tracks of one object when they end") {
  const ObjectMapperOptions options;
  const int views = options.min_init_observations - 3;  // each pass alone is too short
  const std::vector<TrueObject> desk = {
      {"desk", test::MakeEllipsoid({0.0, 3.0, 0.5}, {0.8, 0.4, 0.4}, 0.3)}};
  const std::vector<TrueObject> other = {
      {"desk", test::MakeEllipsoid({2.0, -3.0, 0.5}, {0.8, 0.4, 0.4}, 0.3)}};
  SECTION("both passes see the desk: one object") {
    auto mapper = ObjectMapper::Create(options);
    REQUIRE(mapper.ok());
    int detections = 0;
    for (const Frame& f : ShortPasses(desk, desk, views, 14)) {
      detections += static_cast<int>(f.detections.size());
      REQUIRE((*mapper)->AddFrame(ForwardCamera(), f.X_WB, f.detections).ok());
    }
    REQUIRE(detections == 2 * views);
    const ObjectMap map = (*mapper)->BuildMap();
    REQUIRE(map.size() == 1);
    CHECK(map.objects()[0].observation_count == detections);
    CHECK((map.objects()[0].ellipsoid.center_W - desk[0].ellipsoid.center_W).norm() < 0.15);
  }
  SECTION("each pass sees another desk: nothing is joined") {
    auto mapper = ObjectMapper::Create(options);
    REQUIRE(mapper.ok());
    for (const Frame& f : ShortPasses(desk, other, views, 15))
      REQUIRE((*mapper)->AddFrame(ForwardCamera(), f.X_WB, f.detections).ok());
    int short_tracks = 0;
    for (const ObjectTrackInfo& t : (*mapper)->Tracks()) {
      short_tracks += t.observation_count == views;
      CHECK_FALSE(t.reconstructed);
    }
    CHECK(short_tracks == 2);
    CHECK((*mapper)->BuildMap().empty());
  }
}

// A desk with a like desk behind it on nearly the same line of sight. Every fourth
// frame the detector misses the near desk and finds only the far one, at about the
// same place in the image: box IoU tracking gives those boxes to the near desk's track.
struct RowDrive {
  std::vector<Frame> frames;
  std::vector<TrueObject> scene;
};

RowDrive DeskRowDrive(std::uint64_t seed) {
  RowDrive drive;
  drive.scene = {{"desk", test::MakeEllipsoid({7.0, 1.6, 0.4}, {0.7, 0.35, 0.4}, 0.0)},
                 {"desk", test::MakeEllipsoid({9.2, 2.1, 0.4}, {0.7, 0.35, 0.4}, 0.0)}};
  std::mt19937_64 rng(seed);
  const CameraInfo camera = ForwardCamera();
  for (int i = 0; i <= 40; ++i) {
    const double y = 0.6 * std::sin(0.15 * i);
    Frame all = Render(drive.scene, camera, PlanarPose(0.1 * i, y, 0.0), 0.2 * i, 1.0, rng);
    Frame shown{all.X_WB, {}, {}};
    const int wanted =
        i > 12 && i % 4 == 0 ? 1 : 0;  // the far desk only when the near one is missed
    for (std::size_t d = 0; d < all.detections.size(); ++d) {
      if (all.truth[d] != wanted) continue;
      shown.detections.push_back(all.detections[d]);
      shown.truth.push_back(all.truth[d]);
    }
    drive.frames.push_back(shown);
  }
  return drive;
}

// Feeds the drive to `mapper` and counts, by the test's truth, the far desk's boxes
// that went to the near desk's object (the first id the near desk got), and the near
// desk's boxes that stayed with it.
struct RowTally {
  int picked_up = 0, near_boxes = 0, near_kept = 0;
};

RowTally DriveRow(ObjectMapper& mapper, const RowDrive& drive) {
  RowTally tally;
  int near_id = -1;
  for (const Frame& f : drive.frames) {
    const auto ids = mapper.AddFrame(ForwardCamera(), f.X_WB, f.detections);
    REQUIRE(ids.ok());
    for (std::size_t d = 0; d < ids->size(); ++d) {
      if (f.truth[d] == 0 && near_id < 0) near_id = (*ids)[d];
      tally.picked_up += f.truth[d] == 1 && (*ids)[d] == near_id;
      tally.near_boxes += f.truth[d] == 0;
      tally.near_kept += f.truth[d] == 0 && (*ids)[d] == near_id;
    }
  }
  return tally;
}

TEST_CASE("refits leave out the boxes of a like neighbour the track picked up") {
  const RowDrive drive = DeskRowDrive(21);
  double error_m[2] = {0, 0};
  int picked_up = 0;
  for (const double min_refit_view_iou : {0.0, ObjectMapperOptions{}.min_refit_view_iou}) {
    ObjectMapperOptions options;
    options.upright_objects = true;
    options.min_refit_view_iou = min_refit_view_iou;
    auto mapper = ObjectMapper::Create(options);
    REQUIRE(mapper.ok());
    picked_up = DriveRow(**mapper, drive).picked_up;
    double best_m = 1e9;
    const ObjectMap map = (*mapper)->BuildMap();
    for (const MapObject& o : map.objects()) {
      best_m = std::min(best_m, (o.ellipsoid.center_W - drive.scene[0].ellipsoid.center_W).norm());
    }
    error_m[min_refit_view_iou > 0] = best_m;
  }
  INFO("far-desk boxes in the near desk's track: "
       << picked_up << "; near desk's centre error: all views " << error_m[0]
       << " m, explained views " << error_m[1] << " m");
  REQUIRE(picked_up >= 4);  // the situation this is about
  CHECK(error_m[1] < 0.1);
  CHECK(error_m[1] < 0.5 * error_m[0]);
}

TEST_CASE("objects on the floor: a like desk behind does not join the near desk's track") {
  // The same drive: every fourth frame only the far desk is found, in about the near
  // desk's place in the image, but its foot on the floor lies 2.2 m further on.
  const RowDrive drive = DeskRowDrive(21);
  for (const bool on_floor : {false, true}) {
    ObjectMapperOptions options;
    options.upright_objects = true;
    options.objects_on_floor = on_floor;
    auto mapper = ObjectMapper::Create(options);
    REQUIRE(mapper.ok());
    const RowTally tally = DriveRow(**mapper, drive);
    INFO("objects_on_floor " << on_floor << ": far-desk boxes in the near track " << tally.picked_up
                             << ", near-desk boxes kept " << tally.near_kept << " / "
                             << tally.near_boxes);
    if (on_floor) {
      CHECK(tally.picked_up == 0);
      CHECK(tally.near_kept == tally.near_boxes);  // the gate does not cost the near desk its boxes
    } else {
      CHECK(tally.picked_up >= 4);
    }
  }
}

TEST_CASE("a fit that flattens onto its rays is not taken, a thin board is") {
  // An 8 cm board passed at 2.5 m fits 0.22 m thick (the views leave its depth
  // half open): a 0.11 m semi-axis, 0.3 of its first sphere's radius. The default limit (a quarter)
  // keeps it, a limit of a half turns it away, saying why.
  const CameraInfo camera = ForwardCamera();
  const std::vector<TrueObject> scene = {
      {"board", test::MakeEllipsoid({3.0, 2.5, 1.0}, {0.04, 0.5, 0.35}, 0.0)}};
  ObjectMapperOptions tight;
  tight.max_fit_flattening = 2.0;
  for (const ObjectMapperOptions& options : {ObjectMapperOptions{}, tight}) {
    std::mt19937_64 rng(5);
    auto mapper = ObjectMapper::Create(options);
    REQUIRE(mapper.ok());
    for (int i = 0; i <= 30; ++i) {
      const Pose X_WB = PlanarPose(0.1 * i, 0.9 * std::sin(0.2 * i), 0.3 + 0.02 * i);
      const Frame f = Render(scene, camera, X_WB, 0.2 * i, 1.0, rng);
      REQUIRE((*mapper)->AddFrame(camera, f.X_WB, f.detections).ok());
    }
    const auto tracks = (*mapper)->Tracks();
    REQUIRE(tracks.size() == 1);
    INFO("max_fit_flattening " << options.max_fit_flattening << ": " << tracks[0].last_fit_error);
    if (options.max_fit_flattening > 3.0) {
      REQUIRE(tracks[0].reconstructed);
      CHECK((tracks[0].ellipsoid.center_W - scene[0].ellipsoid.center_W).norm() < 0.05);
    } else {
      CHECK_FALSE(tracks[0].reconstructed);
      CHECK_THAT(tracks[0].last_fit_error, Catch::Contains("flattened its sphere"));
    }
  }
}

}  // namespace
}  // namespace vireloc
