// Seeded procedural scenes nobody tuned the add-on for: an office, a lab or a warehouse
// laid out from a seed, furnished from the whole SweetHome3D catalog, with plain walls
// and as many posters as a density asks (the shipped scenes are poster-rich; real
// buildings are not). `vireloc scene generate` writes what this returns.
//
// Every generated scene holds what the shipped scenes promise (scenes/README.md): the
// origin is free for a robot to stand, the free space is one piece a coverage planner
// can visit from there, no object overlaps a wall or another object, lamps come in two
// switch groups. The same options give the same scene, byte for byte; the layout does
// not depend on the poster density, so a density study varies the posters only.
//
// Reads the furniture catalogs (not the meshes); loading the scene is the World's job.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/world/generator/model_catalog.hpp"
#include "sim/world/generator/poster_hanging.hpp"
#include "sim/world/scene_description.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

enum class SceneKind { kOffice, kLab, kWarehouse };

const char* ToString(SceneKind kind);
// "office", "lab" or "warehouse"; an error lists them.
Result<SceneKind> ParseSceneKind(const std::string& text);

// Realistic: a poster or two on a 20 m wall.
constexpr double kDefaultPostersPer10m = 0.75;
constexpr double kMaxPostersPer10m = 20.0;

struct SceneGeneratorOptions {
  SceneKind kind = SceneKind::kOffice;
  std::uint64_t seed = 1;
  // Posters per 10 m of usable wall face; unset: kDefaultPostersPer10m.
  std::optional<double> posters_per_10m;
  // The hall's extent along x and y, metres; unset: drawn from the kind's typical sizes.
  std::optional<Eigen::Vector2d> size_m;
  std::string furniture_dir = "/usr/share/sweethome3d/furniture";
  // The robot whose reach the free space is checked for (FreeSpace's disc).
  double robot_radius_m = 0.3;
};

// Bad options: the message names the option (as the CLI spells it), the value and the
// rule, e.g. "--size 5x4: an office needs at least 14 x 10 m".
Status ValidateSceneGeneratorOptions(const SceneGeneratorOptions& options);

struct GeneratedScene {
  SceneDescription description;
  PosterStats posters;
  double reachable_share = 0.0;  // of the free space (robot_radius_m), from the origin
  int removed_for_reach = 0;     // objects taken out because they walled in free floor
  std::vector<std::string> notes;
  std::vector<std::string> credits;  // "<pack>#<key>: Name by Creator, license", per model used
};

// Lays the scene out. Errors: invalid options, no furniture catalog, a role the layout
// needs (desk, chair, pallet ...) the catalog cannot fill.
Result<GeneratedScene> GenerateScene(const SceneGeneratorOptions& options);
// The same with a catalog loaded once (tests generate many scenes).
Result<GeneratedScene> GenerateScene(const SceneGeneratorOptions& options,
                                     const ModelCatalog& catalog);

// The command that generates these options' scene (no --out: where it is written does
// not change it), e.g. "vireloc scene generate --kind lab --seed 4 --poster-density 0".
std::string GenerateCommand(const SceneGeneratorOptions& options);
// The scene file: a header naming GenerateCommand(options), then the scene.
std::string GeneratedSceneYaml(const GeneratedScene& scene, const SceneGeneratorOptions& options);

}  // namespace vireloc::sim
