// `vireloc scene generate --kind office|lab|warehouse --seed N --out SCENE.yaml
// [--poster-density D] [--size WxH] [--furniture-dir DIR]`: lays out a seeded
// procedural scene (sim/world/generator/scene_generator.hpp) and writes it atomically.
// The scene path on stdout, a summary on stderr. Exit 0 written, 2 bad arguments (the
// message names the argument), 1 the generation or the write failed.
#include <cstdio>
#include <string>
#include <vector>

#include "sim/cli/cli_app.hpp"
#include "sim/world/generator/scene_generator.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc::cli {
namespace {

struct GenerateArgs {
  std::string kind, seed, size, out;
  double poster_density = sim::kDefaultPostersPer10m;
  std::string furniture_dir = sim::SceneGeneratorOptions{}.furniture_dir;
};

// "24x16" (or "24X16"): two positive numbers, metres.
Result<Eigen::Vector2d> ParseSize(const std::string& text) {
  const std::string rule = "--size " + text + ": must be WxH, two numbers in metres, e.g. 24x16";
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return Status::Error(rule);
  Eigen::Vector2d size;
  for (int i = 0; i < 2; ++i) {
    const std::string part = i == 0 ? text.substr(0, x) : text.substr(x + 1);
    char* end = nullptr;
    size[i] = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(size[i])) {
      return Status::Error(rule);
    }
  }
  return size;
}

// A seed as typed: digits only (CLI11 would take "-3" for an unsigned and wrap it).
Result<std::uint64_t> ParseSeed(const std::string& text) {
  const std::string rule = "--seed " + text + ": must be a non-negative integer";
  if (text.empty() || text.size() > 19 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return Status::Error(rule);
  }
  return std::stoull(text);
}

// The options, checked: nullopt to go on, or the exit code (2: bad input).
std::optional<int> ToOptions(const CLI::App& app, const CLI::App& generate,
                             const GenerateArgs& args, sim::SceneGeneratorOptions* options) {
  auto kind = sim::ParseSceneKind(args.kind);
  if (!kind) return BadInput(app, kind.message());
  options->kind = *kind;
  auto seed = ParseSeed(args.seed);
  if (!seed) return BadInput(app, seed.message());
  options->seed = *seed;
  options->furniture_dir = args.furniture_dir;
  if (generate.count("--poster-density") > 0) options->posters_per_10m = args.poster_density;
  if (!args.size.empty()) {
    auto size = ParseSize(args.size);
    if (!size) return BadInput(app, size.message());
    options->size_m = *size;
  }
  if (Status s = sim::ValidateSceneGeneratorOptions(*options); !s.ok()) {
    return BadInput(app, s.message());
  }
  return std::nullopt;
}

int Generate(const sim::SceneGeneratorOptions& options, const std::string& out) {
  auto scene = sim::GenerateScene(options);
  if (!scene) {
    std::fprintf(stderr, "vireloc scene generate: %s\n", scene.message().c_str());
    return 1;
  }
  const std::string text = sim::GeneratedSceneYaml(*scene, options);
  if (Status s = WriteFileAtomically(out, std::vector<std::uint8_t>(text.begin(), text.end()));
      !s.ok()) {
    std::fprintf(stderr, "vireloc scene generate: %s\n", s.message().c_str());
    return 1;
  }
  const sim::SceneDescription& d = scene->description;
  std::fprintf(stderr,
               "vireloc scene generate: %s: %zu objects, %zu walls, %d posters on %.0f m of wall, "
               "%zu lamps, %.1f %% of the free space reachable from the origin\n",
               d.name.c_str(), d.objects.size(), d.walls.size(), scene->posters.hung,
               scene->posters.wall_length_m, d.lamps.size(), 100.0 * scene->reachable_share);
  for (const std::string& note : scene->notes) std::fprintf(stderr, "  note: %s\n", note.c_str());
  std::printf("%s\n", out.c_str());
  return 0;
}

}  // namespace

int RunSceneCommand(const Args& args) {
  GenerateArgs generate_args;
  CLI::App app("Make scene files.", "vireloc scene");
  app.option_defaults()->always_capture_default();
  app.require_subcommand(1);
  CLI::App* generate = app.add_subcommand(
      "generate", "lay out a seeded procedural office, lab or warehouse (scenes/README.md)");
  generate->add_option("--kind", generate_args.kind, "office, lab or warehouse")->required();
  generate->add_option("--seed", generate_args.seed, "the layout's seed (a non-negative integer)")
      ->required();
  generate->add_option("--out", generate_args.out, "the scene file to write (YAML)")->required();
  generate
      ->add_option("--poster-density", generate_args.poster_density,
                   "posters per 10 m of wall, 0 to 20")
      ->check(NumberAbove(0, true));
  generate->add_option(
      "--size", generate_args.size,
      "WxH: the hall's extent along x and y, metres (default: drawn from the seed)");
  generate->add_option("--furniture-dir", generate_args.furniture_dir,
                       "the SweetHome3D furniture packs (.sh3f)");
  if (!args.empty() && args.front() != "generate" && args.front()[0] != '-') {
    return BadInput(app, "unknown subcommand '" + args.front() + "' (the one there is: generate)");
  }
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;
  sim::SceneGeneratorOptions options;
  if (auto exit_code = ToOptions(app, *generate, generate_args, &options)) return *exit_code;
  return Generate(options, generate_args.out);
}

}  // namespace vireloc::cli
