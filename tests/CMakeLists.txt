# Catch2 v2 tests, one executable per folder (mirroring the source tree), every
# TEST_CASE registered with ctest.

# The SDK's tests reach its private stages too (vireloc_internal); the harness's only
# the public API.
foreach(folder common points objects planning map relocalization mapping)
  vireloc_test_folder(sdk/${folder} DEPS vireloc_internal)
endforeach()
# The public API: each header alone as C++17 and C++20; the Doxygen reference clean.
add_test(NAME ci/public_headers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/public_headers_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CXX_COMPILER})
find_program(VIRELOC_DOXYGEN doxygen)
if(VIRELOC_DOXYGEN)
  add_test(NAME ci/doxygen COMMAND ${CMAKE_COMMAND} -E env ${VIRELOC_DOXYGEN} docs/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  # A missing tool must not pass: the test runs and says why it fails.
  add_test(NAME ci/doxygen COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found: ci/bootstrap.sh installs it")
  set_tests_properties(ci/doxygen PROPERTIES WILL_FAIL OFF PASS_REGULAR_EXPRESSION "^$")
endif()

if(VIRELOC_BUILD_SIM)
  vireloc_test_folder(renderers DEPS vireloc_embree vireloc_osmesa)
  vireloc_test_folder(sim/common DEPS vireloc_sim_common)
  vireloc_test_folder(sim/world DEPS vireloc_sim_world)
  vireloc_test_folder(sim/rig DEPS vireloc_sim_rig)
  vireloc_test_folder(sim/localizer DEPS vireloc_sim_localizer vireloc_sim_rig)
  vireloc_test_folder(sim/scenario DEPS vireloc_sim_scenario)
  # Issue 5: a fast scenario's report.html opens in headless Chromium and shows its plots.
  add_test(NAME ci/report_screenshot
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/report_screenshot_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_screenshot)
  set_tests_properties(ci/report_screenshot PROPERTIES TIMEOUT 300)
  add_test(NAME ci/regression_signal
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/regression_signal_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/regression_signal)
  set_tests_properties(ci/regression_signal PROPERTIES TIMEOUT 600)
  add_test(NAME ci/cli_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/cli_help_test.sh $<TARGET_FILE:vireloc_cli>)
  add_test(NAME ci/cli_bad_files
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/cli_bad_files_test.sh $<TARGET_FILE:vireloc_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_files ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(ci/cli_bad_files PROPERTIES TIMEOUT 120)
  # Issue 22: an emitted sweep run by GNU parallel and by a real single-node Slurm, then
  # collected, equals the local sweep; killed runs read as missing. The Slurm test exits
  # 77 (skipped, never passed) when Slurm cannot start on the machine.
  add_test(NAME ci/sweep_parallel
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/sweep_parallel_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_parallel)
  set_tests_properties(ci/sweep_parallel PROPERTIES TIMEOUT 600)
  add_test(NAME ci/sweep_slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/sweep_slurm_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm)
  set_tests_properties(ci/sweep_slurm PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  # Every command over every input of tests/data/fuzz/: no signal, no hang, exit 0-3.
  add_test(NAME ci/cli_fuzz_inputs
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/cli_fuzz_inputs_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_fuzz_inputs)
  set_tests_properties(ci/cli_fuzz_inputs PROPERTIES TIMEOUT 600)
  # The SDK as a robot gets it: installed, found with find_package, linked by a program
  # that knows nothing of this build (examples/embed).
  add_test(NAME ci/embed_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/embed_example_test.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/embed_example)
  set_tests_properties(ci/embed_example PROPERTIES TIMEOUT 600)
endif()
# The ROS 1 adapter (issue 21), where it is built.
if(VIRELOC_ROS)
  vireloc_test_folder(ros DEPS vireloc_ros_record vireloc_ros_bag)
  # ROS 1's message headers need C++17 (ros/CMakeLists.txt).
  set_target_properties(test_ros PROPERTIES CXX_STANDARD 17)
  add_test(NAME ci/ros_bag_roundtrip
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/ros_bag_roundtrip_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ros_bag_roundtrip)
  set_tests_properties(ci/ros_bag_roundtrip PROPERTIES TIMEOUT 600)
  add_test(NAME ci/ros_node
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/ros_node_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ros_node)
  set_tests_properties(ci/ros_node PROPERTIES TIMEOUT 600)
endif()
if(VIRELOC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
