// Little-endian byte buffers for the SDK's file formats (vocabulary, visual map).
// ByteReader never reads past its end: every read reports truncation as a Status
// so a damaged file becomes an error message, never a crash.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "vireloc/file_io.hpp"
#include "vireloc/status.hpp"

namespace vireloc::internal {

using ::vireloc::Crc32;  // vireloc/file_io.hpp

class ByteWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <typename T>
  void PutArray(const T* values, std::size_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(values);
    bytes_.insert(bytes_.end(), p, p + sizeof(T) * count);
  }
  void PutString(const std::string& s) {
    Put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    PutArray(s.data(), s.size());
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  // `what` names the file or section in error messages.
  ByteReader(const std::uint8_t* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}

  template <typename T>
  Status Get(T* value) {
    return GetArray(value, 1);
  }
  template <typename T>
  Status GetArray(T* values, std::size_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (count > (size_ - offset_) / sizeof(T)) return Truncated(sizeof(T) * count);
    // An empty vector's data() may be null, and memcpy must never be handed null.
    if (count == 0) return Status::Ok();
    std::memcpy(values, data_ + offset_, sizeof(T) * count);
    offset_ += sizeof(T) * count;
    return Status::Ok();
  }
  Status GetString(std::string* s, std::size_t max_size = 1 << 20);
  // Skips `count` bytes; pointer to them in `*view` when non-null.
  Status Skip(std::size_t count, const std::uint8_t** view = nullptr);

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return size_ - offset_; }
  const std::string& what() const { return what_; }

 private:
  Status Truncated(std::size_t wanted) const;

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
  std::string what_;
};

}  // namespace vireloc::internal
