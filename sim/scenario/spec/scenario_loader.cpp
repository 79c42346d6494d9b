#include "sim/scenario/spec/scenario_loader.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/common/strict_yaml.hpp"
#include "sim/localizer/localizer_options_yaml.hpp"
#include "sim/scenario/evaluation/scenario_metrics.hpp"
#include "vireloc/units.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kLightingPresets = {"day", "evening", "night_lamps", "dark"};

std::string ResolveExistingFile(StrictYaml& map, const std::string& key, const fs::path& base_dir) {
  const std::string given = map.Text(key);
  const fs::path resolved = fs::path(given).is_absolute() ? fs::path(given) : base_dir / given;
  std::error_code error;
  if (!fs::is_regular_file(resolved, error)) {
    map.Fail(key, "file not found (looked for " + resolved.lexically_normal().string() + ")");
  }
  return resolved.lexically_normal().string();
}

Eigen::Vector2d ReadPoint2(const YAML::Node& node, const std::string& file,
                           const std::string& key_path) {
  if (!node.IsSequence() || node.size() != 2) {
    throw YamlError(file + ": " + key_path + " = " + DescribeYaml(node) +
                    ": must be a point [x_m, y_m]");
  }
  return {ReadNumber(node[0], file, key_path + "[0]"), ReadNumber(node[1], file, key_path + "[1]")};
}

// `lighting: dark` or `lighting: {preset: dark, exposure: 2, sun_elevation_deg: 30,
// sun_azimuth_deg: 90, ambient: 0.1, lamps: {aisle: true}}`. Ranges and lamp groups
// are checked against the scene by the world (World::CheckLighting) when the run starts.
LightingSpec ReadLighting(StrictYaml& parent, const std::string& key) {
  LightingSpec lighting;
  if (!parent.Has(key)) return lighting;
  const YAML::Node node = parent.Node(key);
  const auto preset = [](StrictYaml& map, const std::string& preset_key) {
    const std::string name = map.Choice(preset_key, "day", kLightingPresets);
    return LightingPresetFromName(name).value();
  };
  if (node.IsScalar()) {
    lighting.preset = preset(parent, key);
    return lighting;
  }
  StrictYaml map(node, parent.file(), parent.KeyPath(key));
  lighting.preset = preset(map, "preset");
  const auto read = [&map](const char* name, double low, double high, std::optional<double>* out) {
    if (!map.Has(name)) return;
    const double value = map.Number(name);
    char rule[64];
    std::snprintf(rule, sizeof(rule), "must be in [%g, %g]", low, high);
    map.Check(value >= low && value <= high, name, rule);
    *out = value;
  };
  read("sun_elevation_deg", -90.0, 90.0, &lighting.sun_elevation_deg);
  read("sun_azimuth_deg", -360.0, 360.0, &lighting.sun_azimuth_deg);
  read("ambient", 0.0, 2.0, &lighting.ambient);
  read("exposure", 1e-6, 16.0, &lighting.exposure);
  if (map.Has("lamps")) {
    StrictYaml lamps = map.Child("lamps");
    for (const auto& entry : map.Node("lamps")) {
      bool on = false;
      on = lamps.FlagOr(entry.first.Scalar(), on);
      lighting.lamp_groups[entry.first.Scalar()] = on;
    }
    lamps.Finish();
  }
  map.Finish();
  return lighting;
}

