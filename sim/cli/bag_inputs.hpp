// What the commands that read ROS bags (map --bag, relocalize --bag) share: the camera
// topics, --camera-topic T[,T2] and per camera in the same order --camera-info-topic and
// --detections-topic (an empty entry, or the option left out: the default); and the
// bag's cameras and images as the SDK takes them.
#pragma once

#ifdef VIRELOC_WITH_ROS

#include <string>
#include <vector>

#include "ros/bag/bag_reader.hpp"
#include "vireloc/relocalizer.hpp"
#include "vireloc/status.hpp"

namespace vireloc::cli {

// Errors name the option: an empty camera topic, a list of another length.
Result<std::vector<ros1::BagCameraTopics>> ParseBagCameraTopics(const std::string& images,
                                                                const std::string& infos,
                                                                const std::string& detections);

// Whether any camera has a detections topic.
bool AnyDetections(const std::vector<ros1::BagCameraTopics>& cameras);

// The SDK's cameras: camera_id = the index, named by the image topic.
std::vector<CameraInfo> SdkCameras(const std::vector<ros1::BagCamera>& cameras,
                                   const std::vector<ros1::BagCameraTopics>& topics);

// A bag frame's images as the SDK takes them (views into `frame`, which must outlive
// them), with their detections parsed; errors name the topic and the time.
Result<std::vector<CameraImage>> SdkImages(const ros1::BagFrame& frame,
                                           const std::vector<CameraInfo>& cameras,
                                           const std::vector<ros1::BagCameraTopics>& topics);

}  // namespace vireloc::cli

#endif
