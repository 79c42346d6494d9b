#include "sim/rig/capture_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vireloc/file_io.hpp"

namespace vireloc::sim {
namespace {

// Encoded in memory, then written atomically: a killed render never leaves half a PNG.
Status WritePng(const cv::Mat& image, const std::string& path) {
  std::vector<std::uint8_t> bytes;
  try {
    if (!cv::imencode(".png", image, bytes)) return Status::Error(path + ": cannot encode PNG");
  } catch (const cv::Exception& error) {
    return Status::Error(path + ": cannot encode PNG: " + error.what());
  }
  return WriteFileAtomically(path, bytes);
}

Status WriteCameraFiles(const CameraCapture& camera, const std::string& dir,
                        std::vector<std::string>& written) {
  const render::CameraFrame& frame = camera.frame;
  const int w = frame.width_px, h = frame.height_px;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  const std::string base = (std::filesystem::path(dir) / camera.name).string();
  if (frame.rgb.size() == pixels * 3) {
    cv::Mat bgr;
    // OpenCV writes BGR; the frame is RGB. The Mat wraps the frame's buffer read-only.
    cv::cvtColor(cv::Mat(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data())), bgr,
                 cv::COLOR_RGB2BGR);
    if (Status s = WritePng(bgr, base + ".png"); !s.ok()) return s;
    written.push_back(base + ".png");
  }
  if (frame.instance_ids.size() == pixels) {
    cv::Mat ids(h, w, CV_16UC1);
    for (std::size_t i = 0; i < pixels; ++i) {
      // Scene ids are < 65536 by contract (SceneGeometry::Mesh::instance_id).
      ids.at<std::uint16_t>(static_cast<int>(i)) =
          static_cast<std::uint16_t>(frame.instance_ids[i]);
    }
    if (Status s = WritePng(ids, base + "_ids.png"); !s.ok()) return s;
    written.push_back(base + "_ids.png");
  }
  if (frame.depth_m.size() == pixels) {
    cv::Mat depth(h, w, CV_16UC1);
    for (std::size_t i = 0; i < pixels; ++i) {
      depth.at<std::uint16_t>(static_cast<int>(i)) = DepthToMillimetres(frame.depth_m[i]);
    }
    if (Status s = WritePng(depth, base + "_depth.png"); !s.ok()) return s;
    written.push_back(base + "_depth.png");
  }
  return Status::Ok();
}

Status WriteLidarCsv(const LidarCapture& lidar, const std::string& dir,
                     std::vector<std::string>& written) {
  const std::string path = (std::filesystem::path(dir) / (lidar.name + ".csv")).string();
  std::string csv = "x,y,z,range,object_id\n";
  const render::LidarScan& scan = lidar.scan;
  char line[128];
  for (int i = 0; i < scan.RayCount(); ++i) {
    if (!scan.HasReturn(i)) {
      csv += "nan,nan,nan,nan,0\n";
      continue;
    }
    const Eigen::Vector3f& p_L = scan.points_L[i];
    std::snprintf(line, sizeof line, "%.5f,%.5f,%.5f,%.5f,%u\n", p_L.x(), p_L.y(), p_L.z(),
                  scan.ranges_m[i], static_cast<unsigned>(scan.instance_ids[i]));
    csv += line;
  }
  if (Status s = WriteFileAtomically(path, std::vector<std::uint8_t>(csv.begin(), csv.end()));
      !s.ok()) {
    return s;
  }
  written.push_back(path);
  return Status::Ok();
}

}  // namespace

std::uint16_t DepthToMillimetres(float depth_m) {
  if (!(depth_m > 0.0f)) return 0;  // nothing hit (or NaN)
  const double millimetres = std::round(static_cast<double>(depth_m) * 1000.0);
  return millimetres >= 65535.0 ? 65535 : static_cast<std::uint16_t>(millimetres);
}

Result<std::vector<std::string>> WriteCaptureFiles(const RigCapture& capture,
                                                   const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) return Status::Error(dir + ": cannot create the output folder: " + error.message());
  std::vector<std::string> written;
  for (const CameraCapture& camera : capture.cameras) {
    if (Status s = WriteCameraFiles(camera, dir, written); !s.ok()) return s;
  }
  for (const LidarCapture& lidar : capture.lidars) {
    if (Status s = WriteLidarCsv(lidar, dir, written); !s.ok()) return s;
  }
  return written;
}

}  // namespace vireloc::sim
