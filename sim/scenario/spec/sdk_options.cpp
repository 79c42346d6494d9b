#include "sim/scenario/spec/sdk_options.hpp"

namespace vireloc::sim {

MapperOptions MapperOptionsFor(const ScenarioSpec& spec) {
  MapperOptions options;
  options.map_points = spec.features != FeatureMode::kObjects;
  options.map_objects = spec.features != FeatureMode::kPoints;
  options.objects.upright_objects = spec.upright_objects;
  options.objects.objects_on_floor = spec.objects_on_floor && spec.upright_objects;
  options.wall_prior.enabled = spec.align_objects_to_walls;
  return options;
}

RelocalizerOptions RelocalizerOptionsFor(const ScenarioSpec& spec) {
  RelocalizerOptions options;
  options.use_points = spec.features != FeatureMode::kObjects;
  options.use_objects = spec.features != FeatureMode::kPoints;
  options.top_k = spec.top_k;
  options.points.top_k = spec.top_k;
  options.object_trust_score = spec.object_trust_score;
  options.objects.planar_base = spec.planar_base;
  options.objects.objects_on_floor = spec.objects_on_floor && spec.upright_objects;
  const PrimaryLocalizerSpec& localizer = spec.primary_localizer;
  // The guesses the localizer converges from: its search window (NDT: its largest
  // correction; it has no angular window of its own, so the 2D one's angle stands).
  options.window.distance_m =
      localizer.kind == LocalizerKind::k3D ? localizer.ndt.max_correction_m : localizer.search_window_m;
  options.window.angle_deg = localizer.search_window_deg;
  return options;
}

}  // namespace vireloc::sim