PathSpec ReadPath(StrictYaml& mapping, const fs::path& base_dir) {
  PathSpec path;
  const YAML::Node node = mapping.Node("path");
  const std::string key_path = mapping.KeyPath("path");
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      path.waypoints_W.push_back(
          ReadPoint2(node[i], mapping.file(), key_path + "[" + std::to_string(i) + "]"));
    }
    if (path.waypoints_W.size() < 2) mapping.Fail("path", "needs at least 2 waypoints");
    return path;
  }
  StrictYaml map(node, mapping.file(), key_path);
  const std::string planner = map.Choice("planner", "", {"coverage", "lane", "keypoints"});
  if (planner == "coverage") path.source = PathSpec::Source::kCoverage;
  if (planner == "lane") path.source = PathSpec::Source::kLane;
  if (planner == "keypoints") path.source = PathSpec::Source::kKeypoints;
  if (map.Has("start"))
    path.start_W = ReadPoint2(map.Node("start"), map.file(), map.KeyPath("start"));
  if (map.Has("goal")) path.goal_W = ReadPoint2(map.Node("goal"), map.file(), map.KeyPath("goal"));
  if (path.source == PathSpec::Source::kLane && (!path.start_W || !path.goal_W)) {
    map.Fail("planner", "the lane planner needs `start` and `goal`");
  }
  if (path.source == PathSpec::Source::kKeypoints) {
    path.keypoints_file = ResolveExistingFile(map, "keypoints_file", base_dir);
  }
  path.spacing_m = map.NumberOr("spacing_m", path.spacing_m);
  map.Check(path.spacing_m >= 0.2 && path.spacing_m <= 20.0, "spacing_m", "must be in [0.2, 20]");
  path.inflation_m = map.NumberOr("inflation_m", path.inflation_m);
  map.Check(path.inflation_m >= 0.0 && path.inflation_m <= 3.0, "inflation_m", "must be in [0, 3]");
  path.spin_every_m = map.NumberOr("spin_every_m", path.spin_every_m);
  map.Check(path.spin_every_m == 0.0 || (path.spin_every_m >= 1.0 && path.spin_every_m <= 1000.0),
            "spin_every_m", "must be 0 (no spins) or in [1, 1000]");
  map.Finish();
  return path;
}

MappingSpec ReadMapping(StrictYaml& root, const fs::path& base_dir) {
  StrictYaml map = root.Child("mapping");
  MappingSpec mapping;
  mapping.path = ReadPath(map, base_dir);
  mapping.speed_mps = map.NumberOr("speed_mps", mapping.speed_mps);
  map.Check(mapping.speed_mps > 0.0 && mapping.speed_mps <= 5.0, "speed_mps", "must be in (0, 5]");
  mapping.frame_rate_hz = map.NumberOr("frame_rate_hz", mapping.frame_rate_hz);
  map.Check(mapping.frame_rate_hz > 0.0 && mapping.frame_rate_hz <= 60.0, "frame_rate_hz",
            "must be in (0, 60]");
  mapping.lighting = ReadLighting(map, "lighting");
  mapping.slam_noise_m = map.NumberOr("slam_noise_m", mapping.slam_noise_m);
  map.Check(mapping.slam_noise_m >= 0.0 && mapping.slam_noise_m <= 1.0, "slam_noise_m",
            "must be in [0, 1]");
  mapping.slam_noise_deg = map.NumberOr("slam_noise_deg", mapping.slam_noise_deg);
  map.Check(mapping.slam_noise_deg >= 0.0 && mapping.slam_noise_deg <= 10.0, "slam_noise_deg",
            "must be in [0, 10]");
  SlamDriftOptions& drift = mapping.slam_drift;
  drift.drift_m_per_m = map.NumberOr("slam_drift_m_per_m", drift.drift_m_per_m);
  map.Check(drift.drift_m_per_m >= 0.0 && drift.drift_m_per_m <= 0.5, "slam_drift_m_per_m",
            "must be in [0, 0.5]");
  drift.drift_deg_per_m = map.NumberOr("slam_drift_deg_per_m", drift.drift_deg_per_m);
  map.Check(drift.drift_deg_per_m >= 0.0 && drift.drift_deg_per_m <= 5.0, "slam_drift_deg_per_m",
            "must be in [0, 5]");
  drift.loop_closure_radius_m =
      map.NumberOr("slam_loop_closure_radius_m", drift.loop_closure_radius_m);
  map.Check(drift.loop_closure_radius_m >= 0.0 && drift.loop_closure_radius_m <= 50.0,
            "slam_loop_closure_radius_m", "must be in [0, 50] (0: no loop closures)");
  map.Finish();
  return mapping;
}

