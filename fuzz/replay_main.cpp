// A fuzz target's replay program for the normal build (no libFuzzer):
//   replay FILE_OR_DIR...        feeds every file to the target, as libFuzzer would
//   replay --loader-file IN OUT  writes the file the loader reads for input IN (the
//                                mode byte and checksum repair applied), so a shell test
//                                can hand the same bytes to the CLI
// Exit 0 when every input was fed without a crash (a crash ends the process).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::uint8_t> ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

int WriteLoaderFile(const std::string& in, const std::string& out) {
  const std::vector<std::uint8_t> input = ReadFile(in);
  const std::vector<std::uint8_t> file = vireloc::fuzz::LoaderBytes(input.data(), input.size());
  std::ofstream(out, std::ios::binary)
      .write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--loader-file")
    return WriteLoaderFile(argv[2], argv[3]);
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& entry : std::filesystem::recursive_directory_iterator(argv[i]))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else if (std::filesystem::is_regular_file(argv[i])) {
      files.emplace_back(argv[i]);
    } else {
      std::fprintf(stderr, "replay: %s: no such file or folder\n", argv[i]);
      return 2;
    }
  }
  for (const auto& file : files) {
    const std::vector<std::uint8_t> input = ReadFile(file);
    LLVMFuzzerTestOneInput(input.data(), input.size());
  }
  std::printf("replayed %zu inputs\n", files.size());
  return 0;
}
