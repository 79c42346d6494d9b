// The vireloc subcommands. Each lives in its own <name>_command.cpp, parses its own
// arguments, prints usage on bad input and returns the process exit code
// (0 ok, 1 a threshold or expectation failed, 2 bad input).
#pragma once

#include <string>
#include <vector>

namespace vireloc::cli {

using Args = std::vector<std::string>;  // the arguments after the subcommand name

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args& args);
};

// Every subcommand, in the order `vireloc --help` lists them. Add new ones here.
const std::vector<Command>& AllCommands();

}  // namespace vireloc::cli
