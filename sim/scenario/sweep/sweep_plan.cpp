#include "sim/scenario/sweep/sweep_plan.hpp"

#include <nlohmann/json.hpp>

namespace vireloc::sim {
namespace {

// The overrides as "key.path=value" strings: the form `--set` takes them in.
nlohmann::json SetsJson(const std::vector<ScenarioOverride>& overrides) {
  nlohmann::json sets = nlohmann::json::array();
  for (const ScenarioOverride& item : overrides) sets.push_back(item.key_path + "=" + item.value);
  return sets;
}

Result<std::string> StringField(const nlohmann::json& json, const std::string& key,
                                const std::string& path) {
  if (!json.contains(key) || !json[key].is_string())
    return Status::Error(path + ": " + key + ": missing or not a string");
  return json[key].get<std::string>();
}

}  // namespace

std::string SweepPlanJson(const SweepPlan& plan) {
  nlohmann::json json;
  json["scenario_file"] = plan.scenario_file;
  json["scenario_name"] = plan.scenario_name;
  json["cli"] = plan.cli;
  json["vocabulary"] = plan.vocabulary;
  json["set"] = SetsJson(plan.fixed);
  json["vary"] = nlohmann::json::array();
  for (const SweepAxis& axis : plan.axes)
    json["vary"].push_back({{"key", axis.key_path}, {"values", axis.values}});
  return json.dump(2) + "\n";
}

Result<SweepPlan> ParseSweepPlan(const std::string& text, const std::string& path) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    return Status::Error(path + ": not JSON: " + error.what());
  }
  if (!json.is_object()) return Status::Error(path + ": not a JSON object");
  SweepPlan plan;
  for (auto [key, field] :
       {std::pair{"scenario_file", &plan.scenario_file},
        std::pair{"scenario_name", &plan.scenario_name}, std::pair{"cli", &plan.cli},
        std::pair{"vocabulary", &plan.vocabulary}}) {
    auto value = StringField(json, key, path);
    if (!value.ok()) return value.status();
    *field = *value;
  }
  if (!json.contains("set") || !json["set"].is_array())
    return Status::Error(path + ": set: missing or not a list");
  for (const nlohmann::json& item : json["set"]) {
    auto parsed = item.is_string() ? ParseOverride(item.get<std::string>())
                                   : Result<ScenarioOverride>(Status::Error("not a string"));
    if (!parsed.ok()) return Status::Error(path + ": set: " + parsed.message());
    plan.fixed.push_back(*parsed);
  }
  if (!json.contains("vary") || !json["vary"].is_array())
    return Status::Error(path + ": vary: missing or not a list");
  for (const nlohmann::json& item : json["vary"]) {
    SweepAxis axis;
    try {
      axis.key_path = item.at("key").get<std::string>();
      axis.values = item.at("values").get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& error) {
      return Status::Error(path + ": vary: " + error.what());
    }
    if (axis.key_path.empty() || axis.values.empty())
      return Status::Error(path + ": vary: an axis without a key or values");
    plan.axes.push_back(axis);
  }
  return plan;
}

std::vector<std::string> RunArguments(const SweepPlan& plan, const SweepRun& run,
                                      const std::string& run_dir) {
  std::vector<std::string> argv = {plan.cli, "run", plan.scenario_file, "--out", run_dir};
  for (const auto* overrides : {&plan.fixed, &run.overrides}) {
    for (const ScenarioOverride& item : *overrides)
      argv.insert(argv.end(), {"--set", item.key_path + "=" + item.value});
  }
  if (!plan.vocabulary.empty()) argv.insert(argv.end(), {"--vocabulary", plan.vocabulary});
  return argv;
}

}  // namespace vireloc::sim
