#include "sim/world/generator/scene_generator.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "sim/world/generator/kind_layouts.hpp"
#include "sim/world/generator/reachable_area.hpp"
#include "sim/world/generator/scene_yaml_writer.hpp"

namespace vireloc::sim {
namespace {

constexpr double kReachCell_m = 0.1;
// A free patch smaller than this (of disc centres) is a gap between chairs, not a place.
constexpr double kMinPocket_m2 = 0.1;
// Only objects this close to a pocket are taken out to open it.
constexpr double kPocketReach_m = 2.0;

KindProfile ProfileOf(SceneKind kind) {
  switch (kind) {
    case SceneKind::kOffice:
      return OfficeProfile();
    case SceneKind::kLab:
      return LabProfile();
    case SceneKind::kWarehouse:
      return WarehouseProfile();
  }
  return OfficeProfile();
}

// Sun and ambient as the shipped indoor scenes have them (the sun lights through the
// "windows" every indoor scene is assumed to have); the warehouse is dimmer.
void SetDaylight(SceneKind kind, SceneDescription& scene) {
  const bool hall = kind == SceneKind::kWarehouse;
  scene.ambient_rgb = Eigen::Vector3f::Constant(hall ? 0.32f : 0.42f);
  scene.sun.elevation_deg = 40.0;
  scene.sun.azimuth_deg = 120.0;
  scene.sun.intensity = hall ? 0.35 : 0.45;
}

Eigen::Vector2d HallSize(const SceneGeneratorOptions& options, const KindProfile& profile,
                         SeededRandom& rng) {
  if (options.size_m) return *options.size_m;
  return Eigen::Vector2d(
      rng.UniformStep(profile.typical_min_m.x(), profile.typical_max_m.x(), 1.0),
      rng.UniformStep(profile.typical_min_m.y(), profile.typical_max_m.y(), 1.0));
}

// Takes out the objects that wall in free floor the origin cannot reach, nearest first,
// until every pocket larger than kMinPocket_m2 is open or none can be opened.
ReachReport OpenPockets(LayoutCanvas& canvas, double radius_m, int* removed,
                        std::vector<std::string>& notes) {
  const std::vector<Eigen::Vector2d>& floor = canvas.scene().floors.front().polygon_m;
  for (int round = 0;; ++round) {
    const ReachReport report =
        MeasureReach(RasterizeFreeCells(floor, canvas.ObstacleBoxes(), radius_m, kReachCell_m),
                     Eigen::Vector2d::Zero());
    if (report.pockets.empty() || report.pockets.front().area_m2 < kMinPocket_m2 || round >= 40) {
      return report;
    }
    const FreePocket& pocket = report.pockets.front();
    std::optional<std::size_t> nearest;
    double nearest_m = kPocketReach_m;
    for (std::size_t i = 0; i < canvas.object_boxes().size(); ++i) {
      if (!canvas.scene().objects[i].obstacle) continue;
      const double distance_m = canvas.object_boxes()[i].FootprintDistance(pocket.center_m);
      if (distance_m < nearest_m) {
        nearest_m = distance_m;
        nearest = i;
      }
    }
    if (!nearest) {
      char text[160];
      std::snprintf(text, sizeof(text),
                    "a free pocket of %.1f m2 at (%.1f, %.1f) stays unreachable", pocket.area_m2,
                    pocket.center_m.x(), pocket.center_m.y());
      notes.push_back(text);
      return report;
    }
    canvas.RemoveObject(*nearest);
    ++*removed;
  }
}

std::string Describe(SceneKind kind, const LayoutCanvas& canvas, const LayoutContext& ctx,
                     const PosterStats& posters, double per_10m) {
  const Eigen::Vector2d size = 2.0 * canvas.half_size_m();
  std::ostringstream text;
  text << "Generated " << ToString(kind) << ", " << FormatSceneNumber(size.x()) << " x "
       << FormatSceneNumber(size.y()) << " m, " << FormatSceneNumber(canvas.ceiling_m())
       << " m ceiling:";
  for (const std::string& part : ctx.summary) text << " " << part << ",";
  text << " " << canvas.scene().objects.size() << " objects, " << posters.hung << " posters ("
       << FormatSceneNumber(per_10m) << " per 10 m of wall), " << canvas.scene().lamps.size()
       << " ceiling lamps in two groups.";
  return text.str();
}

}  // namespace

const char* ToString(SceneKind kind) {
  switch (kind) {
    case SceneKind::kOffice:
      return "office";
    case SceneKind::kLab:
      return "lab";
    case SceneKind::kWarehouse:
      return "warehouse";
  }
  return "?";
}

Result<SceneKind> ParseSceneKind(const std::string& text) {
  for (const SceneKind kind : {SceneKind::kOffice, SceneKind::kLab, SceneKind::kWarehouse}) {
    if (text == ToString(kind)) return kind;
  }
  return Status::Error("--kind " + text + ": must be office, lab or warehouse");
}

Status ValidateSceneGeneratorOptions(const SceneGeneratorOptions& options) {
  if (options.posters_per_10m) {
    const double d = *options.posters_per_10m;
    if (!std::isfinite(d) || d < 0.0 || d > kMaxPostersPer10m) {
      return Status::Error("--poster-density " + FormatSceneNumber(d) + ": must be in [0, " +
                           FormatSceneNumber(kMaxPostersPer10m) + "] posters per 10 m of wall");
    }
  }
  if (options.size_m) {
    const KindProfile profile = ProfileOf(options.kind);
    const Eigen::Vector2d& size = *options.size_m;
    const std::string given =
        "--size " + FormatSceneNumber(size.x()) + "x" + FormatSceneNumber(size.y());
    const auto range = [](const Eigen::Vector2d& v) {
      return FormatSceneNumber(v.x()) + " x " + FormatSceneNumber(v.y()) + " m";
    };
    if (!size.allFinite() || (size.array() < profile.min_size_m.array()).any() ||
        (size.array() > profile.max_size_m.array()).any()) {
      return Status::Error(given + ": a generated " + ToString(options.kind) + " must be from " +
                           range(profile.min_size_m) + " to " + range(profile.max_size_m) +
                           " (W along x, H along y)");
    }
  }
  if (!(options.robot_radius_m > 0.0 && options.robot_radius_m < 1.0)) {
    return Status::Error("robot_radius_m " + FormatSceneNumber(options.robot_radius_m) +
                         ": must be in (0, 1)");
  }
  return Status::Ok();
}

Result<GeneratedScene> GenerateScene(const SceneGeneratorOptions& options) {
  auto catalog = ModelCatalog::Load(options.furniture_dir);
  if (!catalog) return catalog.status();
  return GenerateScene(options, *catalog);
}

Result<GeneratedScene> GenerateScene(const SceneGeneratorOptions& options,
                                     const ModelCatalog& catalog) {
  if (Status s = ValidateSceneGeneratorOptions(options); !s.ok()) return s;
  const KindProfile profile = ProfileOf(options.kind);
  // Each part draws from its own stream, so the poster density changes the posters only.
  SeededRandom root(options.seed);
  SeededRandom size_rng = root.Fork(1), surface_rng = root.Fork(2), layout_rng = root.Fork(3),
               poster_rng = root.Fork(4);
  const Eigen::Vector2d size = HallSize(options, profile, size_rng);
  const double ceiling_m = size_rng.UniformStep(profile.min_ceiling_m, profile.max_ceiling_m, 0.1);
  LayoutCanvas canvas(size, RoundToMillimetre(ceiling_m), "floor", "ceiling");
  SceneDescription& scene = canvas.scene();
  scene.name =
      std::string("generated_") + ToString(options.kind) + "_" + std::to_string(options.seed);
  SetDaylight(options.kind, scene);
  AddVariedMaterial(scene, "floor", profile.floor, surface_rng);
  AddVariedMaterial(scene, "ceiling", profile.ceiling, surface_rng);
  AddVariedMaterial(scene, "wall", profile.wall, surface_rng);
  const std::vector<std::string> photos = AddPhotoMaterials(scene);
  canvas.AddOuterWalls(profile.wall_thickness_m, "wall");
  // scenes/README.md: `--pose 0,0,0` is always a valid place to stand.
  canvas.KeepClear(Eigen::Vector2d::Zero(), Eigen::Vector2d(1.4, 1.4));
  GeneratedScene result;
  LayoutContext ctx{canvas, catalog, layout_rng, result.notes, {}};
  if (Status s = profile.lay_out(ctx); !s.ok()) {
    return Status::Error(std::string("generating a ") + ToString(options.kind) + ": " +
                         s.message());
  }
  const ReachReport reach =
      OpenPockets(canvas, options.robot_radius_m, &result.removed_for_reach, result.notes);
  if (!reach.start_free) {
    return Status::Error("generated layout leaves no room at the origin (a generator bug)");
  }
  result.reachable_share = reach.reachable_share();
  const double per_10m = options.posters_per_10m.value_or(kDefaultPostersPer10m);
  result.posters = HangPosters(canvas, photos, per_10m, poster_rng);
  if (result.posters.hung < result.posters.wanted) {
    result.notes.push_back("hung " + std::to_string(result.posters.hung) + " of " +
                           std::to_string(result.posters.wanted) + " posters: the walls are full");
  }
  AddLampGrid(canvas, profile.lamps);
  DropUnusedMaterials(scene);
  scene.description = Describe(options.kind, canvas, ctx, result.posters, per_10m);
  std::set<std::string> used;
  for (const PlacedObject& object : scene.objects) used.insert(object.asset);
  for (const std::string& reference : used) {
    result.credits.push_back(reference + ": " + catalog.Credit(reference));
  }
  result.description = scene;
  return result;
}

std::string GenerateCommand(const SceneGeneratorOptions& options) {
  std::string command = std::string("vireloc scene generate --kind ") + ToString(options.kind) +
                        " --seed " + std::to_string(options.seed);
  if (options.posters_per_10m)
    command += " --poster-density " + FormatSceneNumber(*options.posters_per_10m);
  if (options.size_m) {
    command += " --size " + FormatSceneNumber(options.size_m->x()) + "x" +
               FormatSceneNumber(options.size_m->y());
  }
  return command;
}

std::string GeneratedSceneYaml(const GeneratedScene& scene, const SceneGeneratorOptions& options) {
  std::vector<std::string> header = {
      "Generated by `" + GenerateCommand(options) +
          "`: run it again rather than editing this file.",
      "Models from the SweetHome3D catalogs in " + options.furniture_dir +
          ", posters from the KDE wallpapers (scenes/ASSETS.md).",
  };
  char reach[96];
  std::snprintf(reach, sizeof(reach),
                "Free space reachable from the origin: %.1f %% (robot radius %.2f m).",
                100.0 * scene.reachable_share, options.robot_radius_m);
  header.push_back(reach);
  for (const std::string& note : scene.notes) header.push_back("Note: " + note);
  header.push_back("Models (the CC BY packs ask for their authors to be named):");
  for (const std::string& credit : scene.credits) header.push_back("  " + credit);
  return SceneYaml(scene.description, header);
}

}  // namespace vireloc::sim
