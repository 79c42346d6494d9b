// Whether a JPEG file ends where JPEG files end. libjpeg decodes a truncated file
// without an error: it prints "Premature end of JPEG file" and fills the missing rows
// with grey, so a half-copied image would be mapped or queried as if it were whole.
// A complete file ends with the EOI marker (FF D9); encoders may pad after it, so
// trailing zero bytes are skipped. Files that do not start with SOI (FF D8) are not
// JPEG and are left to the decoder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vireloc::internal {

inline bool IsJpeg(const std::vector<std::uint8_t>& bytes) {
  return bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8;
}

// True unless `bytes` is a JPEG whose last marker, trailing zeros aside, is not EOI.
inline bool JpegEndsWithEoi(const std::vector<std::uint8_t>& bytes) {
  if (!IsJpeg(bytes)) return true;
  std::size_t end = bytes.size();
  while (end > 2 && bytes[end - 1] == 0x00) --end;
  return end >= 4 && bytes[end - 2] == 0xFF && bytes[end - 1] == 0xD9;
}

}  // namespace vireloc::internal