SceneChange ReadSceneChange(const YAML::Node& node, const std::string& file,
                            const std::string& key_path) {
  StrictYaml map(node, file, key_path);
  SceneChange change;
  change.label = map.Text("label");
  change.fraction = map.NumberOr("fraction", change.fraction);
  map.Check(change.fraction > 0.0 && change.fraction <= 1.0, "fraction", "must be in (0, 1]");
  const std::string action = map.Choice("action", "", {"remove", "move"});
  change.action = action == "move" ? SceneChange::Action::kMove : SceneChange::Action::kRemove;
  if (change.action == SceneChange::Action::kMove) {
    change.move_m = ReadPoint2(map.Node("move_m"), file, map.KeyPath("move_m"));
  }
  map.Finish();
  return change;
}

std::vector<SceneChange> ReadSceneChanges(StrictYaml& map) {
  std::vector<SceneChange> changes;
  if (!map.Has("scene_changes")) return changes;
  const YAML::Node list = map.Node("scene_changes");
  if (!list.IsSequence()) map.Fail("scene_changes", "must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    changes.push_back(ReadSceneChange(
        list[i], map.file(), map.KeyPath("scene_changes") + "[" + std::to_string(i) + "]"));
  }
  return changes;
}

// `sessions: [{name: evening, lighting: evening, scene_changes: [...]}, ...]`.
std::vector<LaterSessionSpec> ReadSessions(StrictYaml& root) {
  std::vector<LaterSessionSpec> sessions;
  if (!root.Has("sessions")) return sessions;
  const YAML::Node list = root.Node("sessions");
  if (!list.IsSequence() || list.size() == 0) root.Fail("sessions", "must be a non-empty list");
  if (list.size() > 20) root.Fail("sessions", "at most 20 later sessions");
  for (std::size_t i = 0; i < list.size(); ++i) {
    StrictYaml map(list[i], root.file(), root.KeyPath("sessions") + "[" + std::to_string(i) + "]");
    LaterSessionSpec session;
    session.name = map.TextOr("name", "session " + std::to_string(i + 2));
    if (map.Has("lighting")) session.lighting = ReadLighting(map, "lighting");
    session.scene_changes = ReadSceneChanges(map);
    map.Finish();
    sessions.push_back(std::move(session));
  }
  return sessions;
}

