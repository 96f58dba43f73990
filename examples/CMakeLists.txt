# A program outside the project that uses the installed library:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
cmake_minimum_required(VERSION 3.25)
project(vkx3d_example LANGUAGES CXX)
find_package(vkx3d 0.1 REQUIRED)
add_executable(render render.cpp)
target_link_libraries(render PRIVATE vkx3d::vkx3d)
