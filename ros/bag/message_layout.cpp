#include "ros/bag/message_layout.hpp"

#include <cstring>
#include <string>

namespace vireloc::ros1 {
namespace {

// Reads through a message's bytes the way roscpp's deserializer does, checking first.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool Skip(std::size_t bytes) {
    if (bytes > size_ - at_) return Fail();
    at_ += bytes;
    return ok_;
  }
  bool Length(std::uint32_t* length) {
    if (!ok_ || size_ - at_ < 4) return Fail();
    std::memcpy(length, data_ + at_, 4);
    at_ += 4;
    return true;
  }
  // A string or an array of `element` bytes each: its length, then its bytes.
  bool Array(std::size_t element) {
    std::uint32_t length = 0;
    return Length(&length) && Skip(static_cast<std::size_t>(length) * element);
  }
  bool Header() { return Skip(4 + 8) && Array(1); }  // seq, stamp, frame_id
  bool Ended() const { return ok_ && at_ == size_; }
  bool ok() const { return ok_; }

 private:
  bool Fail() { return ok_ = false; }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

bool Walk(Cursor& c, MessageLayout layout) {
  constexpr std::size_t kPose = 7 * 8;  // position and orientation, float64
  switch (layout) {
    case MessageLayout::kImage:  // header, height, width, encoding, is_bigendian, step, data
      return c.Header() && c.Skip(8) && c.Array(1) && c.Skip(1 + 4) && c.Array(1);
    case MessageLayout::kCompressedImage:  // header, format, data
      return c.Header() && c.Array(1) && c.Array(1);
    case MessageLayout::kCameraInfo:  // header, height, width, distortion_model, D, K, R, P,
                                      // binning x, y, roi (4 x uint32, bool)
      return c.Header() && c.Skip(8) && c.Array(1) && c.Array(8) && c.Skip((9 + 9 + 12) * 8) &&
             c.Skip(8) && c.Skip(16 + 1);
    case MessageLayout::kTfMessage: {  // TransformStamped[]: header, child_frame_id, transform
      std::uint32_t count = 0;
      if (!c.Length(&count)) return false;
      for (std::uint32_t i = 0; i < count; ++i) {
        if (!(c.Header() && c.Array(1) && c.Skip(kPose))) return false;
      }
      return true;
    }
    case MessageLayout::kString:
      return c.Array(1);
    case MessageLayout::kPoseStamped:
      return c.Header() && c.Skip(kPose);
    case MessageLayout::kOdometry:  // header, child_frame_id, pose + covariance, twist + covariance
      return c.Header() && c.Array(1) && c.Skip(kPose + 36 * 8) && c.Skip(6 * 8 + 36 * 8);
  }
  return false;
}

}  // namespace

Status CheckMessageLayout(const std::uint8_t* data, std::size_t size, MessageLayout layout) {
  Cursor cursor(data, size);
  if (!Walk(cursor, layout) || !cursor.Ended())
    return Status::Error("its " + std::to_string(size) +
                         " bytes do not hold the message their lengths describe");
  return Status::Ok();
}

}  // namespace vireloc::ros1
