// Fuzz target `pcd`: LoadPointCloudPcd, the 3D LiDAR map reader (lidar_map.pcd).
#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "sim/localizer/ndt_point_cloud_3d.hpp"

namespace vireloc::fuzz {

void Exercise(const std::vector<std::uint8_t>& file) {
  (void)sim::LoadPointCloudPcd(WriteScratch("cloud.pcd", file.data(), file.size()));
}

}  // namespace vireloc::fuzz
