# The ROS 1 adapter: a thin layer over the SDK (and, for recording, the simulator's
# session recorder), built only when Debian's ROS 1 packages are found (ci/bootstrap.sh
# installs them). A ROS 2 port replaces this folder and nothing else.
#   messages/  ROS messages <-> SDK types
#   bag/       reading a robot's bag for the Mapper and the Relocalizer (SDK only)
#   record/    a scenario run written as a bag (`vireloc run --record-bag`; the simulator)
#   node/      vireloc_node: relocalization on a live robot (/initialpose)

add_library(vireloc_ros_base INTERFACE)
target_include_directories(vireloc_ros_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)

vireloc_module(NAME vireloc_ros_messages DIR messages
  PUBLIC_DEPS vireloc_ros_base vireloc Ros1::bag opencv_core opencv_imgproc opencv_imgcodecs)
vireloc_module(NAME vireloc_ros_bag DIR bag PUBLIC_DEPS vireloc_ros_messages)
vireloc_module(NAME vireloc_ros_record DIR record
  PUBLIC_DEPS vireloc_ros_messages vireloc_sim_rig)
# The node: its library (parameters, the node class) and the executable.
file(GLOB node_sources CONFIGURE_DEPENDS node/*.cpp)
list(FILTER node_sources EXCLUDE REGEX "node_main\\.cpp$")
add_library(vireloc_ros_node STATIC ${node_sources})
target_link_libraries(vireloc_ros_node PUBLIC vireloc_ros_bag Ros1::node)
vireloc_warnings(vireloc_ros_node)
add_executable(vireloc_node node/node_main.cpp)
target_link_libraries(vireloc_node PRIVATE vireloc_ros_node)
set_target_properties(vireloc_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
vireloc_warnings(vireloc_node)

# ROS 1's generated messages use std::allocator<void>::rebind, gone in C++20; the
# adapter's headers include no ROS header, so the rest of the build stays C++20.
set_target_properties(vireloc_ros_messages vireloc_ros_bag vireloc_ros_record vireloc_ros_node
  vireloc_node PROPERTIES CXX_STANDARD 17)

# The node as roslaunch finds it (the catkin layout): lib/vireloc/vireloc_node beside
# share/vireloc/package.xml and its launch file. `cmake --install BUILD --component ros`.
install(TARGETS vireloc_node RUNTIME DESTINATION lib/vireloc COMPONENT ros)
install(FILES package.xml DESTINATION share/vireloc COMPONENT ros)
install(FILES launch/vireloc.launch DESTINATION share/vireloc/launch COMPONENT ros)
# roslaunch looks for lib/<package>/ only under /usr and under CMAKE_PREFIX_PATH entries
# holding catkin's marker file, which catkin's own installs write too.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker "")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/catkin_marker DESTINATION . RENAME .catkin COMPONENT ros)
