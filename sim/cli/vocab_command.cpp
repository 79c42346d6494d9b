// `vireloc vocab train IMAGE_DIR... --out FILE [--k 10 --levels 5]`: trains an ORB
// vocabulary from the photographs below the given folders and writes it atomically.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/cli/cli_app.hpp"
#include "vireloc/vocabulary_training.hpp"

namespace vireloc::cli {

int RunVocabCommand(const Args& args) {
  std::string out;
  std::vector<std::string> folders;
  int k = 10, levels = 5, features = 1500, max_side = 1280, max_descriptors = 200000;
  std::uint64_t seed = 1;
  CLI::App app("Train an ORB bag-of-words vocabulary from folders of photographs.",
               "vireloc vocab");
  app.option_defaults()->always_capture_default();
  app.require_subcommand(1);
  CLI::App* train = app.add_subcommand("train", "train from the photographs below IMAGE_DIR...");
  train->add_option("IMAGE_DIR", folders, "folders of photographs (searched recursively)")
      ->required();
  train->add_option("--out", out, "the vocabulary file to write")->required();
  train->add_option("--k", k, "branching of the tree")->check(CLI::Range(2, 64));
  train->add_option("--levels", levels, "depth of the tree")->check(CLI::Range(1, 8));
  train->add_option("--features", features, "ORB features per image")
      ->check(CLI::Range(10, 100000));
  train->add_option("--max-side", max_side, "images are shrunk to this many pixels first")
      ->check(CLI::Range(32, 100000));
  train->add_option("--max-descriptors", max_descriptors, "training descriptors, evenly subsampled")
      ->check(CLI::Range(1, 100000000));
  train->add_option("--seed", seed, "k-medians++ seed");
  if (auto exit_code = ParseArgs(app, args)) return *exit_code;

  auto files = ListImageFiles(folders);
  if (!files.ok()) return BadInput(app, files.message());
  ImageTrainingOptions options;
  options.vocabulary.branching = k;
  options.vocabulary.levels = levels;
  options.orb.feature_count = features;
  options.max_image_side_px = max_side;
  options.max_descriptors = static_cast<std::size_t>(max_descriptors);
  ImageTrainingReport report;
  auto vocabulary = TrainVocabularyFromImages(*files, options, seed, &report);
  if (!vocabulary.ok()) {
    return BadInput(app, vocabulary.message());
  }
  if (Status s = vocabulary->Save(out); !s.ok()) {
    return BadInput(app, s.message());
  }
  std::printf("{\"out\": \"%s\", \"images\": %d, \"unreadable\": %d, \"descriptors\": %zu, "
              "\"words\": %u, \"nodes\": %u, \"checksum\": %u}\n",
              out.c_str(), report.images_used, report.images_unreadable, report.descriptors_used,
              vocabulary->word_count(), vocabulary->node_count(), vocabulary->checksum());
  return 0;
}

}  // namespace vireloc::cli
