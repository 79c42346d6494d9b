#include "common/binary_io.hpp"

#include <array>

namespace vireloc::internal {
namespace {

constexpr std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr auto kCrcTable = MakeCrcTable();

}  // namespace

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = kCrcTable[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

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
