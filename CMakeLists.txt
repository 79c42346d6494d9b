cmake_minimum_required(VERSION 3.25)
project(vireloc VERSION 0.1.0 LANGUAGES C CXX)

# One build for everything. The SDK (sdk/) is what a robot links and depends only on
# OpenCV, Eigen, Ceres and OMPL; the simulator, renderers, tests and benchmarks are
# optional so a robot can build the SDK alone with -DVIRELOC_BUILD_SIM=OFF.
option(VIRELOC_BUILD_SIM "Build the simulator, renderers and CLI (needs Embree, OSMesa, assimp)" ON)
option(VIRELOC_BUILD_TESTS "Build the Catch2 tests" ON)
option(VIRELOC_BUILD_BENCH "Build the benchmarks" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/VirelocHelpers.cmake)
include(cmake/VirelocSanitize.cmake)

# Imported targets are directory-scoped: find everything once, here.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d calib3d imgcodecs dnn)
find_package(Ceres 2 REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(nlohmann_json 3 REQUIRED)
if(VIRELOC_BUILD_SIM)
  find_package(embree 3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
  find_package(assimp 5 REQUIRED)
  # The SweetHome3D furniture packs are ZIP files; the world reads them in place.
  pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET GLOBAL minizip)
  find_package(yaml-cpp REQUIRED)
  # libyaml checks a file's syntax before yaml-cpp builds its nodes (strict_yaml.cpp).
  pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET GLOBAL yaml-0.1)
endif()
if(VIRELOC_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()

add_subdirectory(sdk)
if(VIRELOC_BUILD_SIM)
  add_subdirectory(renderers)
  add_subdirectory(sim)
endif()
if(VIRELOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The fuzz targets (VIRELOC_FUZZ), and with the tests their replay programs.
if(VIRELOC_FUZZ OR VIRELOC_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
