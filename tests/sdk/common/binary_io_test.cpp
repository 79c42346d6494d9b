#include "common/binary_io.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "common/atomic_file.hpp"

using vireloc::internal::ByteReader;
using vireloc::internal::ByteWriter;

TEST_CASE("Crc32 matches the IEEE check value") {
  const char* text = "123456789";
  CHECK(vireloc::internal::Crc32(reinterpret_cast<const std::uint8_t*>(text), 9) == 0xCBF43926u);
}

namespace {

// Bit-at-a-time CRC-32: slow, obviously right, independent of the tables.
std::uint32_t ReferenceCrc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc & 1) ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
  }
  return ~crc;
}

}  // namespace

TEST_CASE("Crc32 equals a bit-wise reference at every length and when chained") {
  std::mt19937_64 rng(5);
  for (std::size_t size : {0, 1, 7, 8, 9, 63, 64, 1000, 4097}) {
    std::vector<std::uint8_t> bytes(size);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    const std::uint32_t expected = ReferenceCrc32(bytes.data(), size);
    CHECK(vireloc::internal::Crc32(bytes.data(), size) == expected);
    const std::size_t half = size / 2;
    CHECK(vireloc::internal::Crc32(bytes.data() + half, size - half,
                                   vireloc::internal::Crc32(bytes.data(), half)) == expected);
  }
}

TEST_CASE("ByteReader reads back what ByteWriter wrote and reports truncation") {
  ByteWriter writer;
  writer.Put<std::uint32_t>(0xDEADBEEF);
  writer.Put<double>(2.5);
  writer.PutString("keyframes");
  const auto& bytes = writer.bytes();

  ByteReader reader(bytes.data(), bytes.size(), "test");
  std::uint32_t word = 0;
  double real = 0;
  std::string text;
  REQUIRE(reader.Get(&word).ok());
  REQUIRE(reader.Get(&real).ok());
  REQUIRE(reader.GetString(&text).ok());
  CHECK(word == 0xDEADBEEF);
  CHECK(real == 2.5);
  CHECK(text == "keyframes");
  CHECK(reader.remaining() == 0);

  ByteReader short_reader(bytes.data(), bytes.size() - 3, "short.bin");
  REQUIRE(short_reader.Get(&word).ok());
  REQUIRE(short_reader.Get(&real).ok());
  const auto status = short_reader.GetString(&text);
  REQUIRE_FALSE(status.ok());
  CHECK(status.message().find("short.bin: truncated") != std::string::npos);
}

TEST_CASE("WriteFileAtomically replaces the file and leaves no temporary behind") {
  const auto dir = std::filesystem::temp_directory_path() / "vireloc_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "map.bin").string();
  REQUIRE(vireloc::internal::WriteFileAtomically(path, {1, 2, 3}).ok());
  REQUIRE(vireloc::internal::WriteFileAtomically(path, {4, 5}).ok());
  auto read = vireloc::internal::ReadWholeFile(path);
  REQUIRE(read.ok());
  CHECK(read.value() == std::vector<std::uint8_t>{4, 5});
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);

  const auto missing = vireloc::internal::WriteFileAtomically((dir / "no/such/dir/x").string(), {1});
  CHECK_FALSE(missing.ok());
  std::filesystem::remove_all(dir);
}

// Issue 20: a save killed before its rename left "<path>.tmp.<pid>" that nothing removed.
TEST_CASE("WriteFileAtomically removes temporaries of dead saves and keeps live ones") {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / "vireloc_atomic_stale_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "map.vmap").string();
  // A pid far above any live process (pid_max is at most 2^22) and our parent's, alive.
  const std::string dead = path + ".tmp.999999999";
  const std::string live = path + ".tmp." + std::to_string(::getppid());
  const std::string other = (dir / "other.vmap.tmp.999999999").string();
  for (const std::string& file : {dead, live, other}) std::ofstream(file) << "partial";
  REQUIRE(vireloc::internal::WriteFileAtomically(path, {7}).ok());
  CHECK_FALSE(fs::exists(dead));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));  // another file's temporaries are not this save's business
  fs::remove_all(dir);
}

TEST_CASE("ReadWholeFile refuses a FIFO instead of blocking") {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / "vireloc_fifo_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fifo = (dir / "map.vmap").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto read = vireloc::internal::ReadWholeFile(fifo);
  REQUIRE_FALSE(read.ok());
  CHECK(read.message() == fifo + ": not a regular file");
  fs::remove_all(dir);
}
