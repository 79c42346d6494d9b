// The evaluation of issue 4's office line: eligibility by detected frames, one-to-one
// nearest matching (a ghost between two desks counts for one of them at most), the
// 0.15 m cut and ghost counting, on the shipped office's ground truth; the span of
// viewing directions.
#include "sim/scenario/evaluation/object_reconstruction_eval.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace vireloc::sim {
namespace {

MapObject At(int id, const std::string& label, const Eigen::Vector3d& center_W) {
  MapObject object;
  object.id = id;
  object.label = label;
  object.ellipsoid.center_W = center_W;
  object.ellipsoid.semi_axes_m = Eigen::Vector3d(0.5, 0.3, 0.4);
  object.observation_count = 20;
  return object;
}

std::vector<const SceneObject*> Desks(const World& world) {
  std::vector<const SceneObject*> desks;
  for (const SceneObject& object : world.objects()) {
    if (object.label == "desk") desks.push_back(&object);
  }
  return desks;
}

}  // namespace

TEST_CASE("object reconstruction: eligibility, one-to-one matching, the cut and ghosts", "[scenario]") {
  auto world = World::Load(std::string(VIRELOC_SOURCE_DIR) + "/scenes/office.yaml");
  REQUIRE(world.ok());
  const std::vector<const SceneObject*> desks = Desks(*world);
  REQUIRE(desks.size() >= 5);
  // The shared ellipsoid sits midway, over 0.5 m from both: a ghost in its own right.
  REQUIRE((desks[3]->center_W_m - desks[4]->center_W_m).norm() > 1.2);
  std::map<std::uint32_t, ObjectSightings> frames;
  const std::vector<double> quarter = {0.0, 1.0, M_PI / 2};  // seen over 90 deg
  frames[desks[0]->instance_id] = {20, quarter};             // reconstructed 0.1 m off: within
  frames[desks[1]->instance_id] = {15, quarter};             // 0.3 m off: matched, not within
  frames[desks[2]->instance_id] = {14, quarter};             // too few frames: not eligible
  frames[desks[3]->instance_id] = {30, {0.2}};  // these two share one ellipsoid between them
  frames[desks[4]->instance_id] = {30, {}};
  ObjectMap map;
  REQUIRE(map.Add(At(1, "desk", desks[0]->center_W_m + Eigen::Vector3d(0.1, 0, 0))).ok());
  REQUIRE(map.Add(At(2, "desk", desks[1]->center_W_m + Eigen::Vector3d(0, 0.3, 0))).ok());
  REQUIRE(map.Add(At(3, "desk", desks[2]->center_W_m)).ok());
  REQUIRE(map.Add(At(4, "desk", 0.5 * (desks[3]->center_W_m + desks[4]->center_W_m))).ok());
  const SceneObject* chair = nullptr;
  for (const SceneObject& object : world->objects()) {
    if (object.label == "chair" && chair == nullptr) chair = &object;
  }
  REQUIRE(chair != nullptr);
  frames[chair->instance_id] = {3, {}};                      // seen, but not eligible
  REQUIRE(map.Add(At(5, "chair", chair->center_W_m)).ok());  // a good chair: neither a ghost nor a desk
  REQUIRE(map.Add(At(6, "desk", Eigen::Vector3d(500, 500, 0))).ok());  // nowhere near a desk

  const ObjectReconstructionStats stats = EvaluateObjectReconstruction(*world, frames, map);
  CHECK(stats.eligible == 4);
  CHECK(stats.within == 1);
  CHECK(stats.within_share() == Approx(0.25));
  CHECK(stats.map_objects == 6);
  CHECK(stats.ghosts == 2);  // the far desk and the one between two desks
  REQUIRE(stats.entries.size() == 4);
  int matched_to_shared = 0;
  for (const ObjectReconstructionEntry& entry : stats.entries) {
    CHECK(entry.label == "desk");
    if (entry.instance_id == desks[0]->instance_id) {
      CHECK(entry.map_object_id == 1);
      CHECK(entry.center_error_m == Approx(0.1));
      CHECK(entry.within);
    }
    if (entry.instance_id == desks[1]->instance_id) {
      CHECK(entry.center_error_m == Approx(0.3));
      CHECK_FALSE(entry.within);
    }
    if (entry.instance_id == desks[0]->instance_id) CHECK(entry.view_span_deg == Approx(90.0));
    if (entry.instance_id == desks[3]->instance_id) CHECK(entry.view_span_deg == 0.0);
    matched_to_shared += entry.map_object_id == 4;
  }
  CHECK(matched_to_shared == 1);  // one-to-one: the shared ellipsoid counts once

  // Objects in view that the map holds: matched ones count (desks 0 and 1, and those
  // of 3 and 4 that were matched); one not eligible (desk 2), the chair and an unknown
  // id do not.
  int shared_matched = 0;
  for (const ObjectReconstructionEntry& entry : stats.entries) {
    if (entry.instance_id == desks[3]->instance_id || entry.instance_id == desks[4]->instance_id)
      shared_matched += entry.map_object_id >= 0;
  }
  CHECK(CountMappedObjects(stats, {desks[0]->instance_id, desks[1]->instance_id}) == 2);
  CHECK(CountMappedObjects(stats, {desks[2]->instance_id, chair->instance_id, 65000}) == 0);
  CHECK(CountMappedObjects(stats, {desks[3]->instance_id, desks[4]->instance_id}) ==
        shared_matched);
  CHECK(CountMappedObjects(stats, {}) == 0);
}

TEST_CASE("view span: the widest spread of viewing directions, around the circle", "[scenario]") {
  const double deg = M_PI / 180.0;
  CHECK(ViewSpanDeg({}) == 0.0);
  CHECK(ViewSpanDeg({1.0}) == 0.0);
  CHECK(ViewSpanDeg({0.0, 90 * deg}) == Approx(90.0));
  CHECK(ViewSpanDeg({170 * deg, -170 * deg}) == Approx(20.0));         // across +-180
  CHECK(ViewSpanDeg({350 * deg, 10 * deg, 5 * deg}) == Approx(20.0));  // beyond one turn
  CHECK(ViewSpanDeg({0.0, 120 * deg, 240 * deg}) == Approx(240.0));    // seen all round
  CHECK(ViewSpanDeg({30 * deg, 30 * deg}) == Approx(0.0));
}

}  // namespace vireloc::sim
