# Finds Debian's ROS 1 (Noetic-era 1.15/1.16 packages of bookworm) for the ros/ adapter.
# Debian ships pkg-config files for most ROS libraries, but rosbag_storage's names a
# pluginlib.pc that does not exist, and pluginlib, class_loader and their ROS 2 helpers
# install their headers one level down (/usr/include/pluginlib/pluginlib/...); so the
# paths are found here one by one instead.
#
# Defines Ros1_FOUND and, when found, the imported targets
#   Ros1::bag   reading and writing bags: rosbag_storage, the message headers,
#               cv_bridge and tf2's BufferCore (no ROS master needed)
#   Ros1::node  a node: roscpp, tf2_ros and topic_tools, on top of Ros1::bag

include(FindPackageHandleStandardArgs)

find_path(Ros1_ROSBAG_INCLUDE_DIR rosbag/bag.h)
find_path(Ros1_MSGS_INCLUDE_DIR sensor_msgs/Image.h)
find_path(Ros1_GEOMETRY_MSGS_INCLUDE_DIR geometry_msgs/PoseWithCovarianceStamped.h)
find_path(Ros1_NAV_MSGS_INCLUDE_DIR nav_msgs/Odometry.h)
find_path(Ros1_TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
find_path(Ros1_TF2_INCLUDE_DIR tf2/buffer_core.h)
find_path(Ros1_CV_BRIDGE_INCLUDE_DIR cv_bridge/cv_bridge.h)
find_path(Ros1_PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(Ros1_CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_path(Ros1_AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp
          PATH_SUFFIXES ament_index_cpp)
find_path(Ros1_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(Ros1_RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils)
find_path(Ros1_ROSCPP_INCLUDE_DIR ros/node_handle.h)
find_path(Ros1_TF2_ROS_INCLUDE_DIR tf2_ros/transform_broadcaster.h)
find_path(Ros1_TOPIC_TOOLS_INCLUDE_DIR topic_tools/shape_shifter.h)

set(_ros1_bag_libraries rosbag_storage roscpp_serialization rostime cpp_common cv_bridge
    class_loader console_bridge roslz4 tf2)
set(_ros1_node_libraries roscpp rosconsole xmlrpcpp tf2_ros topic_tools message_filters)
set(_ros1_library_vars)
foreach(name IN LISTS _ros1_bag_libraries _ros1_node_libraries)
  find_library(Ros1_${name}_LIBRARY ${name})
  list(APPEND _ros1_library_vars Ros1_${name}_LIBRARY)
endforeach()

find_package_handle_standard_args(Ros1
  REQUIRED_VARS Ros1_ROSBAG_INCLUDE_DIR Ros1_MSGS_INCLUDE_DIR Ros1_GEOMETRY_MSGS_INCLUDE_DIR
                Ros1_NAV_MSGS_INCLUDE_DIR Ros1_TF2_MSGS_INCLUDE_DIR Ros1_TF2_INCLUDE_DIR
                Ros1_CV_BRIDGE_INCLUDE_DIR Ros1_PLUGINLIB_INCLUDE_DIR
                Ros1_CLASS_LOADER_INCLUDE_DIR Ros1_AMENT_INDEX_INCLUDE_DIR
                Ros1_RCPPUTILS_INCLUDE_DIR Ros1_RCUTILS_INCLUDE_DIR Ros1_ROSCPP_INCLUDE_DIR
                Ros1_TF2_ROS_INCLUDE_DIR Ros1_TOPIC_TOOLS_INCLUDE_DIR ${_ros1_library_vars})

if(Ros1_FOUND AND NOT TARGET Ros1::bag)
  find_package(Boost REQUIRED COMPONENTS filesystem system)
  add_library(Ros1::bag INTERFACE IMPORTED GLOBAL)
  # SYSTEM: ROS 1's headers are not warning-clean under C++20.
  target_include_directories(Ros1::bag SYSTEM INTERFACE
    ${Ros1_ROSBAG_INCLUDE_DIR} ${Ros1_MSGS_INCLUDE_DIR} ${Ros1_CV_BRIDGE_INCLUDE_DIR}
    ${Ros1_PLUGINLIB_INCLUDE_DIR} ${Ros1_CLASS_LOADER_INCLUDE_DIR}
    ${Ros1_AMENT_INDEX_INCLUDE_DIR} ${Ros1_RCPPUTILS_INCLUDE_DIR} ${Ros1_RCUTILS_INCLUDE_DIR})
  foreach(name IN LISTS _ros1_bag_libraries)
    target_link_libraries(Ros1::bag INTERFACE ${Ros1_${name}_LIBRARY})
  endforeach()
  # bag_structure.cpp decompresses chunks itself: roslz4 (above) and libbz2.
  find_package(BZip2 REQUIRED)
  target_link_libraries(Ros1::bag INTERFACE Boost::filesystem Boost::system BZip2::BZip2)

  add_library(Ros1::node INTERFACE IMPORTED GLOBAL)
  target_include_directories(Ros1::node SYSTEM INTERFACE ${Ros1_ROSCPP_INCLUDE_DIR}
                             ${Ros1_TF2_ROS_INCLUDE_DIR} ${Ros1_TOPIC_TOOLS_INCLUDE_DIR})
  foreach(name IN LISTS _ros1_node_libraries)
    target_link_libraries(Ros1::node INTERFACE ${Ros1_${name}_LIBRARY})
  endforeach()
  target_link_libraries(Ros1::node INTERFACE Ros1::bag)
endif()
