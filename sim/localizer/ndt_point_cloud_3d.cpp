#include "sim/localizer/ndt_point_cloud_3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "sim/localizer/voxel_key_3d.hpp"
#include "vireloc/file_io.hpp"

namespace vireloc::sim {
namespace {

constexpr const char* kMagicComment = "# vireloc lidar_map version";

std::string Header(std::size_t count, std::uint32_t crc) {
  char crc_text[16];
  std::snprintf(crc_text, sizeof(crc_text), "%08x", crc);
  std::ostringstream header;
  header << "# .PCD v0.7 - Point Cloud Data file format\n"
         << kMagicComment << " " << kPointCloudMapVersion << " crc32 " << crc_text << "\n"
         << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
         << "WIDTH " << count << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << count << "\nDATA binary\n";
  return header.str();
}

// Reads one '\n'-terminated line starting at *offset; false at the end of the bytes.
bool NextLine(const std::vector<std::uint8_t>& bytes, std::size_t* offset, std::string* line) {
  if (*offset >= bytes.size()) return false;
  const auto begin = bytes.begin() + static_cast<std::ptrdiff_t>(*offset);
  const auto end = std::find(begin, bytes.end(), std::uint8_t('\n'));
  if (end == bytes.end()) return false;
  line->assign(begin, end);
  *offset = static_cast<std::size_t>(end - bytes.begin()) + 1;
  return true;
}

struct ParsedHeader {
  int version = -1;
  std::uint32_t crc = 0;
  long long width = -1, height = -1, points = -1;
  std::size_t data_offset = 0;
};

Status CheckHeaderLine(const std::string& path, const std::string& line, ParsedHeader* header) {
  const auto fail = [&](const std::string& rule) {
    return Status::Error(path + ": PCD header line `" + line + "`: " + rule);
  };
  if (line.rfind(kMagicComment, 0) == 0) {
    unsigned int crc = 0;
    if (std::sscanf(line.c_str() + std::strlen(kMagicComment), " %d crc32 %8x", &header->version, &crc) != 2) {
      return fail("expected `" + std::string(kMagicComment) + " N crc32 XXXXXXXX`");
    }
    header->crc = crc;
    return Status::Ok();
  }
  if (!line.empty() && line[0] == '#') return Status::Ok();
  std::istringstream words(line);
  std::string key;
  words >> key;
  std::string rest;
  std::getline(words, rest);
  if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
  const auto expect = [&](const char* value) { return rest == value ? Status::Ok() : fail(std::string("must be `") + key + " " + value + "`"); };
  const auto number = [&](long long* out) {
    char* end = nullptr;
    *out = std::strtoll(rest.c_str(), &end, 10);
    return (end != rest.c_str() && *end == '\0' && *out >= 0) ? Status::Ok() : fail("must be a count >= 0");
  };
  if (key == "VERSION") return expect("0.7");
  if (key == "FIELDS") return expect("x y z");
  if (key == "SIZE") return expect("4 4 4");
  if (key == "TYPE") return expect("F F F");
  if (key == "COUNT") return expect("1 1 1");
  if (key == "VIEWPOINT") return expect("0 0 0 1 0 0 0");
  if (key == "WIDTH") return number(&header->width);
  if (key == "HEIGHT") return number(&header->height);
  if (key == "POINTS") return number(&header->points);
  return fail("unknown header field (this reader takes the layout SavePointCloudPcd writes)");
}

Result<ParsedHeader> ParseHeader(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  ParsedHeader header;
  std::size_t offset = 0;
  std::string line;
  for (int lines = 0; lines < 64; ++lines) {
    if (!NextLine(bytes, &offset, &line)) break;
    if (line.rfind("DATA", 0) == 0) {
      if (line != "DATA binary") return Status::Error(path + ": PCD `" + line + "`: only `DATA binary` is read");
      header.data_offset = offset;
      if (header.version < 0) {
        return Status::Error(path + ": not a vireloc LiDAR map (no `" + std::string(kMagicComment) + "` line)");
      }
      if (header.version != kPointCloudMapVersion) {
        return Status::Error(path + ": LiDAR map version " + std::to_string(header.version) + ": this build reads " +
                             std::to_string(kPointCloudMapVersion));
      }
      if (header.width < 0 || header.height != 1 || header.points != header.width) {
        return Status::Error(path + ": PCD header: WIDTH, HEIGHT 1 and POINTS = WIDTH are required");
      }
      return header;
    }
    const Status checked = CheckHeaderLine(path, line, &header);
    if (!checked.ok()) return checked;
  }
  return Status::Error(path + ": not a PCD file (no `DATA` line in the header)");
}

}  // namespace

VoxelCloudBuilder3D::VoxelCloudBuilder3D(double voxel_size_m, double max_range_m)
    : voxel_size_m_(std::clamp(voxel_size_m, 0.02, 10.0)), max_range_m_(max_range_m) {}

void VoxelCloudBuilder3D::AddScan(const Pose& X_WB, const LidarPoints& scan) {
  const Pose X_WL = X_WB * scan.X_BL;
  for (const Eigen::Vector3d& p_L : scan.points_L) {
    if (!p_L.allFinite() || p_L.norm() > max_range_m_) continue;
    const Eigen::Vector3d p_W = X_WL * p_L;
    Sum& voxel = voxels_[VoxelKey3D(p_W, voxel_size_m_)];
    voxel.sum_W += p_W;
    ++voxel.count;
  }
}

std::vector<Eigen::Vector3d> VoxelCloudBuilder3D::Points() const {
  std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> keyed;
  keyed.reserve(voxels_.size());
  for (const auto& [key, voxel] : voxels_) keyed.emplace_back(key, voxel.sum_W / voxel.count);
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Vector3d> points_W;
  points_W.reserve(keyed.size());
  for (const auto& entry : keyed) points_W.push_back(entry.second);
  return points_W;
}

Status SavePointCloudPcd(const std::string& path, const std::vector<Eigen::Vector3d>& points_W) {
  if (points_W.empty()) return Status::Error(path + ": the LiDAR map has no points (did the 3D LiDAR see anything?)");
  // PCD binary: x y z as host-order (little-endian) float32, 12 bytes a point.
  std::vector<std::uint8_t> payload(points_W.size() * 12);
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    if (!points_W[i].allFinite()) return Status::Error(path + ": point " + std::to_string(i) + " is not finite");
    const Eigen::Vector3f p = points_W[i].cast<float>();
    std::memcpy(payload.data() + 12 * i, p.data(), 12);
  }
  const std::string header = Header(points_W.size(), Crc32(payload.data(), payload.size()));
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  const Status written = WriteFileAtomically(path, bytes);
  if (!written.ok()) return Status::Error(path + ": " + written.message());
  return Status::Ok();
}