RelocalizationSpec ReadRelocalization(StrictYaml& root) {
  StrictYaml map = root.Child("relocalization");
  RelocalizationSpec reloc;
  if (map.Has("offset_m") == map.Has("kidnap")) {
    throw YamlError(map.file() + ": " + map.KeyPath("offset_m") +
                    ": exactly one of `offset_m` and `kidnap` must be given");
  }
  if (map.Has("offset_m")) {
    reloc.offset_m = map.Number("offset_m");
    map.Check(std::abs(*reloc.offset_m) <= 20.0, "offset_m", "must be in [-20, 20]");
    reloc.heading_offset_deg = map.NumberOr("heading_offset_deg", reloc.heading_offset_deg);
    map.Check(std::abs(reloc.heading_offset_deg) <= 180.0, "heading_offset_deg",
              "must be in [-180, 180]");
  } else {
    StrictYaml kidnap = map.Child("kidnap");
    int count = 0;
    if (!kidnap.Has("count")) kidnap.Node("count");
    count = kidnap.IntegerOr("count", count);
    kidnap.Check(count >= 1 && count <= 10000, "count", "must be in [1, 10000]");
    reloc.kidnap_count = count;
    reloc.kidnap_clearance_m = kidnap.NumberOr("clearance_m", reloc.kidnap_clearance_m);
    kidnap.Check(reloc.kidnap_clearance_m >= 0.0 && reloc.kidnap_clearance_m <= 5.0, "clearance_m",
                 "must be in [0, 5]");
    if (kidnap.Has("max_path_distance_m")) {
      reloc.kidnap_max_path_distance_m = kidnap.Number("max_path_distance_m");
      kidnap.Check(
          *reloc.kidnap_max_path_distance_m > 0.0 && *reloc.kidnap_max_path_distance_m <= 1000.0,
          "max_path_distance_m", "must be in (0, 1000]");
    }
    kidnap.Finish();
  }
  reloc.attempts = map.IntegerOr("attempts", reloc.attempts);
  map.Check(reloc.attempts >= 1 && reloc.attempts <= 10000, "attempts", "must be in [1, 10000]");
  if (map.Has("views")) {
    StrictYaml views = map.Child("views");
    reloc.view_count = views.IntegerOr("count", reloc.view_count, 1, 12);
    reloc.view_turn_deg = views.NumberOr("turn_deg", reloc.view_turn_deg, -180.0, 180.0);
    views.Finish();
  }
  reloc.lighting = ReadLighting(map, "lighting");
  reloc.scene_changes = ReadSceneChanges(map);
  map.Finish();
  return reloc;
}

void ReadLocalizer2D(StrictYaml& map, PrimaryLocalizerSpec* localizer) {
  ReadGridLocalizerKeys(map, &localizer->grid);
  localizer->grid_resolution_m =
      map.NumberOr("grid_resolution_m", localizer->grid_resolution_m, 0.01, 1.0);
}

// `primary_localizer: {type: 3d, voxel_sizes_m: [4, 2, 1], min_inlier_ratio: 0.6, ...}`.
void ReadLocalizer3D(StrictYaml& map, PrimaryLocalizerSpec::Ndt* ndt) {
  ReadNdtLocalizerKeys(map, ndt);
  ndt->map_voxel_size_m = map.NumberOr("map_voxel_size_m", ndt->map_voxel_size_m, 0.05, 2.0);
}

// Keys of the other type are errors too: a 2d window in a 3d scenario would be ignored.
// (A key both types have, max_point_range_m, belongs to the type given.)
void RejectKeysOfOtherType(StrictYaml& map, const std::vector<std::string>& other,
                           const std::vector<std::string>& own, const std::string& other_type) {
  for (const std::string& key : other) {
    const bool shared = std::find(own.begin(), own.end(), key) != own.end();
    if (!shared && map.Has(key)) map.Fail(key, "only for primary_localizer.type " + other_type);
  }
}

PrimaryLocalizerSpec ReadLocalizer(StrictYaml& root) {
  PrimaryLocalizerSpec localizer;
  if (!root.Has("primary_localizer")) return localizer;
  StrictYaml map = root.Child("primary_localizer");
  localizer.kind =
      map.Choice("type", "2d", {"2d", "3d"}) == "3d" ? LocalizerKind::k3D : LocalizerKind::k2D;
  std::vector<std::string> grid_keys = kGridLocalizerKeys, ndt_keys = kNdtLocalizerKeys;
  grid_keys.push_back("grid_resolution_m");
  ndt_keys.push_back("map_voxel_size_m");
  if (localizer.kind == LocalizerKind::k2D) {
    RejectKeysOfOtherType(map, ndt_keys, grid_keys, "3d");
    ReadLocalizer2D(map, &localizer);
  } else {
    RejectKeysOfOtherType(map, grid_keys, ndt_keys, "2d");
    ReadLocalizer3D(map, &localizer.ndt);
  }
  map.Finish();
  return localizer;
}

