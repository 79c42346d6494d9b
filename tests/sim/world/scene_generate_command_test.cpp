// `vireloc scene generate` as a user runs it: bad arguments exit 2 with a message naming
// the argument, a generation that cannot run exits 1, and a good one writes exactly the
// generator's text (atomically: no temporary file left beside it).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/world/generator/scene_generator.hpp"

namespace vireloc::sim {
namespace {

namespace fs = std::filesystem;

const std::string kCli = std::string(VIRELOC_BINARY_DIR) + "/vireloc";

fs::path ScratchDir() {
  const fs::path dir = fs::path(VIRELOC_BINARY_DIR) / "test_scratch" / "sim_world_scene_command";
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

CliResult RunCli(const std::vector<std::string>& args) {
  // One log per test process: ctest -j runs this file's cases side by side.
  const fs::path log = ScratchDir() / ("cli." + std::to_string(::getpid()) + ".log");
  std::string command = "'" + kCli + "'";
  for (const std::string& arg : args) command += " '" + arg + "'";
  command += " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(log)};
}

}  // namespace

TEST_CASE("scene generate: bad arguments exit 2 naming the argument") {
  REQUIRE(fs::exists(kCli));
  const std::string out = (ScratchDir() / "bad.yaml").string();
  fs::remove(out);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"scene", "generate", "--kind", "hall", "--seed", "1", "--out", out}, "--kind hall"},
      {{"scene", "generate", "--kind", "office", "--seed", "abc", "--out", out}, "--seed"},
      {{"scene", "generate", "--kind", "office", "--seed", "-3", "--out", out}, "--seed"},
      {{"scene", "generate", "--kind", "office", "--out", out}, "--seed"},
      {{"scene", "generate", "--seed", "1", "--out", out}, "--kind"},
      {{"scene", "generate", "--kind", "lab", "--seed", "1"}, "--out"},
      {{"scene", "generate", "--kind", "lab", "--seed", "1", "--out", out, "--poster-density",
        "-1"},
       "--poster-density"},
      {{"scene", "generate", "--kind", "lab", "--seed", "1", "--out", out, "--poster-density",
        "50"},
       "--poster-density 50"},
      {{"scene", "generate", "--kind", "lab", "--seed", "1", "--out", out, "--poster-density",
        "many"},
       "--poster-density"},
      {{"scene", "generate", "--kind", "warehouse", "--seed", "1", "--out", out, "--size", "10x10"},
       "--size 10x10"},
      {{"scene", "generate", "--kind", "office", "--seed", "1", "--out", out, "--size", "24by16"},
       "--size 24by16"},
      {{"scene", "generate", "--kind", "office", "--seed", "1", "--out", out, "--colour", "red"},
       "--colour"},
      {{"scene", "frobnicate"}, "frobnicate"},
  };
  for (const auto& [args, named] : cases) {
    std::string line;
    for (const std::string& arg : args) line += arg + " ";
    INFO(line);
    const CliResult result = RunCli(args);
    INFO(result.output);
    CHECK(result.exit_code == 2);
    CHECK(result.output.find(named) != std::string::npos);
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("scene generate: a generation that cannot run exits 1") {
  REQUIRE(fs::exists(kCli));
  const std::string out = (ScratchDir() / "no_catalog.yaml").string();
  const CliResult result = RunCli({"scene", "generate", "--kind", "office", "--seed", "1", "--out",
                                   out, "--furniture-dir", "/nonexistent/furniture"});
  INFO(result.output);
  CHECK(result.exit_code == 1);
  CHECK(result.output.find("/nonexistent/furniture") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  const CliResult unwritable = RunCli(
      {"scene", "generate", "--kind", "lab", "--seed", "1", "--out", "/nonexistent/dir/lab.yaml"});
  INFO(unwritable.output);
  CHECK(unwritable.exit_code == 1);
}

TEST_CASE("scene generate: writes the generator's text atomically") {
  REQUIRE(fs::exists(kCli));
  const fs::path dir = ScratchDir() / "good";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "lab.yaml";
  const CliResult result = RunCli({"scene", "generate", "--kind", "lab", "--seed", "9", "--out",
                                   out.string(), "--poster-density", "1.5"});
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  SceneGeneratorOptions options;
  options.kind = SceneKind::kLab;
  options.seed = 9;
  options.posters_per_10m = 1.5;
  auto scene = GenerateScene(options);
  REQUIRE(scene.ok());
  CHECK(ReadText(out) == GeneratedSceneYaml(*scene, options));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

}  // namespace vireloc::sim
