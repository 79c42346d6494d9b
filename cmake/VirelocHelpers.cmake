# Small helpers shared by the module CMakeLists.

# Warnings for our own targets only (third-party headers are included as SYSTEM).
function(vireloc_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# vireloc_module(NAME <target> DIR <folder> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# A static library made of every .cpp below DIR. Each concern of the SDK is its own
# library so one half-written module never breaks the build of another.
function(vireloc_module)
  cmake_parse_arguments(M "" "NAME;DIR" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${M_DIR}/*.cpp)
  if(NOT sources)
    # A module not written yet: an interface target, so its users still link.
    add_library(${M_NAME} INTERFACE)
    target_link_libraries(${M_NAME} INTERFACE ${M_PUBLIC_DEPS})
    return()
  endif()
  add_library(${M_NAME} STATIC ${sources})
  set_target_properties(${M_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${M_NAME} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  vireloc_warnings(${M_NAME})
endfunction()

# vireloc_test_folder(<folder> DEPS ...): one Catch2 executable per test folder,
# named after the folder (tests/sdk/points -> test_sdk_points), every TEST_CASE
# registered with ctest.
function(vireloc_test_folder folder)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" name "test_${folder}")
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain ${T_DEPS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VIRELOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VIRELOC_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VIRELOC_DEFAULT_VOCABULARY_PATH="${VIRELOC_DEFAULT_VOCABULARY}")
  vireloc_warnings(${name})
  # --warn NoTests: a ctest entry whose name matches no test case fails instead of
  # passing silently (Catch2 splits test specs on commas and brackets).
  catch_discover_tests(${name} TEST_PREFIX "${folder}/" EXTRA_ARGS --warn NoTests
    PROPERTIES TIMEOUT 600)
endfunction()
