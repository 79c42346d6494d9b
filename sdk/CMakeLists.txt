# libvireloc: what a robot links. Depends on OpenCV, Eigen, Ceres and OMPL only;
# nothing here may include sim/ or renderers/.

# OMPL ships variables only; wrap them in a target so modules link it like the others.
add_library(vireloc_ompl INTERFACE)
target_include_directories(vireloc_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(vireloc_ompl INTERFACE ${OMPL_LIBRARIES})

set(VIRELOC_OPENCV opencv_core opencv_imgproc opencv_features2d opencv_calib3d opencv_imgcodecs opencv_dnn)

vireloc_module(NAME vireloc_core DIR src/common
  PUBLIC_DEPS Eigen3::Eigen opencv_core)
target_include_directories(vireloc_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
target_include_directories(vireloc_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

vireloc_module(NAME vireloc_points DIR src/points
  PUBLIC_DEPS vireloc_core opencv_features2d opencv_imgproc)

vireloc_module(NAME vireloc_objects DIR src/objects
  PUBLIC_DEPS vireloc_core opencv_calib3d opencv_dnn opencv_imgproc Ceres::ceres)

vireloc_module(NAME vireloc_planning DIR src/planning
  PUBLIC_DEPS vireloc_core vireloc_ompl opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)

vireloc_module(NAME vireloc_map DIR src/map
  PUBLIC_DEPS vireloc_points vireloc_objects)

# The umbrella target a robot links.
add_library(vireloc INTERFACE)
target_link_libraries(vireloc INTERFACE vireloc_core vireloc_points vireloc_objects
  vireloc_planning vireloc_map)
add_library(vireloc::vireloc ALIAS vireloc)

install(DIRECTORY include/vireloc DESTINATION include)
install(TARGETS vireloc_core vireloc_points vireloc_objects vireloc_planning vireloc_map
  ARCHIVE DESTINATION lib)
