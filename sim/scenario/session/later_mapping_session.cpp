#include "sim/scenario/session/later_mapping_session.hpp"

#include "sim/rig/primary_slam_pose.hpp"
#include "sim/scenario/session/frame_mapper.hpp"

namespace vireloc::sim {
namespace {

// Sensor noise of later sessions is drawn from frame indices of their own, so no
// session repeats another's noise (the first uses 0.., its survey 50,000,000..).
constexpr std::uint64_t kLaterSessionFrameBase = 100'000'000;
constexpr std::uint64_t kLaterSessionFrameStride = 10'000'000;

}  // namespace

Result<LaterSessionOutput> RunLaterMappingSession(const LaterSessionContext& context) {
  const ScenarioSpec& spec = *context.spec;
  const LaterSessionSpec& session = spec.sessions.at(context.index);
  const std::string key = "sessions[" + std::to_string(context.index) + "]";
  LaterSessionOutput result;
  result.name = session.name;
  auto scene = ApplySceneChanges(*context.world, session.scene_changes, spec.seed, spec.file,
                                 key + ".scene_changes");
  if (!scene.ok()) return scene.status();
  result.scene = std::move(*scene);
  const LightingSpec lighting_spec = session.lighting.value_or(spec.mapping.lighting);
  if (Status s = context.world->CheckLighting(lighting_spec); !s.ok())
    return Status::Error(spec.file + ": " + key + ".lighting: " + s.message());
  auto rig = SensorRig::Create(*context.rig_config, result.scene.geometry);
  if (!rig.ok()) return Status::Error(spec.rig_file + ": " + rig.message());

  MappingOutput out;  // what FrameMapper writes: this session's mapper, timings, sightings
  out.map_frame = context.first->map_frame;
  auto mapper = Mapper::Open(context.map_path, spec.mapper, context.vocabulary);
  if (!mapper.ok()) return Status::Error(spec.file + ": " + key + ": " + mapper.message());
  out.mapper.emplace(std::move(*mapper));
  if (context.first->grid.width_cells() > 0) {  // line of sight to earlier objects
    if (Status walls = out.mapper->SetWallGrid(context.first->grid); !walls.ok()) return walls;
  }
  std::optional<SimulatedDetector> detector;
  if (spec.features != FeatureMode::kPoints) {
    auto created = SimulatedDetector::Create(spec.detector, *context.world);
    if (!created.ok()) return Status::Error(spec.file + ": detector: " + created.message());
    detector.emplace(std::move(*created));
  }
  const std::optional<int> lidar = PrimaryLidarIndex(spec.primary_localizer.kind, rig->config());
  MappingContext frame_context{&spec, context.world, &*rig, context.vocabulary, {}, {}, nullptr};
  FrameMapper frame_mapper(frame_context, &out, nullptr, nullptr, detector ? &*detector : nullptr,
                           lidar.value_or(-1));
  const render::Lighting lighting = context.world->Lighting(lighting_spec);
  PrimarySlamNoise noise;
  noise.position_sigma_m = spec.mapping.slam_noise_m;
  noise.yaw_sigma_deg = spec.mapping.slam_noise_deg;
  const std::vector<RobotState>& states = context.first->states;
  const std::uint64_t frame_base =
      kLaterSessionFrameBase + kLaterSessionFrameStride * static_cast<std::uint64_t>(context.index);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Status in_time = context.deadline.Check(key + " frame " + std::to_string(i + 1) + " of " +
                                                  std::to_string(states.size()));
    if (!in_time.ok()) return in_time;
    const std::uint64_t frame_index =
        frame_base + static_cast<std::uint64_t>(states[i].frame_index);
    const Pose X_MB =
        NoisySlamPose(out.map_frame.ToMap(states[i].X_WB), noise, spec.seed, frame_index);
    if (Status mapped = frame_mapper.Map(states[i], X_MB, lighting, frame_index); !mapped.ok())
      return Status::Error(key + ": " + mapped.message());
    if (context.progress)
      context.progress(session.name, static_cast<int>(i + 1), static_cast<int>(states.size()));
  }
  if (Status saved = out.mapper->Save(context.map_path); !saved.ok()) return saved;
  result.frames = static_cast<int>(states.size());
  result.summary = out.mapper->Summary();
  result.object_updates = out.mapper->earlier_object_updates();
  result.object_map = out.mapper->object_map();
  result.sightings = std::move(out.sightings);
  result.capture_ms = out.capture_ms;
  result.points_ms = out.points_ms;
  result.objects_ms = out.objects_ms;
  return result;
}

}  // namespace vireloc::sim
