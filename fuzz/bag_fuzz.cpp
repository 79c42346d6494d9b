// Fuzz target `bag`: the ROS 1 bag reader of `vireloc map --bag` and `vireloc relocalize
// --bag` (ros/bag/bag_reader.hpp), both ways, with the topics of the bags the ROS tests
// write (tests/ros/bag_reader_test.cpp; the seed in tests/data/fuzz/bag/ is one). rosbag
// itself parses the container; what we must survive is whatever it hands over.
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "ros/bag/bag_reader.hpp"

namespace vireloc::fuzz {
namespace {

// Reads every pixel handed over, so a view past its buffer shows under ASan.
std::uint32_t Touch(const ros1::BagFrame& frame) {
  std::uint32_t sum = 0;
  for (const ros1::BagCameraImage& image : frame.images) {
    for (std::uint8_t pixel : image.image.pixels) sum += pixel;
    const std::size_t channels = image.image.format == PixelFormat::kGray8 ? 1 : 3;
    if (image.image.pixels.size() !=
        static_cast<std::size_t>(image.image.width_px) * image.image.height_px * channels)
      Broken("a bag image whose pixels do not fill its size");
  }
  return sum;
}

}  // namespace

void Exercise(const std::vector<std::uint8_t>& file) {
  const std::string path = WriteScratch("run.bag", file.data(), file.size());
  const std::vector<ros1::BagCameraTopics> cameras = {{"/cam/image_raw", "", "/cam/detections"}};
  volatile std::uint32_t sink = 0;
  const auto Take = [&](const ros1::BagFrame& frame) {
    sink = sink + Touch(frame);
    return Status::Ok();
  };
  ros1::BagMappingOptions mapping;
  mapping.cameras = cameras;
  (void)ros1::ReadMappingBag(path, mapping, nullptr, Take);
  mapping.pose_topic = "/slam_pose";
  (void)ros1::ReadMappingBag(path, mapping, nullptr, Take);
  ros1::BagQueryOptions queries;
  queries.cameras = cameras;
  (void)ros1::ReadQueryBag(path, queries, nullptr, Take);
}

}  // namespace vireloc::fuzz
