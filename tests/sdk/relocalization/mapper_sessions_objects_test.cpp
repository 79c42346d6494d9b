// Issue 18's acceptance on the SDK alone: a map saved after session 1, updated in
// session 2 with 30 % of the chairs moved, holds the moved chairs at their new places
// (within 0.15 m) and no longer at the old ones. Detections are the projected boxes of
// the true chairs with pixel noise (no images: objects only), driven around the room.
#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "sdk/objects/synthetic_objects.hpp"
#include "vireloc/mapper.hpp"

namespace vireloc {
namespace {

namespace fs = std::filesystem;

// Nine chairs in three rows of a 12 x 8 m room.
std::vector<Ellipsoid> Chairs() {
  std::vector<Ellipsoid> chairs;
  for (double x : {4.0, 6.0, 8.0}) {
    for (double y : {-2.0, 0.0, 2.0}) {
      chairs.push_back(test::MakeEllipsoid({x, y, 0.45}, {0.3, 0.28, 0.45}, 0.3 * x + y));
    }
  }
  return chairs;
}

// The robot's camera, turned 45 deg to the left of the base: it looks into the room
// while the robot drives around it.
CameraInfo InwardCamera() {
  CameraInfo camera = test::RobotCamera();
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  camera.X_BC.linear() = yaw * camera.X_BC.linear();
  return camera;
}

// One session: counter-clockwise round the room twice, a frame every 0.2 m.
void DriveRound(Mapper& mapper, const std::vector<Ellipsoid>& chairs, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const CameraInfo camera = InwardCamera();
  const std::vector<Eigen::Vector2d> corners = {{0, -4}, {12, -4}, {12, 4}, {0, 4}, {0, -4}};
  double t = 0;
  for (int lap = 0; lap < 2; ++lap) {
    for (std::size_t c = 0; c + 1 < corners.size(); ++c) {
      const Eigen::Vector2d from = corners[c], to = corners[c + 1];
      const double yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
      const int steps = static_cast<int>((to - from).norm() / 0.2);
      for (int s = 0; s < steps; ++s) {
        const Eigen::Vector2d p = from + (to - from) * (double(s) / steps);
        MappingFrame frame;
        frame.timestamp_s = t += 0.2;
        frame.X_WB = PlanarPose(p.x(), p.y(), yaw);
        CameraImage view;
        view.camera = camera;
        std::vector<Detection> detections;
        for (const Ellipsoid& chair : chairs) {
          auto image = ProjectEllipsoid(chair, camera.intrinsics, frame.X_WB * camera.X_BC);
          if (!image.ok()) continue;
          const BoxPx box = ClipToImage(test::Jitter(image->box, 1.0, rng), 640, 480);
          if (box.width_px() < 12 || box.height_px() < 12) continue;
          detections.push_back({"chair", box, 0.9, camera.camera_id, frame.timestamp_s});
        }
        view.detections = detections;
        frame.cameras.push_back(view);
        REQUIRE(mapper.AddFrame(frame).ok());
      }
    }
  }
}

double NearestChair(const ObjectMap& map, const Eigen::Vector3d& p) {
  double nearest = 1e9;
  for (const MapObject& object : map.objects())
    if (object.label == "chair")
      nearest = std::min(nearest, (object.ellipsoid.center_W - p).norm());
  return nearest;
}

std::shared_ptr<const Vocabulary> DefaultVocabulary() {
  auto vocabulary = Vocabulary::Load(VIRELOC_DEFAULT_VOCABULARY_PATH);
  REQUIRE(vocabulary.ok());
  return std::make_shared<const Vocabulary>(std::move(*vocabulary));
}

}  // namespace

TEST_CASE("a second session moves 30 % of the chairs in the map to where they stand now",
          "[mapper][sessions]") {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "mapper_sessions_objects";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string map_path = (dir / "room.vmap").string();
  MapperOptions options;
  options.map_points = false;
  const std::vector<Ellipsoid> before = Chairs();
  {
    auto first = Mapper::Create(options, DefaultVocabulary());
    REQUIRE(first.ok());
    DriveRound(*first, before, 1);
    REQUIRE(first->Save(map_path).ok());
    const ObjectMap map = first->object_map();
    for (const Ellipsoid& chair : before) CHECK(NearestChair(map, chair.center_W) < 0.15);
  }
  // Three of the nine moved 0.7 m along x.
  std::vector<Ellipsoid> now = before;
  const std::vector<std::size_t> moved = {0, 4, 8};
  for (std::size_t i : moved) now[i].center_W.x() += 0.7;
  auto second = Mapper::Open(map_path, options, DefaultVocabulary());
  REQUIRE(second.ok());
  DriveRound(*second, now, 2);
  REQUIRE(second->Save(map_path).ok());
  const MapperSummary summary = second->Summary();
  INFO("re-estimated " << summary.objects_reestimated << ", retired " << summary.objects_retired
                       << ", added " << summary.objects_added << ", objects " << summary.objects);
  CHECK(summary.objects == 9);
  // Each moved chair is either retired (and found anew) or re-estimated at its new place;
  // the others are re-estimated where they were.
  int followed = 0, stayed = 0;
  for (const EarlierObjectUpdate& update : second->earlier_object_updates()) {
    using Outcome = EarlierObjectUpdate::Outcome;
    followed += update.outcome == Outcome::kRetired ||
                (update.outcome == Outcome::kReestimated && update.moved_m > 0.5);
    stayed += update.outcome == Outcome::kReestimated && update.moved_m < 0.15;
  }
  CHECK(followed == 3);
  CHECK(stayed == 6);

  auto reopened = Mapper::Open(map_path, options, DefaultVocabulary());
  REQUIRE(reopened.ok());
  const ObjectMap map = reopened->object_map();
  for (std::size_t i = 0; i < now.size(); ++i) {
    INFO("chair " << i);
    CHECK(NearestChair(map, now[i].center_W) < 0.15);  // where it stands now
    if (std::find(moved.begin(), moved.end(), i) != moved.end())
      CHECK(NearestChair(map, before[i].center_W) > 0.15);  // and no longer where it was
  }
  // A third session with nothing changed retires and adds nothing.
  DriveRound(*reopened, now, 3);
  const MapperSummary unchanged = reopened->Summary();
  CHECK(unchanged.objects_retired == 0);
  CHECK(unchanged.objects_added == 0);
  CHECK(unchanged.objects == 9);
}

}  // namespace vireloc
