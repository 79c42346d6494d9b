// The commands' one argument parser: CLI11 (Debian's libcli11-dev). Each command builds
// a CLI::App named "vireloc COMMAND" with its options, typed and checked (a number that
// is not one, or is out of range, is bad input), and hands it the arguments here.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "sim/cli/commands.hpp"
#include "vireloc/status.hpp"

namespace vireloc::cli {

// Number checks with messages a person reads ("must be a finite number > 0").
inline CLI::Validator NumberAbove(double min, bool inclusive) {
  const std::string rule = std::string("must be a finite number ") + (inclusive ? ">= " : "> ") +
                           CLI::detail::to_string(min);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        const bool number = CLI::detail::lexical_cast(text, value) && std::isfinite(value);
        return number && (inclusive ? value >= min : value > min) ? "" : text + ": " + rule;
      },
      inclusive ? "NONNEGATIVE" : "POSITIVE");
}

// Parses `args` (after the command name). Returns nullopt to go on, or the exit code:
// 0 after --help (its usage on stdout), 2 on bad input (what is wrong, then the usage,
// on stderr).
inline std::optional<int> ParseArgs(CLI::App& app, const Args& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& error) {
    std::fprintf(stderr, "%s: %s\n(%s --help lists the options)\n", app.get_name().c_str(),
                 error.what(), app.get_name().c_str());
    return 2;
  }
  return std::nullopt;
}

// Options that belong to the camera given before them ("--camera A --image a --camera
// B --image b"): per camera, each of `per_camera`'s values as typed, in command-line
// order. `starter` (one of `per_camera`) opens a new camera; another per-camera option
// before any starter opens one too when `implicit_first`, else it is an error.
struct CameraGroup {
  std::map<std::string, std::string> values;  // option name ("--image") -> value
};
inline Result<std::vector<CameraGroup>> GroupByCamera(const CLI::App& app,
                                                      const std::string& starter,
                                                      const std::vector<std::string>& per_camera,
                                                      bool implicit_first) {
  std::vector<CameraGroup> groups;
  std::map<const CLI::Option*, std::size_t> taken;
  for (const CLI::Option* option : app.parse_order()) {
    const std::string name = option->get_name();
    if (std::find(per_camera.begin(), per_camera.end(), name) == per_camera.end()) continue;
    const std::string value = option->results().at(taken[option]++);
    if (name == starter || (groups.empty() && implicit_first)) groups.emplace_back();
    if (groups.empty()) return Status::Error(name + " " + value + ": comes before any " + starter);
    if (groups.back().values.count(name))
      return Status::Error(name + " given twice for one camera");
    groups.back().values[name] = value;
  }
  return groups;
}

// Whether `name` ("--bag") is among the arguments, as "--bag X" or "--bag=X": for
// commands whose option set depends on it.
inline bool HasOption(const Args& args, const std::string& name) {
  return std::any_of(args.begin(), args.end(), [&](const std::string& arg) {
    return arg == name || arg.rfind(name + "=", 0) == 0;
  });
}

// Bad input found after parsing (a file that does not load, a combination that makes no
// sense): the message on stderr, exit code 2.
inline int BadInput(const CLI::App& app, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), message.c_str());
  return 2;
}

}  // namespace vireloc::cli
