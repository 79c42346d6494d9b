// The vireloc subcommands. Each lives in its own <name>_command.cpp, parses its
// arguments with CLI11 (cli_app.hpp: --help exits 0, bad input 2) and returns the
// process exit code (0 ok, 1 a threshold or expectation failed, 2 bad input).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vireloc/status.hpp"
#include "vireloc/vocabulary.hpp"

namespace vireloc::cli {

using Args = std::vector<std::string>;  // the arguments after the subcommand name

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

// Every subcommand, in the order `vireloc --help` lists them. Add new ones here.
const std::vector<Command>& AllCommands();

// For the commands that read maps: the vocabulary at `path`, or the build's default
// when `path` is empty (map_command.cpp).
Result<std::shared_ptr<const Vocabulary>> LoadCliVocabulary(const std::string& path);

}  // namespace vireloc::cli
