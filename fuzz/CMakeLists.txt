# Fuzz targets for the loaders (fuzz_target.hpp). Each target is built twice over:
#   VIRELOC_FUZZ=ON (clang, ci/fuzz.sh): fuzz_<name>, a libFuzzer program;
#   the normal build with tests: vireloc_fuzz_replay_<name>, the same entry fed from
#   files, which ctest runs on tests/data/fuzz/<name>/ (tests/CMakeLists.txt).
# vireloc_fuzz_seeds writes the seeds that are not shipped files (ci/fuzz.sh).

add_library(vireloc_fuzz_support STATIC checksum_repair.cpp tiny_fixtures.cpp)
target_include_directories(vireloc_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vireloc_fuzz_support PUBLIC vireloc)
vireloc_warnings(vireloc_fuzz_support)

# vireloc_fuzz_target(<name> [TEXT] DEPS ...): TEXT targets take the input as the file.
set(VIRELOC_FUZZ_TARGETS "")
function(vireloc_fuzz_target name)
  cmake_parse_arguments(F "TEXT" "" "DEPS" ${ARGN})
  set(sources ${name}_fuzz.cpp fuzz_entry.cpp)
  if(F_TEXT)
    list(APPEND sources loader_bytes_identity.cpp)
  endif()
  if(VIRELOC_FUZZ)
    add_executable(fuzz_${name} ${sources})
    target_link_libraries(fuzz_${name} PRIVATE vireloc_fuzz_support ${F_DEPS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    vireloc_warnings(fuzz_${name})
  endif()
  if(VIRELOC_BUILD_TESTS)
    add_executable(vireloc_fuzz_replay_${name} ${sources} replay_main.cpp)
    target_link_libraries(vireloc_fuzz_replay_${name} PRIVATE vireloc_fuzz_support ${F_DEPS})
    set_target_properties(vireloc_fuzz_replay_${name} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    vireloc_warnings(vireloc_fuzz_replay_${name})
    # Every input that once broke a loader (and the known crashes of issue 20).
    set(inputs ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
    if(EXISTS ${inputs})
      add_test(NAME fuzz/replay_${name} COMMAND vireloc_fuzz_replay_${name} ${inputs})
    endif()
  endif()
  set(VIRELOC_FUZZ_TARGETS ${VIRELOC_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

# Most important first: what a robot loads at every boot, then what people type.
vireloc_fuzz_target(map)
vireloc_fuzz_target(vocabulary)
vireloc_fuzz_target(objects)
# The LMKS payload has no checksum of its own: its bytes go in as they are (TEXT).
vireloc_fuzz_target(map_points TEXT DEPS vireloc_internal)
vireloc_fuzz_target(grid_yaml TEXT)
vireloc_fuzz_target(grid_pgm TEXT)
vireloc_fuzz_target(keypoints TEXT)
vireloc_fuzz_target(camera_info TEXT)
vireloc_fuzz_target(image TEXT)
vireloc_fuzz_target(credibility_model TEXT)
if(VIRELOC_BUILD_SIM)
  vireloc_fuzz_target(scene TEXT DEPS vireloc_sim_world)
  vireloc_fuzz_target(scenario TEXT DEPS vireloc_sim_scenario)
  vireloc_fuzz_target(pcd TEXT DEPS vireloc_sim_localizer)
  if(VIRELOC_ROS)  # the ROS 1 bag reader (C++17, as ros/ is)
    vireloc_fuzz_target(bag TEXT DEPS vireloc_ros_bag)
    foreach(prefix fuzz_ vireloc_fuzz_replay_)
      if(TARGET ${prefix}bag)
        set_target_properties(${prefix}bag PROPERTIES CXX_STANDARD 17)
      endif()
    endforeach()
  endif()
  add_executable(vireloc_fuzz_seeds write_seeds.cpp)
  target_link_libraries(vireloc_fuzz_seeds PRIVATE vireloc_fuzz_support vireloc_sim_localizer vireloc_internal
    opencv_core opencv_imgcodecs)
  target_include_directories(vireloc_fuzz_seeds SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  set_target_properties(vireloc_fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  vireloc_warnings(vireloc_fuzz_seeds)
endif()
set(VIRELOC_FUZZ_TARGETS ${VIRELOC_FUZZ_TARGETS} PARENT_SCOPE)