// `detector.confusion: [{labels: [desk, table], rate: 0.08}, ...]`: replaces the
// default groups (an empty list: no confusion at all).
std::vector<ConfusionGroup> ReadConfusionGroups(StrictYaml& map) {
  std::vector<ConfusionGroup> groups;
  const std::vector<YAML::Node> items = map.Sequence("confusion");
  for (std::size_t i = 0; i < items.size(); ++i) {
    StrictYaml item(items[i], map.file(), map.KeyPath("confusion") + "[" + std::to_string(i) + "]");
    item.AllowOnly({"labels", "rate"});
    ConfusionGroup group;
    const std::string rule = "must be a list of at least two distinct labels";
    const YAML::Node labels = item.Node("labels");
    if (!labels.IsSequence() || labels.size() < 2) item.Fail("labels", rule);
    for (const YAML::Node& label : labels) {
      if (!label.IsScalar() || label.Scalar().empty()) item.Fail("labels", rule);
      group.labels.push_back(label.Scalar());
    }
    if (std::set<std::string>(group.labels.begin(), group.labels.end()).size() !=
        group.labels.size())
      item.Fail("labels", rule);
    group.rate = item.Number("rate", 0.0, 0.5);
    item.Finish();
    groups.push_back(std::move(group));
  }
  return groups;
}

// `detector: {box_noise_px: 1.5, miss_rate: 0.03, ...}`: the simulated detector's own
// options, checked by its own Validate.
SimulatedDetectorOptions ReadDetector(StrictYaml& root) {
  SimulatedDetectorOptions detector;
  if (!root.Has("detector")) return detector;
  StrictYaml map = root.Child("detector");
  detector.box_noise_px = map.NumberOr("box_noise_px", detector.box_noise_px);
  detector.box_noise_fraction = map.NumberOr("box_noise_fraction", detector.box_noise_fraction);
  detector.miss_rate = map.NumberOr("miss_rate", detector.miss_rate);
  detector.false_positive_rate = map.NumberOr("false_positive_rate", detector.false_positive_rate);
  detector.random_false_positive_share =
      map.NumberOr("random_false_positive_share", detector.random_false_positive_share);
  detector.min_visible_px = map.NumberOr("min_visible_px", detector.min_visible_px);
  detector.miss_start_distance_m =
      map.NumberOr("miss_start_distance_m", detector.miss_start_distance_m);
  detector.miss_per_m = map.NumberOr("miss_per_m", detector.miss_per_m);
  if (map.Has("confusion")) detector.confusion = ReadConfusionGroups(map);
  detector.confusion_scale = map.NumberOr("confusion_scale", detector.confusion_scale);
  map.Finish();
  if (Status valid = Validate(detector); !valid.ok()) {
    // Validate names the struct ("SimulatedDetectorOptions.miss_rate = ..."); the file
    // names the key.
    const std::string prefix = "SimulatedDetectorOptions.";
    const std::string& message = valid.message();
    throw YamlError(map.file() + ": detector." +
                    (message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message));
  }
  return detector;
}

