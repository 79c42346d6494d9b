// Strict loading of a scenario file: unknown keys, wrong types, out-of-range values,
// a missing scene or rig file are errors whose message names the file, the key path,
// the value and the rule. `--set key.path=value` overrides are applied to the YAML
// before validation, so they are checked exactly like the file's own values.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/spec/scenario_spec.hpp"
#include "vireloc/status.hpp"

namespace vireloc::sim {

// One `--set` override: a dotted key path into the scenario ("relocalization.offset_m")
// and a YAML value ("2.4", "dark", "[[0,0],[5,0]]").
struct ScenarioOverride {
  std::string key_path;
  std::string value;
};

// Parses "key.path=value"; an error names the text and the rule.
Result<ScenarioOverride> ParseOverride(const std::string& text);

// Loads and validates `path`. Relative scene/rig/keypoint paths are resolved against
// the scenario file's folder. Does not load the scene itself (see ValidateAgainstMap).
Result<ScenarioSpec> LoadScenario(const std::string& path,
                                  const std::vector<ScenarioOverride>& overrides = {});

// Same, from YAML text; `file` is used in messages and to resolve relative paths.
Result<ScenarioSpec> ParseScenario(const std::string& yaml_text, const std::string& file,
                                   const std::vector<ScenarioOverride>& overrides = {});

}  // namespace vireloc::sim
