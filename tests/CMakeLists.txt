# Catch2 v2 tests, one executable per folder (mirroring the source tree), every
# TEST_CASE registered with ctest.

vireloc_test_folder(sdk/common DEPS vireloc_core)
vireloc_test_folder(sdk/points DEPS vireloc_points vireloc_map)
vireloc_test_folder(sdk/objects DEPS vireloc_objects vireloc_map)
vireloc_test_folder(sdk/planning DEPS vireloc_planning)
vireloc_test_folder(sdk/map DEPS vireloc_map)
if(VIRELOC_BUILD_SIM)
  vireloc_test_folder(renderers DEPS vireloc_embree vireloc_osmesa)
  vireloc_test_folder(sim/world DEPS vireloc_sim_world)
  vireloc_test_folder(sim/rig DEPS vireloc_sim_rig)
  vireloc_test_folder(sim/localizer DEPS vireloc_sim_localizer)
  vireloc_test_folder(sim/scenario DEPS vireloc_sim_scenario)
  # Issue 5: a fast scenario's report.html opens in headless Chromium and shows its plots.
  add_test(NAME ci/report_screenshot
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ci/report_screenshot_test.sh $<TARGET_FILE:vireloc_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_screenshot)
  set_tests_properties(ci/report_screenshot PROPERTIES TIMEOUT 300)
endif()
if(VIRELOC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
