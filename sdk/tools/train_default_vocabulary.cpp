// Build-time tool: trains the default ORB vocabulary from real photographs shipped by
// Debian packages. sdk/CMakeLists.txt runs it only when the output is missing or the
// training parameters (including the file format version) change.
//
// usage: train_default_vocabulary --out FILE --format-version N --k K --levels L
//          --features F --max-side PX --max-descriptors N --seed S FOLDER...
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "vireloc/vocabulary_training.hpp"

namespace {

bool ParseInt(const std::string& text, long long* value) {
  char* end = nullptr;
  *value = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  long long format_version = -1, k = 10, levels = 5, features = 600, max_side = 1024,
            max_descriptors = 150000, seed = 1;
  std::vector<std::string> folders;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto number = [&](long long* target) {
      if (i + 1 >= argc || !ParseInt(argv[i + 1], target)) {
        std::fprintf(stderr, "train_default_vocabulary: %s needs an integer\n", arg.c_str());
        std::exit(2);
      }
      ++i;
    };
    if (arg == "--out" && i + 1 < argc) out = argv[++i];
    else if (arg == "--format-version") number(&format_version);
    else if (arg == "--k") number(&k);
    else if (arg == "--levels") number(&levels);
    else if (arg == "--features") number(&features);
    else if (arg == "--max-side") number(&max_side);
    else if (arg == "--max-descriptors") number(&max_descriptors);
    else if (arg == "--seed") number(&seed);
    else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "train_default_vocabulary: unknown option %s\n", arg.c_str());
      return 2;
    } else folders.push_back(arg);
  }
  if (out.empty() || folders.empty()) {
    std::fprintf(stderr, "train_default_vocabulary: needs --out FILE and image folders\n");
    return 2;
  }
  if (format_version != vireloc::Vocabulary::kFormatVersion) {
    std::fprintf(stderr,
                 "train_default_vocabulary: --format-version %lld but this build writes %u: "
                 "update VIRELOC_VOCAB_FORMAT_VERSION in sdk/CMakeLists.txt\n",
                 format_version, vireloc::Vocabulary::kFormatVersion);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  auto files = vireloc::ListImageFiles(folders);
  if (!files.ok()) {
    std::fprintf(stderr, "train_default_vocabulary: %s\n", files.message().c_str());
    return 1;
  }
  vireloc::ImageTrainingOptions options;
  options.vocabulary.branching = static_cast<int>(k);
  options.vocabulary.levels = static_cast<int>(levels);
  options.orb.feature_count = static_cast<int>(features);
  options.max_image_side_px = static_cast<int>(max_side);
  options.max_descriptors = static_cast<std::size_t>(max_descriptors);
  vireloc::ImageTrainingReport report;
  auto vocabulary = vireloc::TrainVocabularyFromImages(*files, options, static_cast<std::uint64_t>(seed), &report);
  if (!vocabulary.ok()) {
    std::fprintf(stderr, "train_default_vocabulary: %s\n", vocabulary.message().c_str());
    return 1;
  }
  if (vireloc::Status s = vocabulary->Save(out); !s.ok()) {
    std::fprintf(stderr, "train_default_vocabulary: %s\n", s.message().c_str());
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "train_default_vocabulary: %s: %d images (%d unreadable), %zu of %zu "
               "descriptors, %u words, %.1f s\n",
               out.c_str(), report.images_used, report.images_unreadable, report.descriptors_used,
               report.descriptors_extracted, vocabulary->word_count(), seconds);
  return 0;
}
