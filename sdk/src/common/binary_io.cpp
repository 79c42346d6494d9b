#include "common/binary_io.hpp"

#include <array>

namespace vireloc::internal {
namespace {

// Slicing-by-8 tables: eight bytes per step, several times faster than one lookup per
// byte, which matters for multi-megabyte vocabulary and map payloads.
using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr CrcTables MakeCrcTables() {
  CrcTables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i) {
    for (int s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFF];
  }
  return t;
}
constexpr CrcTables kCrcTables = MakeCrcTables();

}  // namespace

}  // namespace vireloc::internal

namespace vireloc {

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  while (size >= 8) {
    std::uint32_t low = 0, high = 0;
    std::memcpy(&low, data, 4);  // little-endian host (x86-64, aarch64)
    std::memcpy(&high, data + 4, 4);
    low ^= crc;
    crc = internal::kCrcTables[7][low & 0xFF] ^ internal::kCrcTables[6][(low >> 8) & 0xFF] ^
          internal::kCrcTables[5][(low >> 16) & 0xFF] ^ internal::kCrcTables[4][low >> 24] ^
          internal::kCrcTables[3][high & 0xFF] ^ internal::kCrcTables[2][(high >> 8) & 0xFF] ^
          internal::kCrcTables[1][(high >> 16) & 0xFF] ^ internal::kCrcTables[0][high >> 24];
    data += 8;
    size -= 8;
  }
  while (size-- > 0) crc = internal::kCrcTables[0][(crc ^ *data++) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

}  // namespace vireloc

namespace vireloc::internal {

Status ByteReader::GetString(std::string* s, std::size_t max_size) {
  std::uint32_t length = 0;
  if (Status status = Get(&length); !status.ok()) return status;
  if (length > max_size) {
    return Status::Error(what_ + ": string of " + std::to_string(length) + " bytes at offset " +
                         std::to_string(offset_) + " exceeds the limit of " +
                         std::to_string(max_size));
  }
  s->resize(length);
  return GetArray(s->data(), length);
}

Status ByteReader::Skip(std::size_t count, const std::uint8_t** view) {
  if (count > size_ - offset_) return Truncated(count);
  if (view) *view = data_ + offset_;
  offset_ += count;
  return Status::Ok();
}

Status ByteReader::Truncated(std::size_t wanted) const {
  return Status::Error(what_ + ": truncated: needs " + std::to_string(wanted) +
                       " more bytes at offset " + std::to_string(offset_) + " but only " +
                       std::to_string(size_ - offset_) + " remain");
}

}  // namespace vireloc::internal
