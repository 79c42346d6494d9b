// LoadGridMap / SaveGridMap: map_server YAML + PGM (P5) files. PGM is parsed here so a
// truncated or wrong-sized file gives a precise error; other formats (PNG ...) go
// through OpenCV's imgcodecs.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.hpp"
#include "planning/map_server_yaml.hpp"
#include "vireloc/grid_map.hpp"

namespace vireloc {
namespace {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // top row first
};

// Reads one PGM header token, skipping whitespace and # comments.
bool NextToken(const std::vector<std::uint8_t>& bytes, std::size_t* pos, std::string* token) {
  token->clear();
  while (*pos < bytes.size()) {
    const char c = static_cast<char>(bytes[*pos]);
    if (c == '#') {
      while (*pos < bytes.size() && bytes[*pos] != '\n') ++*pos;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++*pos;
    } else {
      break;
    }
  }
  while (*pos < bytes.size() && !std::isspace(bytes[*pos]) && bytes[*pos] != '#') {
    token->push_back(static_cast<char>(bytes[(*pos)++]));
  }
  return !token->empty();
}

Result<int> PositiveHeaderInt(const std::string& token, const std::string& path,
                              const std::string& field) {
  if (token.empty() || !std::all_of(token.begin(), token.end(), ::isdigit) || token.size() > 9) {
    return Status::Error(path + ": PGM header " + field + " = '" + token +
                         "': must be a positive integer");
  }
  const int value = std::stoi(token);
  if (value <= 0) {
    return Status::Error(path + ": PGM header " + field + " = " + token + ": must be positive");
  }
  return value;
}

Result<GrayImage> ReadPgm(const std::string& path) {
  auto bytes = internal::ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  std::size_t pos = 0;
  std::string magic, w, h, maxval;
  if (!NextToken(*bytes, &pos, &magic) || magic != "P5") {
    return Status::Error(path + ": magic '" + magic + "': must be P5 (binary PGM)");
  }
  NextToken(*bytes, &pos, &w);
  NextToken(*bytes, &pos, &h);
  NextToken(*bytes, &pos, &maxval);
  auto width = PositiveHeaderInt(w, path, "width");
  if (!width.ok()) return width.status();
  auto height = PositiveHeaderInt(h, path, "height");
  if (!height.ok()) return height.status();
  auto max_value = PositiveHeaderInt(maxval, path, "maxval");
  if (!max_value.ok()) return max_value.status();
  if (*max_value > 255) {
    return Status::Error(path + ": PGM maxval = " + maxval + ": only 8-bit maps (<= 255) supported");
  }
  ++pos;  // exactly one whitespace byte ends the header
  const std::size_t expected = static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height);
  const std::size_t available = bytes->size() >= pos ? bytes->size() - pos : 0;
  if (available != expected) {
    return Status::Error(path + ": PGM has " + std::to_string(available) +
                         " bytes of pixel data, header says " + w + " x " + h + " = " +
                         std::to_string(expected) + (available < expected ? " (truncated)" : ""));
  }
  GrayImage image{*width, *height, {}};
  image.pixels.assign(bytes->begin() + static_cast<std::ptrdiff_t>(pos), bytes->end());
  if (*max_value != 255) {  // rescale to 0..255 as image readers do
    for (auto& p : image.pixels) p = static_cast<std::uint8_t>(std::min(255, p * 255 / *max_value));
  }
  return image;
}

Result<GrayImage> ReadImage(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    return Status::Error(path + ": image file does not exist");
  // A FIFO or a device would block the reader or never end.
  if (!std::filesystem::is_regular_file(path, error))
    return Status::Error(path + ": not a regular file");
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".pgm") return ReadPgm(path);
  cv::Mat mat;
  try {
    mat = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {  // e.g. more pixels than OpenCV's CV_IO_MAX_IMAGE_PIXELS
    return Status::Error(path + ": cannot decode image: " + e.msg);
  }
  if (mat.empty()) return Status::Error(path + ": cannot decode image");
  if (mat.depth() != CV_8U) return Status::Error(path + ": only 8-bit images are supported");
  if (mat.channels() == 3) cv::cvtColor(mat, mat, cv::COLOR_BGR2GRAY);
  if (mat.channels() == 4) cv::cvtColor(mat, mat, cv::COLOR_BGRA2GRAY);
  GrayImage image{mat.cols, mat.rows, {}};
  image.pixels.resize(static_cast<std::size_t>(mat.cols) * mat.rows);
  for (int r = 0; r < mat.rows; ++r) {
    std::copy(mat.ptr<std::uint8_t>(r), mat.ptr<std::uint8_t>(r) + mat.cols,
              image.pixels.begin() + static_cast<std::ptrdiff_t>(r) * mat.cols);
  }
  return image;
}

