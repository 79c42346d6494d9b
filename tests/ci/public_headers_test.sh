#!/usr/bin/env bash
# ctest `ci/public_headers`: every public header of the SDK compiles on its own, as
# C++17 (what most robot stacks build, ROS 2 Humble among them) and as C++20, with
# warnings as errors, against nothing but the headers and Eigen. A header that leans
# on another include, a C++20-only construct or an implementation type fails here.
#
#   tests/ci/public_headers_test.sh SOURCE_DIR BUILD_DIR CXX
set -euo pipefail
[ "$#" -eq 3 ] || { echo "usage: $0 SOURCE_DIR BUILD_DIR CXX" >&2; exit 2; }
source_dir="$1"
build="$2"
cxx="$3"
failed=0
count=0
for header in "$source_dir"/sdk/include/vireloc/*.hpp "$build"/sdk/include/vireloc/*.hpp; do
  name="vireloc/$(basename "$header")"
  for standard in c++17 c++20; do
    count=$((count + 1))
    if ! echo "#include \"$name\"" | "$cxx" -std=$standard -fsyntax-only -Wall -Wextra -Wpedantic -Werror \
        -I "$source_dir/sdk/include" -I "$build/sdk/include" -isystem /usr/include/eigen3 -x c++ - ; then
      echo "public_headers: FAIL: $name does not compile alone as $standard" >&2
      failed=$((failed + 1))
    fi
  done
done
echo "public_headers: $((count - failed)) of $count header compilations passed"
[ "$failed" -eq 0 ]
