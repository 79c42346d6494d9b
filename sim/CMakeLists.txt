# The harness: world, rig, robot, primary-LiDAR stand-in, scenarios, CLI.
# Depends on the SDK and the renderers; nothing in sdk/ depends on it.

add_library(vireloc_sim_base INTERFACE)
target_include_directories(vireloc_sim_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(vireloc_sim_base INTERFACE VIRELOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The harness drives the SDK through its public API only (sdk/include); OpenCV reads and
# writes image files, Ceres refines the LiDAR stand-in's scan matches.
target_link_libraries(vireloc_sim_base INTERFACE vireloc yaml-cpp PkgConfig::LIBYAML nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc opencv_imgcodecs Ceres::ceres)
target_include_directories(vireloc_sim_base SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})

# What every harness module shares: the strict YAML reader, a run's time budget.
vireloc_module(NAME vireloc_sim_common DIR common
  PUBLIC_DEPS vireloc_sim_base)
vireloc_module(NAME vireloc_sim_world DIR world
  PUBLIC_DEPS vireloc_sim_common vireloc_render_common PRIVATE_DEPS assimp::assimp PkgConfig::MINIZIP opencv_imgcodecs opencv_imgproc)
vireloc_module(NAME vireloc_sim_rig DIR rig
  PUBLIC_DEPS vireloc_sim_common vireloc_sim_world vireloc_embree vireloc_osmesa)
# The LiDAR localizer stand-ins see what a robot's localizer sees (SDK LidarPoints and
# their own maps): no rig, no renderer, no Embree or OSMesa.
vireloc_module(NAME vireloc_sim_localizer DIR localizer
  PUBLIC_DEPS vireloc_sim_common)
vireloc_module(NAME vireloc_sim_scenario DIR scenario
  PUBLIC_DEPS vireloc_sim_localizer vireloc_sim_rig)

file(GLOB cli_sources CONFIGURE_DEPENDS cli/*.cpp)
add_executable(vireloc_cli ${cli_sources})
target_link_libraries(vireloc_cli PRIVATE vireloc_sim_scenario)
if(VIRELOC_ROS)  # `run --record-bag`, `map --bag` (ros/)
  target_link_libraries(vireloc_cli PRIVATE vireloc_ros_record vireloc_ros_bag)
  target_compile_definitions(vireloc_cli PRIVATE VIRELOC_WITH_ROS=1)
endif()
set_target_properties(vireloc_cli PROPERTIES OUTPUT_NAME vireloc
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
vireloc_warnings(vireloc_cli)
