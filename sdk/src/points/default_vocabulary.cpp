// Where the default vocabulary lives: an override, the installed package, the build.
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "vireloc/vocabulary.hpp"

namespace vireloc {
namespace {

bool IsFile(const std::string& path) {
  std::error_code error;
  return !path.empty() && std::filesystem::is_regular_file(path, error);
}

}  // namespace

Result<std::string> FindDefaultVocabularyFile(const std::string& package_file) {
  if (const char* override_file = std::getenv("VIRELOC_VOCABULARY");
      override_file && *override_file) {
    if (IsFile(override_file)) return std::string(override_file);
    return Status::Error(std::string("VIRELOC_VOCABULARY = ") + override_file + ": no such file");
  }
  const std::string candidates[] = {package_file, VIRELOC_BUILD_TREE_VOCABULARY,
                                    VIRELOC_INSTALLED_VOCABULARY};
  std::string tried;
  for (const std::string& candidate : candidates) {
    if (IsFile(candidate)) return candidate;
    if (!candidate.empty()) tried += (tried.empty() ? "" : ", ") + candidate;
  }
  return Status::Error("no default vocabulary found (tried " + tried +
                       "); set VIRELOC_VOCABULARY or pass a vocabulary file");
}

}  // namespace vireloc