std::int8_t PixelToValue(std::uint8_t pixel, const internal::MapServerYaml& yaml) {
  if (yaml.mode == MapMode::kRaw) {
    return pixel <= 100 ? static_cast<std::int8_t>(pixel) : GridMap::kUnknown;
  }
  const double p = yaml.negate ? pixel / 255.0 : (255 - pixel) / 255.0;
  if (p > yaml.occupied_thresh) return GridMap::kOccupied;
  if (p < yaml.free_thresh) return GridMap::kFree;
  if (yaml.mode == MapMode::kScale) {
    const double t = (p - yaml.free_thresh) / (yaml.occupied_thresh - yaml.free_thresh);
    return static_cast<std::int8_t>(std::clamp(1.0 + 98.0 * t, 1.0, 99.0));
  }
  return GridMap::kUnknown;
}

// map_saver writes unknown as 205 (p = 0.196); with thresholds that would read 205
// back as free or occupied, use the pixel halfway between the thresholds instead.
std::uint8_t UnknownPixel(const GridMap& map) {
  const double p205 = 50.0 / 255.0;
  if (p205 > map.free_thresh() && p205 < map.occupied_thresh()) return 205;
  const double p_mid = 0.5 * (map.free_thresh() + map.occupied_thresh());
  return static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - p_mid)));
}

std::uint8_t ValueToPixel(std::int8_t value, MapMode mode, std::uint8_t unknown_pixel) {
  if (mode == MapMode::kRaw) return value < 0 || value > 100 ? 255 : static_cast<std::uint8_t>(value);
  if (value < 0 || value > 100) return unknown_pixel;
  if (value == GridMap::kFree) return 254;
  if (value == GridMap::kOccupied) return 0;
  return static_cast<std::uint8_t>(std::lround(255.0 - 2.55 * value));
}

}  // namespace

Result<GridMap> LoadGridMap(const std::string& yaml_path) {
  auto text = internal::ReadWholeFile(yaml_path);
  if (!text.ok()) return text.status();
  auto yaml = internal::ParseMapServerYaml(std::string(text->begin(), text->end()), yaml_path);
  if (!yaml.ok()) return yaml.status();
  std::filesystem::path image_path(yaml->image);
  if (image_path.is_relative()) image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  auto image = ReadImage(image_path.string());
  if (!image.ok()) return Status::Error(yaml_path + ": image: " + image.message());
  GridMap map(image->width, image->height, yaml->resolution_m, yaml->origin_x_m, yaml->origin_y_m,
              yaml->origin_yaw_rad, GridMap::kUnknown);
  map.SetThresholds(yaml->occupied_thresh, yaml->free_thresh);
  for (int r = 0; r < image->height; ++r) {
    const int row = image->height - 1 - r;  // image top row = highest map row
    for (int col = 0; col < image->width; ++col) {
      const std::uint8_t pixel = image->pixels[static_cast<std::size_t>(r) * image->width + col];
      map.set_value(GridCell{col, row}, PixelToValue(pixel, *yaml));
    }
  }
  if (Status s = map.Validate(); !s.ok()) return Status::Error(yaml_path + ": " + s.message());
  return map;
}

Status SaveGridMap(const GridMap& map, const std::string& yaml_path,
                   const GridMapSaveOptions& options) {
  if (Status s = map.Validate(); !s.ok()) return Status::Error(yaml_path + ": " + s.message());
  const MapMode mode = options.mode == MapMode::kRaw ? MapMode::kRaw : MapMode::kTrinary;
  const std::filesystem::path pgm_path = std::filesystem::path(yaml_path).replace_extension(".pgm");
  const std::string header = "P5\n" + std::to_string(map.width_cells()) + " " +
                             std::to_string(map.height_cells()) + "\n255\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.reserve(bytes.size() + map.values().size());
  const std::uint8_t unknown_pixel = UnknownPixel(map);
  for (int r = 0; r < map.height_cells(); ++r) {
    const int row = map.height_cells() - 1 - r;
    for (int col = 0; col < map.width_cells(); ++col) {
      bytes.push_back(ValueToPixel(map.value(GridCell{col, row}), mode, unknown_pixel));
    }
  }
  if (Status s = internal::WriteFileAtomically(pgm_path.string(), bytes); !s.ok()) return s;
  internal::MapServerYaml yaml;
  yaml.image = pgm_path.filename().string();
  yaml.resolution_m = map.resolution_m();
  yaml.origin_x_m = map.origin_x_m();
  yaml.origin_y_m = map.origin_y_m();
  yaml.origin_yaw_rad = map.origin_yaw_rad();
  yaml.negate = false;
  yaml.occupied_thresh = map.occupied_thresh();
  yaml.free_thresh = map.free_thresh();
  yaml.mode = mode;
  const std::string text = internal::FormatMapServerYaml(yaml);
  return internal::WriteFileAtomically(yaml_path,
                                       std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace vireloc