// The SDK's options from the top-level switches, the features and the primary
// localizer (whose search window is what the Relocalizer's guesses must fall in).
void ReadSdkOptions(StrictYaml& root, const fs::path& base_dir, ScenarioSpec* spec) {
  MapperOptions& mapper = spec->mapper;
  RelocalizerOptions& relocalizer = spec->relocalizer;
  mapper.map_points = relocalizer.use_points = spec->features != FeatureMode::kObjects;
  mapper.map_objects = relocalizer.use_objects = spec->features != FeatureMode::kPoints;
  relocalizer.top_k = root.IntegerOr("top_k", relocalizer.top_k, 1, 100);
  relocalizer.points.top_k = relocalizer.top_k;  // each camera's list, before the merge
  const bool upright = root.FlagOr("upright_objects", true);
  const bool on_floor = root.FlagOr("objects_on_floor", true) && upright;
  mapper.objects.upright_objects = upright;
  mapper.objects.objects_on_floor = relocalizer.objects.objects_on_floor = on_floor;
  mapper.wall_prior.enabled = root.FlagOr("align_objects_to_walls", true);
  relocalizer.objects.planar_base = root.FlagOr("planar_base", true);
  relocalizer.object_trust_score =
      root.NumberOr("object_trust_score", relocalizer.object_trust_score, 0.0, 1.0);
  // Map points while mapping and metric point guesses from them (MetricPointOptions).
  mapper.triangulation.enabled = relocalizer.metric_points.enabled =
      root.FlagOr("metric_point_guesses", true);
  relocalizer.metric_points.resection = root.FlagOr("metric_resection", false);
  // The LiDAR stage's accepts checked against the images (VisualCheckOptions): on, off,
  // or strict (a pose no camera has evidence for is refused too).
  const std::string check = root.Choice("visual_check", "on", {"on", "off", "strict"});
  relocalizer.visual_check.enabled = check != "off";
  relocalizer.visual_check.refuse_unverified = check == "strict";
  // The credibility of each guess (CredibilityOptions): whether it orders the guesses,
  // and a fitted model file in place of the SDK's default.
  if (root.Has("credibility")) {
    StrictYaml credibility = root.Child("credibility");
    relocalizer.credibility.order_guesses =
        credibility.FlagOr("order", relocalizer.credibility.order_guesses);
    if (credibility.Has("model")) {
      const std::string model_file = ResolveExistingFile(credibility, "model", base_dir);
      auto model = LoadCredibilityModel(model_file);
      if (!model.ok()) credibility.Fail("model", model.message());
      relocalizer.credibility.model = *model;
    }
    credibility.Finish();
  }
  const PrimaryLocalizerSpec& localizer = spec->primary_localizer;
  // NDT has no angular window of its own: the 2D one's angle stands.
  relocalizer.window.distance_m = localizer.kind == LocalizerKind::k3D
                                      ? localizer.ndt.max_correction_m
                                      : localizer.grid.search.linear_window_m;
  relocalizer.window.angle_deg = RadToDeg(localizer.grid.search.angular_window_rad);
}

std::vector<ThresholdSpec> ReadThresholds(StrictYaml& root) {
  std::vector<ThresholdSpec> thresholds;
  if (!root.Has("thresholds")) return thresholds;
  const YAML::Node list = root.Node("thresholds");
  if (!list.IsSequence()) root.Fail("thresholds", "must be a list of {metric, comparator, limit}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    StrictYaml map(list[i], root.file(), "thresholds[" + std::to_string(i) + "]");
    ThresholdSpec threshold;
    threshold.metric = map.Text("metric");
    if (!IsThresholdMetric(threshold.metric)) {
      std::string names;
      for (const std::string& name : ThresholdMetricNames())
        names += (names.empty() ? "" : ", ") + name;
      map.Fail("metric", "must be one of " + names);
    }
    threshold.comparator = map.Text("comparator");
    map.Check(IsComparator(threshold.comparator), "comparator", "must be one of <, <=, >, >=");
    threshold.limit = map.Number("limit");
    threshold.expected_failure = map.TextOr("expected_failure", "");
    map.Check(!map.Has("expected_failure") || !threshold.expected_failure.empty(),
              "expected_failure", "must say why the threshold is expected to fail");
    map.Finish();
    thresholds.push_back(threshold);
  }
  return thresholds;
}

