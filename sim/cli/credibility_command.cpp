// `vireloc credibility fit GUESSES.csv... --out MODEL.json [--l2 1]`: fits the SDK's
// credibility model (logistic, credibility.hpp) to the ranked guesses of runs
// (guesses.csv, whose truth the simulator knows) and writes it atomically.
// `vireloc credibility check MODEL.json GUESSES.csv...`: how well a model's
// probabilities match the outcomes of other runs (held-out calibration).
// Both print JSON: samples, the weights (fit), and the calibration (Brier, ECE, bins).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/cli/cli_app.hpp"
#include "sim/scenario/evaluation/credibility_calibration.hpp"
#include "sim/scenario/evaluation/guesses_csv.hpp"
#include "vireloc/credibility.hpp"

namespace vireloc::cli {
namespace {

Result<std::vector<CredibilitySample>> ReadAll(const std::vector<std::string>& files) {
  std::vector<CredibilitySample> all;
  for (const std::string& file : files) {
    auto samples = sim::ReadGuessesCsv(file);
    if (!samples.ok()) return samples.status();
    all.insert(all.end(), samples->begin(), samples->end());
  }
  return all;
}

nlohmann::json CalibrationOf(const CredibilityModel& model,
                             const std::vector<CredibilitySample>& samples) {
  std::vector<double> predicted;
  std::vector<bool> within;
  for (const CredibilitySample& sample : samples) {
    predicted.push_back(Credibility(model, sample.guess));
    within.push_back(sample.within_window);
  }
  const sim::CredibilityCalibration c = sim::Calibrate(predicted, within);
  nlohmann::json bins = nlohmann::json::array();
  for (const sim::ReliabilityBin& bin : c.bins) {
    if (bin.guesses == 0) continue;
    bins.push_back({{"low", bin.low},
                    {"high", bin.high},
                    {"guesses", bin.guesses},
                    {"mean_predicted", bin.mean_predicted},
                    {"observed", static_cast<double>(bin.within) / bin.guesses}});
  }
  return {
      {"samples", c.guesses}, {"within", c.within}, {"brier", c.brier}, {"log_loss", c.log_loss},
      {"ece", c.ece},         {"auc", c.auc},       {"bins", bins}};
}

nlohmann::json WeightsOf(const CredibilityModel& model) {
  nlohmann::json weights = nlohmann::json::object();
  for (int i = 0; i < kCredibilityFeatureCount; ++i)
    weights[CredibilityFeatureNames()[i]] = model.weights[i];
  return weights;
}

}  // namespace

int RunCredibilityCommand(const Args& args) {
  std::vector<std::string> csv_files;
  std::string out, model_file, provenance;
  double l2 = 1.0;
  CLI::App app("Fit or check the SDK's guess credibility model on runs' guesses.csv.",
               "vireloc credibility");
  app.option_defaults()->always_capture_default();
  app.require_subcommand(1);
  CLI::App* fit = app.add_subcommand("fit", "fit a model to the guesses of GUESSES.csv...");
  fit->add_option("GUESSES_CSV", csv_files, "guesses.csv of scenario runs")->required();
  fit->add_option("--out", out, "the model file to write (JSON)")->required();
  fit->add_option("--l2", l2, "L2 penalty on the weights (not the bias)")
      ->check(NumberAbove(0, true));
  fit->add_option("--provenance", provenance, "what the model was fitted on (kept in the file)");
  CLI::App* check = app.add_subcommand("check", "a model's calibration on GUESSES.csv...");
  check->add_option("MODEL", model_file, "a model file (credibility fit --out)")->required();
  check->add_option("GUESSES_CSV", csv_files, "guesses.csv of scenario runs")->required();
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;

  auto samples = ReadAll(csv_files);
  if (!samples.ok()) return BadInput(app, samples.message());
  CredibilityModel model;
  if (fit->parsed()) {
    auto fitted = FitCredibility(*samples, l2);
    if (!fitted.ok()) return BadInput(app, fitted.message());
    model = *fitted;
    if (!provenance.empty()) model.provenance = provenance + "; " + model.provenance;
    if (Status saved = SaveCredibilityModel(out, model); !saved.ok())
      return BadInput(app, saved.message());
  } else {
    auto loaded = LoadCredibilityModel(model_file);
    if (!loaded.ok()) return BadInput(app, loaded.message());
    model = *loaded;
  }
  const nlohmann::json report = {{"model", fit->parsed() ? out : model_file},
                                 {"provenance", model.provenance},
                                 {"weights", WeightsOf(model)},
                                 {"calibration", CalibrationOf(model, *samples)}};
  std::printf("%s\n", report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  return 0;
}

}  // namespace vireloc::cli
