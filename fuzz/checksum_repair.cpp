#include "checksum_repair.hpp"

#include <cstring>
#include <string>

#include "vireloc/file_io.hpp"

namespace vireloc::fuzz {
namespace {

template <typename T>
T Read(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  T value{};
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

void WriteCrc(std::vector<std::uint8_t>* bytes, std::size_t at, std::size_t from,
              std::size_t length) {
  const std::uint32_t crc = Crc32(bytes->data() + from, length);
  std::memcpy(bytes->data() + at, &crc, sizeof(crc));
}

// The layouts of docs/map_format.md and vocabulary_file.cpp.
constexpr std::size_t kMapHeaderBytes = 16;
constexpr std::size_t kSectionHeaderBytes = 16;
constexpr std::size_t kVocabularyHeaderCrcOffset = 36;
constexpr std::size_t kVocabularyHeaderBytes = 64;
constexpr std::size_t kObjectSectionMinBytes = 16;

}  // namespace

void RepairObjectSectionChecksum(std::vector<std::uint8_t>* bytes) {
  if (bytes->size() < kObjectSectionMinBytes) return;
  WriteCrc(bytes, bytes->size() - 4, 0, bytes->size() - 4);
}

void RepairMapChecksums(std::vector<std::uint8_t>* bytes) {
  if (bytes->size() < kMapHeaderBytes) return;
  WriteCrc(bytes, 12, 0, 12);
  std::size_t at = kMapHeaderBytes;
  while (at + kSectionHeaderBytes <= bytes->size()) {
    const std::uint64_t length = Read<std::uint64_t>(*bytes, at + 4);
    const std::size_t payload = at + kSectionHeaderBytes;
    if (length > bytes->size() - payload) return;
    const bool objects_section =
        std::string(reinterpret_cast<const char*>(bytes->data() + at), 4) == "OBJM";
    if (objects_section && length > 0) {  // memcpy from an empty vector's null data is UB
      std::vector<std::uint8_t> objects(bytes->begin() + payload,
                                        bytes->begin() + payload + length);
      RepairObjectSectionChecksum(&objects);
      std::memcpy(bytes->data() + payload, objects.data(), objects.size());
    }
    WriteCrc(bytes, at + 12, payload, length);
    at = payload + length;
  }
}

void RepairVocabularyChecksums(std::vector<std::uint8_t>* bytes) {
  if (bytes->size() < kVocabularyHeaderBytes) return;
  WriteCrc(bytes, 32, kVocabularyHeaderBytes, bytes->size() - kVocabularyHeaderBytes);
  WriteCrc(bytes, kVocabularyHeaderCrcOffset, 0, kVocabularyHeaderCrcOffset);
}

bool TakeRepairFlag(const std::uint8_t** data, std::size_t* size) {
  if (*size == 0) return false;
  const bool repair = (**data & 1) != 0;
  ++*data;
  --*size;
  return repair;
}

}  // namespace vireloc::fuzz
