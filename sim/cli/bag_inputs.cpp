#include "sim/cli/bag_inputs.hpp"

#ifdef VIRELOC_WITH_ROS

#include <utility>

#include "vireloc/detections_json.hpp"

namespace vireloc::cli {

Result<std::vector<ros1::BagCameraTopics>> ParseBagCameraTopics(
    const std::string& images_text, const std::string& infos_text,
    const std::string& detections_text) {
  const std::vector<std::string> images = ros1::SplitTopicList(images_text);
  const std::vector<std::string> infos = ros1::SplitTopicList(infos_text);
  const std::vector<std::string> detections = ros1::SplitTopicList(detections_text);
  if (images.empty()) return Status::Error("--camera-topic: no topic");
  for (const auto& [name, list] :
       {std::pair{"--camera-info-topic", &infos}, std::pair{"--detections-topic", &detections}}) {
    if (!list->empty() && list->size() != images.size()) {
      return Status::Error(std::string(name) + ": " + std::to_string(list->size()) +
                           " topics for " + std::to_string(images.size()) + " cameras");
    }
  }
  std::vector<ros1::BagCameraTopics> cameras;
  for (std::size_t c = 0; c < images.size(); ++c) {
    if (images[c].empty())
      return Status::Error("--camera-topic: camera " + std::to_string(c + 1) + " has no topic");
    cameras.push_back(
        {images[c], infos.empty() ? "" : infos[c], detections.empty() ? "" : detections[c]});
  }
  return cameras;
}

bool AnyDetections(const std::vector<ros1::BagCameraTopics>& cameras) {
  for (const ros1::BagCameraTopics& camera : cameras) {
    if (!camera.detections_topic.empty()) return true;
  }
  return false;
}

std::vector<CameraInfo> SdkCameras(const std::vector<ros1::BagCamera>& cameras,
                                   const std::vector<ros1::BagCameraTopics>& topics) {
  std::vector<CameraInfo> out;
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    CameraInfo camera;
    camera.camera_id = static_cast<int>(c);
    camera.name = topics[c].image_topic;
    camera.intrinsics = cameras[c].intrinsics;
    camera.X_BC = cameras[c].X_BC;
    out.push_back(camera);
  }
  return out;
}

Result<std::vector<CameraImage>> SdkImages(const ros1::BagFrame& frame,
                                           const std::vector<CameraInfo>& cameras,
                                           const std::vector<ros1::BagCameraTopics>& topics) {
  std::vector<CameraImage> views;
  for (const ros1::BagCameraImage& image : frame.images) {
    CameraImage view{cameras[image.camera], image.image.view(), std::nullopt};
    if (image.detections_json) {
      const std::string where =
          topics[image.camera].detections_topic + " at " + std::to_string(image.stamp_s) + " s";
      auto detections = ParseDetectionsJson(*image.detections_json, where, image.camera);
      if (!detections.ok()) return detections.status();
      for (Detection& detection : *detections) detection.timestamp_s = image.stamp_s;
      view.detections = std::move(*detections);
    }
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace vireloc::cli

#endif
