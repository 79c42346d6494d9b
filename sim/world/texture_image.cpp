#include "sim/world/texture_image.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vireloc::sim {
namespace {

render::Texture ToTexture(const cv::Mat& bgr, int max_side_px) {
  cv::Mat scaled = bgr;
  const int longest = std::max(bgr.cols, bgr.rows);
  if (longest > max_side_px) {
    const double factor = static_cast<double>(max_side_px) / longest;
    const int width = std::max(1, static_cast<int>(std::lround(bgr.cols * factor)));
    const int height = std::max(1, static_cast<int>(std::lround(bgr.rows * factor)));
    cv::resize(bgr, scaled, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  }
  cv::Mat rgb;
  cv::cvtColor(scaled, rgb, cv::COLOR_BGR2RGB);
  render::Texture texture;
  texture.width_px = rgb.cols;
  texture.height_px = rgb.rows;
  texture.rgb.resize(static_cast<std::size_t>(rgb.cols) * rgb.rows * 3);
  for (int row = 0; row < rgb.rows; ++row) {
    std::copy_n(rgb.ptr<std::uint8_t>(row), rgb.cols * 3,
                texture.rgb.data() + static_cast<std::size_t>(row) * rgb.cols * 3);
  }
  return texture;
}

// Width and height from a JPEG's start-of-frame marker, {0, 0} when not a JPEG.
std::pair<int, int> JpegSize(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < 4 || bytes[0] != 0xFF || bytes[1] != 0xD8) return {0, 0};
  std::size_t at = 2;
  while (at + 9 < bytes.size()) {
    if (bytes[at] != 0xFF) return {0, 0};
    const std::uint8_t marker = bytes[at + 1];
    const std::size_t length = (static_cast<std::size_t>(bytes[at + 2]) << 8) | bytes[at + 3];
    const bool start_of_frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 &&
                                marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      const int height = (bytes[at + 5] << 8) | bytes[at + 6];
      const int width = (bytes[at + 7] << 8) | bytes[at + 8];
      return {width, height};
    }
    at += 2 + length;
  }
  return {0, 0};
}

// libjpeg scales by 1/2, 1/4, 1/8 while decoding, far cheaper than decoding a 2560 px
// photograph in full and shrinking it afterwards.
int ReducedReadFlag(const std::vector<std::uint8_t>& bytes, int max_side_px) {
  const auto [width, height] = JpegSize(bytes);
  const int longest = std::max(width, height);
  if (longest >= 8 * max_side_px) return cv::IMREAD_REDUCED_COLOR_8;
  if (longest >= 4 * max_side_px) return cv::IMREAD_REDUCED_COLOR_4;
  if (longest >= 2 * max_side_px) return cv::IMREAD_REDUCED_COLOR_2;
  return cv::IMREAD_COLOR;
}

}  // namespace

Result<render::Texture> DecodeTexture(const std::vector<std::uint8_t>& encoded, int max_side_px,
                                      const std::string& source) {
  if (encoded.empty()) return Status::Error(source + ": empty picture");
  const cv::Mat bytes(1, static_cast<int>(encoded.size()), CV_8UC1,
                      const_cast<std::uint8_t*>(encoded.data()));
  const cv::Mat bgr = cv::imdecode(bytes, ReducedReadFlag(encoded, max_side_px));
  if (bgr.empty()) return Status::Error(source + ": not a picture OpenCV can decode");
  return ToTexture(bgr, max_side_px);
}

Result<render::Texture> LoadTextureFile(const std::string& path, int max_side_px) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return Status::Error(path + ": missing or unreadable picture");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)),
                                        std::istreambuf_iterator<char>());
  return DecodeTexture(bytes, max_side_px, path);
}

}  // namespace vireloc::sim
