// Shared helpers of the scenario tests: scratch folders, reading files, and running
// the `vireloc` CLI with its output captured.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vireloc::sim::testing {

namespace fs = std::filesystem;

inline const std::string kSource = VIRELOC_SOURCE_DIR;
inline const std::string kCli = std::string(VIRELOC_BINARY_DIR) + "/vireloc";

// A scratch folder with placeholder scene and rig files (the scenario loader only
// checks that they exist; their contents belong to the world and rig loaders).
// Removed with the object.
class LoaderScratchDir {
 public:
  explicit LoaderScratchDir(const std::string& prefix = "vireloc_scenario_loader_") {
    path_ = fs::temp_directory_path() / (prefix + std::to_string(::getpid()));
    fs::create_directories(path_);
    std::ofstream(path_ / "scene.yaml") << "# placeholder\n";
    std::ofstream(path_ / "rig.yaml") << "# placeholder\n";
  }
  ~LoaderScratchDir() { fs::remove_all(path_); }
  LoaderScratchDir(const LoaderScratchDir&) = delete;
  LoaderScratchDir& operator=(const LoaderScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// An empty folder `<tmp>/<suite><pid>/<name>`, emptied first if it exists.
inline fs::path FreshDir(const std::string& suite, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (suite + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the CLI with `args`, waiting for it; output captured through the file `log`.
inline CliResult RunCli(const std::vector<std::string>& args, const fs::path& log) {
  std::string command = "'" + kCli + "'";
  for (const std::string& arg : args) command += " '" + arg + "'";
  command += " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(log)};
}

}  // namespace vireloc::sim::testing