Result<std::vector<Eigen::Vector3d>> LoadPointCloudPcd(const std::string& path) {
  auto bytes = ReadWholeFile(path);
  if (!bytes.ok()) return Status::Error(path + ": " + bytes.message());
  auto header = ParseHeader(path, *bytes);
  if (!header.ok()) return header.status();
  const std::size_t data_bytes = bytes->size() - header->data_offset;
  if (static_cast<unsigned long long>(header->points) > data_bytes / 12 + 1) {  // also keeps * 12 from wrapping
    return Status::Error(path + ": POINTS " + std::to_string(header->points) + " needs more data than the file's " +
                         std::to_string(data_bytes) + " bytes (truncated)");
  }
  const std::size_t expected = static_cast<std::size_t>(header->points) * 12;
  const std::size_t actual = bytes->size() - header->data_offset;
  if (actual != expected) {
    return Status::Error(path + ": " + std::to_string(header->points) + " points need " + std::to_string(expected) +
                         " data bytes, the file has " + std::to_string(actual) +
                         (actual < expected ? " (truncated)" : " (trailing bytes)"));
  }
  const std::uint8_t* data = bytes->data() + header->data_offset;
  if (Crc32(data, actual) != header->crc) {
    return Status::Error(path + ": checksum mismatch: the point data is corrupted");
  }
  if (header->points == 0) return Status::Error(path + ": the LiDAR map has no points");
  std::vector<Eigen::Vector3d> points_W(static_cast<std::size_t>(header->points));
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    float xyz[3];
    std::memcpy(xyz, data + 12 * i, sizeof(xyz));
    points_W[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]).cast<double>();
    if (!points_W[i].allFinite()) return Status::Error(path + ": point " + std::to_string(i) + " is not finite");
  }
  return points_W;
}

}  // namespace vireloc::sim
