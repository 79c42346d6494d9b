# A robot's own project embedding vireloc: nothing but the installed package.
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<vireloc prefix>
cmake_minimum_required(VERSION 3.16)
project(vireloc_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vireloc CONFIG REQUIRED)

add_executable(vireloc_embed_example embed_example.cpp)
target_link_libraries(vireloc_embed_example PRIVATE vireloc::vireloc)
