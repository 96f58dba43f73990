# The Python extension vkx3d._vkx3d (nanobind) over libvkx3d, built by `pip install .`
# (pyproject.toml). libvkx3d comes from an existing build tree when vkx3d_DIR names one
# (`make test` passes its own: pip install --config-settings=cmake.define.vkx3d_DIR=$PWD/build), else this
# repository is configured and its library built here first. The wheel carries libvkx3d.so
# beside the extension, which finds it through RPATH $ORIGIN.
cmake_minimum_required(VERSION 3.25)
project(vkx3d_python LANGUAGES CXX)

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

if(NOT vkx3d_DIR)
  set(library_build ${CMAKE_BINARY_DIR}/libvkx3d)
  message(STATUS "vkx3d_DIR not given: building libvkx3d in ${library_build}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/.. -B ${library_build}
                          -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=Release
                  COMMAND_ERROR_IS_FATAL ANY)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${library_build} --target libvkx3d
                  COMMAND_ERROR_IS_FATAL ANY)
  set(vkx3d_DIR ${library_build})
endif()
find_package(vkx3d CONFIG REQUIRED)

nanobind_add_module(_vkx3d NB_STATIC src/module.cpp)
target_link_libraries(_vkx3d PRIVATE vkx3d::vkx3d)
set_target_properties(_vkx3d PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS _vkx3d LIBRARY DESTINATION vkx3d)
# The library under its SONAME (what the extension asks the loader for), as a plain file:
# a wheel holds no symlinks.
install(CODE "file(COPY_FILE \"$<TARGET_FILE:vkx3d::vkx3d>\"
                   \"\${CMAKE_INSTALL_PREFIX}/vkx3d/$<TARGET_SONAME_FILE_NAME:vkx3d::vkx3d>\")")
