// vireloc command-line entry point: dispatches to the subcommands in commands.cpp.
#include <cstdio>
#include <exception>
#include <new>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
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

// The commands report bad input as exit 2 themselves; what still escapes as an
// exception must not end the process with a core dump. Input a library refused
// (OpenCV's image limits, nlohmann's UTF-8 check) or memory it needed is the input's
// fault: exit 2. Anything else is ours: exit 3, with what was running.
int RunGuarded(const vireloc::cli::Command& command, const vireloc::cli::Args& args) {
  try {
    return command.run(args);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "vireloc %s: out of memory: the input is too large for this machine\n",
                 command.name);
    return 2;
  } catch (const cv::Exception& error) {
    std::fprintf(stderr, "vireloc %s: OpenCV refused the input: %s\n", command.name, error.what());
    return 2;
  } catch (const nlohmann::json::exception& error) {
    std::fprintf(stderr, "vireloc %s: cannot write or read JSON: %s\n", command.name, error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr,
                 "vireloc %s: internal error: %s (please report it with the command line)\n",
                 command.name, error.what());
    return 3;
  } catch (...) {
    std::fprintf(stderr, "vireloc %s: internal error (please report it with the command line)\n",
                 command.name);
    return 3;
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
    if (name == command.name) return RunGuarded(command, vireloc::cli::Args(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "vireloc: unknown command '%s'\n", name.c_str());
  PrintUsage();
  return 2;
}
