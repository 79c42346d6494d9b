# Sanitizers and fuzzing for every target of the project (included before any target
# is defined, so the SDK, the harness, the tests and the tools all get the same flags;
# a sanitized library cannot be linked into an unsanitized program).
#
#   -DVIRELOC_SANITIZE=address,undefined   what ci/sanitize.sh builds (build-sanitize/)
#   -DVIRELOC_FUZZ=ON (clang only)         the libFuzzer targets of fuzz/ (ci/fuzz.sh)
set(VIRELOC_SANITIZE "" CACHE STRING
  "Comma-separated -fsanitize= list for every target (e.g. address,undefined); empty: none")
option(VIRELOC_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

if(VIRELOC_SANITIZE)
  # Frame pointers give ASan's reports whole stacks at -O1.
  add_compile_options(-fsanitize=${VIRELOC_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${VIRELOC_SANITIZE})
endif()
if(VIRELOC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VIRELOC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; libFuzzer's main only in the fuzz targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
