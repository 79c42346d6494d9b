#include "sim/world/world.hpp"

#include <set>

#include "sim/world/scene_assembly.hpp"
#include "sim/world/scene_parser.hpp"

namespace vireloc::sim {

struct World::State {
  std::string source;
  SceneDescription description;
  AssembledScene assembled;
  FreeSpace free_space;
};

World::World(std::shared_ptr<const State> state) : state_(std::move(state)) {}

Result<World> World::Load(const std::string& scene_path, const WorldOptions& options) {
  auto description = ParseSceneFile(scene_path);
  if (!description) return description.status();
  return Build(std::move(description).value(), scene_path, options);
}

Result<World> World::Build(SceneDescription description, const std::string& source,
                           const WorldOptions& options) {
  auto assembled = AssembleScene(description, source, options);
  if (!assembled) return assembled.status();
  auto state = std::make_shared<State>();
  state->source = source;
  state->description = std::move(description);
  state->assembled = std::move(assembled).value();
  std::vector<std::vector<Eigen::Vector2d>> floors;
  for (const FloorArea& area : state->description.floors) floors.push_back(area.polygon_m);
  state->free_space = FreeSpace(std::move(floors), state->assembled.obstacles);
  return World(std::move(state));
}

const std::string& World::name() const { return state_->description.name; }
const std::string& World::source() const { return state_->source; }
bool World::outdoor() const { return state_->description.outdoor; }
const SceneDescription& World::description() const { return state_->description; }
const render::SceneGeometry& World::geometry() const { return state_->assembled.geometry; }
const std::vector<SceneObject>& World::objects() const { return state_->assembled.objects; }

const SceneObject* World::FindObject(std::uint32_t instance_id) const {
  const auto& objects = state_->assembled.objects;
  if (instance_id == render::kNoInstance || instance_id > objects.size()) return nullptr;
  return &objects[instance_id - 1];
}

render::Lighting World::Lighting(const LightingSpec& spec) const {
  return MakeLighting(state_->description, spec);
}

Status World::CheckLighting(const LightingSpec& spec) const {
  return CheckLightingSpec(spec, state_->description, state_->source + ": lighting");
}

std::vector<std::string> World::lamp_groups() const {
  std::set<std::string> groups;
  for (const LampSpec& lamp : state_->description.lamps) groups.insert(lamp.group);
  return {groups.begin(), groups.end()};
}

bool World::IsFree(double x_m, double y_m, double radius_m) const {
  return state_->free_space.IsFree(x_m, y_m, radius_m);
}

bool World::OnFloor(double x_m, double y_m) const {
  return state_->free_space.OnFloor(Eigen::Vector2d(x_m, y_m));
}

const Bounds2d& World::bounds() const { return state_->free_space.bounds(); }

std::optional<Eigen::Vector2d> World::SampleFreePoint(std::mt19937_64& rng, double radius_m,
                                                      int max_tries) const {
  const Bounds2d& box = bounds();
  std::uniform_real_distribution<double> x_m(box.min_m.x(), box.max_m.x());
  std::uniform_real_distribution<double> y_m(box.min_m.y(), box.max_m.y());
  for (int i = 0; i < max_tries; ++i) {
    const Eigen::Vector2d p(x_m(rng), y_m(rng));
    if (IsFree(p.x(), p.y(), radius_m)) return p;
  }
  return std::nullopt;
}
const std::vector<Lane>& World::lanes() const { return state_->description.lanes; }
const std::vector<AssetCredit>& World::credits() const { return state_->assembled.credits; }

}  // namespace vireloc::sim