ScenarioSpec ReadScenario(const YAML::Node& root_node, const std::string& file) {
  const fs::path base_dir = fs::path(file).parent_path();
  StrictYaml root(root_node, file, "");
  ScenarioSpec spec;
  spec.file = file;
  spec.name = fs::path(file).stem().string();
  spec.name = root.TextOr("name", spec.name);
  spec.scene_file = ResolveExistingFile(root, "scene", base_dir);
  spec.rig_file = ResolveExistingFile(root, "rig", base_dir);
  if (root.Has("seed")) {
    const YAML::Node seed = root.Node("seed");
    unsigned long long value = 0;
    if (!seed.IsScalar() || !YAML::convert<unsigned long long>::decode(seed, value)) {
      root.Fail("seed", "must be a non-negative integer");
    }
    spec.seed = value;
  }
  for (const YAML::Node& item : root.Sequence("seeds")) {
    unsigned long long value = 0;
    if (!item.IsScalar() || item.Tag() == "!" ||
        !YAML::convert<unsigned long long>::decode(item, value)) {
      root.Fail("seeds", "must be a list of non-negative integers");
    }
    if (std::find(spec.seeds.begin(), spec.seeds.end(), value) != spec.seeds.end()) {
      root.Fail("seeds", "lists a seed twice");
    }
    spec.seeds.push_back(value);
  }
  const std::string features = root.Choice("features", "", {"points", "objects", "both"});
  spec.features = features == "points"    ? FeatureMode::kPoints
                  : features == "objects" ? FeatureMode::kObjects
                                          : FeatureMode::kBoth;
  spec.primary_localizer = ReadLocalizer(root);
  ReadSdkOptions(root, base_dir, &spec);
  spec.mapping = ReadMapping(root, base_dir);
  spec.sessions = ReadSessions(root);
  spec.relocalization = ReadRelocalization(root);
  spec.detector = ReadDetector(root);
  spec.thresholds = ReadThresholds(root);
  root.Finish();
  return spec;
}

// Sets `value` at the dotted `key_path` below `node`, creating maps on the way.
void ApplyOverride(YAML::Node node, const std::vector<std::string>& keys, std::size_t depth,
                   const YAML::Node& value, const std::string& file, const std::string& key_path) {
  if (!node.IsMap() && !node.IsNull()) {
    throw YamlError(file + ": --set " + key_path + ": `" + keys[depth - 1] + "` is not a mapping");
  }
  if (depth + 1 == keys.size()) {
    node[keys[depth]] = value;
    return;
  }
  YAML::Node child = node[keys[depth]];
  if (!child) node[keys[depth]] = YAML::Node(YAML::NodeType::Map);
  ApplyOverride(node[keys[depth]], keys, depth + 1, value, file, key_path);
}

}  // namespace

Result<ScenarioOverride> ParseOverride(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    return Status::Error("--set " + text + ": must be key.path=value");
  }
  return ScenarioOverride{text.substr(0, equals), text.substr(equals + 1)};
}

Result<ScenarioSpec> ParseScenario(const std::string& yaml_text, const std::string& file,
                                   const std::vector<ScenarioOverride>& overrides) {
  try {
    YAML::Node root = ParseYamlDocument(yaml_text, file);
    if (!root.IsMap()) return Status::Error(file + ": must be a YAML mapping (key: value lines)");
    for (const ScenarioOverride& item : overrides) {
      std::vector<std::string> keys;
      std::stringstream parts(item.key_path);
      for (std::string key; std::getline(parts, key, '.');) {
        if (key.empty())
          return Status::Error(file + ": --set " + item.key_path + ": empty key in path");
        keys.push_back(key);
      }
      YAML::Node value;
      try {
        value = YAML::Load(item.value);
      } catch (const YAML::Exception& error) {
        return Status::Error(file + ": --set " + item.key_path + " = " + item.value +
                             ": not a YAML value");
      }
      ApplyOverride(root, keys, 0, value, file, item.key_path);
    }
    return ReadScenario(root, file);
  } catch (const YamlError& error) {
    return Status::Error(error.what());
  } catch (const YAML::Exception& error) {
    return Status::Error(file + ": YAML syntax error at line " +
                         std::to_string(error.mark.line + 1) + ": " + error.msg);
  }
}

Result<ScenarioSpec> LoadScenario(const std::string& path,
                                  const std::vector<ScenarioOverride>& overrides) {
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path, overrides);
}

}  // namespace vireloc::sim
