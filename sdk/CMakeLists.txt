# libvireloc: what a robot links. Depends on OpenCV, Eigen, Ceres and OMPL only;
# nothing here may include sim/ or renderers/.
#
# One library (static by default, shared with BUILD_SHARED_LIBS=ON) made of every .cpp
# below src/. Its public headers are include/vireloc/; src/ is private: only the SDK's
# own tests and benches reach it, through vireloc_internal (never installed).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# OMPL ships variables only; wrap them in a target so the library links it like the
# others. It is exported with the library (the paths are Debian's).
add_library(vireloc_ompl INTERFACE)
target_include_directories(vireloc_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(vireloc_ompl INTERFACE ${OMPL_LIBRARIES})

file(GLOB_RECURSE vireloc_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(vireloc ${vireloc_sources})
add_library(vireloc::vireloc ALIAS vireloc)
set_target_properties(vireloc PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME vireloc)
target_compile_features(vireloc PUBLIC cxx_std_17)
target_include_directories(vireloc
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(vireloc SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Public headers use Eigen only; everything else is an implementation detail.
target_link_libraries(vireloc
  PUBLIC Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_features2d opencv_calib3d opencv_imgcodecs opencv_dnn
          Ceres::ceres vireloc_ompl nlohmann_json::nlohmann_json)
vireloc_warnings(vireloc)

# vireloc/version.hpp from the project version.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/vireloc/version.hpp @ONLY)

# The SDK's own tests and benches test private stages too.
add_library(vireloc_internal INTERFACE)
target_include_directories(vireloc_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(vireloc_internal SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vireloc_internal INTERFACE vireloc opencv_core opencv_imgproc
  opencv_features2d opencv_calib3d opencv_imgcodecs opencv_dnn Ceres::ceres vireloc_ompl
  nlohmann_json::nlohmann_json)

# The default ORB vocabulary, trained once from real photographs shipped by Debian
# packages (mate-backgrounds, opencv-doc) -- never from our scenes' wallpapers.
# It is rebuilt only when it is missing or the recipe below changes: the command
# depends on a parameter file (rewritten only when its content changes), not on the
# training tool, so recompiling the library does not retrain.
set(VIRELOC_VOCAB_FORMAT_VERSION 1)  # must equal Vocabulary::kFormatVersion
set(VIRELOC_VOCAB_NAME orb_k10_l5.vvoc)
set(VIRELOC_VOCAB_ARGS --k 10 --levels 5 --features 1500 --max-side 1280
  --max-descriptors 200000 --seed 20261214)
set(VIRELOC_VOCAB_FOLDERS /usr/share/backgrounds/mate /usr/share/doc/opencv-doc/examples/data)
set(VIRELOC_DEFAULT_VOCABULARY ${PROJECT_BINARY_DIR}/vocabulary/${VIRELOC_VOCAB_NAME})
file(GLOB_RECURSE vireloc_vocab_images LIST_DIRECTORIES false
  /usr/share/backgrounds/mate/*.jpg /usr/share/backgrounds/mate/*.png
  /usr/share/doc/opencv-doc/examples/data/*.jpg /usr/share/doc/opencv-doc/examples/data/*.png)
list(SORT vireloc_vocab_images)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/vocabulary/orb_k10_l5.recipe CONTENT
  "format ${VIRELOC_VOCAB_FORMAT_VERSION}\nargs ${VIRELOC_VOCAB_ARGS}\nimages ${vireloc_vocab_images}\n")
add_executable(vireloc_train_default_vocabulary tools/train_default_vocabulary.cpp)
target_link_libraries(vireloc_train_default_vocabulary PRIVATE vireloc)
vireloc_warnings(vireloc_train_default_vocabulary)
add_custom_command(OUTPUT ${VIRELOC_DEFAULT_VOCABULARY}
  COMMAND vireloc_train_default_vocabulary --out ${VIRELOC_DEFAULT_VOCABULARY}
    --format-version ${VIRELOC_VOCAB_FORMAT_VERSION} ${VIRELOC_VOCAB_ARGS} ${VIRELOC_VOCAB_FOLDERS}
  DEPENDS ${PROJECT_BINARY_DIR}/vocabulary/orb_k10_l5.recipe
  COMMENT "Training the default ORB vocabulary (only when missing or its recipe changed)"
  VERBATIM)
add_custom_target(vireloc_default_vocabulary ALL DEPENDS ${VIRELOC_DEFAULT_VOCABULARY})

# Where Vocabulary::LoadDefault looks (default_vocabulary.cpp): $VIRELOC_VOCABULARY,
# the installed package's share folder, this build tree's copy, the configured prefix.
set_property(SOURCE src/points/default_vocabulary.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  VIRELOC_BUILD_TREE_VOCABULARY="${VIRELOC_DEFAULT_VOCABULARY}"
  VIRELOC_INSTALLED_VOCABULARY="${CMAKE_INSTALL_FULL_DATADIR}/vireloc/${VIRELOC_VOCAB_NAME}")
set(VIRELOC_DEFAULT_VOCABULARY ${VIRELOC_DEFAULT_VOCABULARY} PARENT_SCOPE)

# --- The package: find_package(vireloc CONFIG) and pkg-config -----------------------
set(VIRELOC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vireloc)
install(DIRECTORY include/vireloc ${CMAKE_CURRENT_BINARY_DIR}/include/vireloc
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS vireloc vireloc_ompl EXPORT virelocTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT virelocTargets NAMESPACE vireloc:: DESTINATION ${VIRELOC_CMAKE_DIR})
install(FILES ${VIRELOC_DEFAULT_VOCABULARY} DESTINATION ${CMAKE_INSTALL_DATADIR}/vireloc)
configure_package_config_file(cmake/virelocConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/virelocConfig.cmake
  INSTALL_DESTINATION ${VIRELOC_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/virelocConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/virelocConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/virelocConfigVersion.cmake DESTINATION ${VIRELOC_CMAKE_DIR})
configure_file(cmake/vireloc.pc.in ${CMAKE_CURRENT_BINARY_DIR}/vireloc.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vireloc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
