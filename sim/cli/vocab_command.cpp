// `vireloc vocab train IMAGE_DIR... --out FILE [--k 10 --levels 5]`: trains an ORB
// vocabulary from the photographs below the given folders and writes it atomically.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/cli/commands.hpp"
#include "vireloc/vocabulary_training.hpp"

namespace vireloc::cli {
namespace {

void PrintVocabUsage() {
  std::fprintf(stderr,
               "usage: vireloc vocab train IMAGE_DIR... --out FILE\n"
               "  [--k 10] [--levels 5]        branching and depth of the tree\n"
               "  [--features 1500]            ORB features per image\n"
               "  [--max-side 1280]            images are shrunk to this many pixels first\n"
               "  [--max-descriptors 200000]   training descriptors, evenly subsampled\n"
               "  [--seed 1]                   k-medians++ seed\n");
}

bool ParseInt(const std::string& text, long long* out) {
  char* end = nullptr;
  *out = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end == text.c_str() + text.size();
}

int Bad(const std::string& message) {
  std::fprintf(stderr, "vireloc vocab: %s\n", message.c_str());
  PrintVocabUsage();
  return 2;
}

}  // namespace

int RunVocabCommand(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    PrintVocabUsage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] != "train") return Bad("unknown subcommand '" + args[0] + "' (only 'train')");
  std::string out;
  std::vector<std::string> folders;
  long long k = 10, levels = 5, features = 1500, max_side = 1280, max_descriptors = 200000,
            seed = 1;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto number = [&](long long* target) {
      if (i + 1 >= args.size() || !ParseInt(args[i + 1], target)) return false;
      ++i;
      return true;
    };
    if (a == "--out") {
      if (i + 1 >= args.size()) return Bad("--out needs a file");
      out = args[++i];
    } else if (a == "--k" || a == "--levels" || a == "--features" || a == "--max-side" ||
               a == "--max-descriptors" || a == "--seed") {
      long long* target = a == "--k" ? &k : a == "--levels" ? &levels : a == "--features" ? &features
                        : a == "--max-side" ? &max_side : a == "--max-descriptors" ? &max_descriptors
                                                                                  : &seed;
      if (!number(target)) return Bad(a + " needs an integer");
    } else if (!a.empty() && a[0] == '-') {
      return Bad("unknown option " + a);
    } else {
      folders.push_back(a);
    }
  }
  if (out.empty()) return Bad("--out FILE is required");
  if (folders.empty()) return Bad("at least one IMAGE_DIR is required");
  if (max_descriptors <= 0) return Bad("--max-descriptors = " + std::to_string(max_descriptors) + ": must be > 0");

  auto files = ListImageFiles(folders);
  if (!files.ok()) return Bad(files.message());
  ImageTrainingOptions options;
  options.vocabulary.branching = static_cast<int>(k);
  options.vocabulary.levels = static_cast<int>(levels);
  options.orb.feature_count = static_cast<int>(features);
  options.max_image_side_px = static_cast<int>(max_side);
  options.max_descriptors = static_cast<std::size_t>(max_descriptors);
  ImageTrainingReport report;
  auto vocabulary = TrainVocabularyFromImages(*files, options, static_cast<std::uint64_t>(seed), &report);
  if (!vocabulary.ok()) {
    std::fprintf(stderr, "vireloc vocab: %s\n", vocabulary.message().c_str());
    return 2;
  }
  if (Status s = vocabulary->Save(out); !s.ok()) {
    std::fprintf(stderr, "vireloc vocab: %s\n", s.message().c_str());
    return 2;
  }
  std::printf("{\"out\": \"%s\", \"images\": %d, \"unreadable\": %d, \"descriptors\": %zu, "
              "\"words\": %u, \"nodes\": %u, \"checksum\": %u}\n",
              out.c_str(), report.images_used, report.images_unreadable, report.descriptors_used,
              vocabulary->word_count(), vocabulary->node_count(), vocabulary->checksum());
  return 0;
}

}  // namespace vireloc::cli
