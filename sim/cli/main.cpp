// vireloc command-line entry point: dispatches to the subcommands in commands.cpp.
#include <cstdio>
#include <string>

#include "sim/cli/commands.hpp"
#include "vireloc/version.hpp"

namespace {

void PrintUsage() {
  std::fprintf(stderr,
               "usage: vireloc <command> [args]   (vireloc <command> --help: its options;"
               " vireloc --version)\n\ncommands:\n");
  for (const auto& command : vireloc::cli::AllCommands()) {
    std::fprintf(stderr, "  %-12s %s\n", command.name, command.summary);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    PrintUsage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  if (name == "--version" || name == "version") {
    // The library's version: the one this binary was linked with.
    std::printf("vireloc %s\n", vireloc::Version());
    return 0;
  }
  for (const auto& command : vireloc::cli::AllCommands()) {
    if (name == command.name) return command.run(vireloc::cli::Args(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "vireloc: unknown command '%s'\n", name.c_str());
  PrintUsage();
  return 2;
}
