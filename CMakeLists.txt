cmake_minimum_required(VERSION 3.25)
project(vkx3d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -Wno-restrict: GCC 12 reports a false overlap in std::string's operator+ (GCC bug 105651).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

# VKX3D_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer over everything (`make
# test-asan`, build dir build-asan). Any UB report fails the program, not just prints.
option(VKX3D_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(VKX3D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false "may be used uninitialized" in <regex> and <functional> under ASan.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# VKX3D_FUZZ: only the libFuzzer target over parse, animate and flatten (no Vulkan, no GPU);
# needs clang (`make fuzz`, build dir build-fuzz).
option(VKX3D_FUZZ "Build the libFuzzer target only (clang)" OFF)
if(VKX3D_FUZZ)
  find_package(tinyxml2 REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
  find_package(Freetype REQUIRED)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
  add_executable(fuzz_scene tests/fuzz/fuzz_scene.cpp
    src/huge_pages.cpp src/base/url_resolver.cpp src/x3d/diagnostics.cpp src/x3d/fields.cpp src/x3d/long_attributes.cpp
    src/x3d/node_tables.cpp src/x3d/node_types.cpp src/x3d/parser.cpp src/x3d/parser_protos.cpp
    src/x3d/parser_inline.cpp src/scene/grouping.cpp
    src/scene/geometry.cpp src/scene/primitives.cpp src/scene/extrusion.cpp
    src/scene/elevation_grid.cpp src/scene/geometry2d.cpp src/scene/lines.cpp
    src/scene/triangulate.cpp src/scene/flatten.cpp src/scene/interpolators.cpp
    src/scene/animation.cpp src/scene/textures.cpp src/scene/materials.cpp src/scene/camera.cpp
    src/scene/world.cpp src/scene/text.cpp src/scene/text_layout.cpp src/scene/fonts.cpp src/scene/outline.cpp
    src/image/png.cpp src/image/png_encode.cpp src/image/deflate_runs.cpp src/image/icc.cpp src/image/mipmaps.cpp)
  target_include_directories(fuzz_scene PRIVATE src shaders ${STB_INCLUDE_DIR})
  target_compile_definitions(fuzz_scene PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
  target_compile_options(fuzz_scene PRIVATE -g -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_scene PRIVATE tinyxml2::tinyxml2 PkgConfig::LCMS2 ZLIB::ZLIB Freetype::Freetype)
  return()
endif()

find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(tinyxml2 REQUIRED)
find_package(glfw3 REQUIRED)
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
# Text: glyph outlines (libfreetype-dev); the fonts themselves are read at run time.
find_package(Freetype REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

# Shaders: GLSL -> SPIR-V -> C header (uint32_t array) in the build tree, at build time.
set(SHADER_HEADERS_DIR ${CMAKE_BINARY_DIR}/shaders)
set(SHADER_INCLUDES shaders/shared.h shaders/bindings.glsl shaders/lighting.glsl
    shaders/physical.glsl)
set(SHADER_HEADERS)
foreach(shader mesh.vert mesh.frag lines.vert background.vert background.frag)
  string(REPLACE "." "_" name ${shader})
  set(src ${CMAKE_SOURCE_DIR}/shaders/${shader})
  set(out ${SHADER_HEADERS_DIR}/${name}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SHADER_HEADERS_DIR}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 --quiet
            --vn ${name}_spv -o ${out} ${src}
    DEPENDS ${src} ${SHADER_INCLUDES}
    COMMENT "Compiling shader ${shader}")
  list(APPEND SHADER_HEADERS ${out})
endforeach()
# The mesh shaders again, precompiled for common feature sets (cmake/mesh_variants.cmake says
# why). Without spirv-opt (Debian: spirv-tools) the table is empty and every pipeline uses
# the full shaders with specialization constants: slower to make on lavapipe, same pictures.
find_program(SPIRV_OPT spirv-opt)
if(NOT SPIRV_OPT)
  message(STATUS "spirv-opt not found: mesh shaders not precompiled per feature set")
  set(SPIRV_OPT "")
endif()
set(MESH_VARIANTS ${SHADER_HEADERS_DIR}/mesh_variants.h)
add_custom_command(
  OUTPUT ${MESH_VARIANTS}
  COMMAND ${CMAKE_COMMAND} -DGLSLANG=$<TARGET_FILE:Vulkan::glslangValidator> -DSPIRV_OPT=${SPIRV_OPT}
          -DSRC=${CMAKE_SOURCE_DIR}/shaders -DOUT=${MESH_VARIANTS}
          -DWORK=${CMAKE_BINARY_DIR}/shader_variants -P ${CMAKE_SOURCE_DIR}/cmake/mesh_variants.cmake
  DEPENDS shaders/mesh.vert shaders/mesh.frag ${SHADER_INCLUDES} cmake/mesh_variants.cmake
  COMMENT "Precompiling the mesh shaders per feature set")
list(APPEND SHADER_HEADERS ${MESH_VARIANTS})
add_custom_target(shaders DEPENDS ${SHADER_HEADERS})

# Everything but main.cpp lives in one library so the tests link the same code.
add_library(vkx3d_core STATIC
  src/base/url_resolver.cpp
  src/x3d/diagnostics.cpp
  src/x3d/fields.cpp
  src/x3d/long_attributes.cpp
  src/x3d/node_tables.cpp
  src/x3d/node_types.cpp
  src/x3d/parser.cpp
  src/x3d/parser_protos.cpp
  src/x3d/parser_inline.cpp
  src/scene/geometry.cpp
  src/scene/grouping.cpp
  src/scene/primitives.cpp
  src/scene/extrusion.cpp
  src/scene/elevation_grid.cpp
  src/scene/geometry2d.cpp
  src/scene/lines.cpp
  src/scene/triangulate.cpp
  src/scene/flatten.cpp
  src/scene/interpolators.cpp
  src/scene/animation.cpp
  src/scene/textures.cpp
  src/scene/materials.cpp
  src/scene/camera.cpp
  src/scene/text.cpp
  src/scene/text_layout.cpp
  src/scene/fonts.cpp
  src/scene/outline.cpp
  src/scene/raycast.cpp
  src/scene/navigation.cpp
  src/scene/world.cpp
  src/gpu/device.cpp
  src/gpu/resources.cpp
  src/gpu/pipelines.cpp
  src/gpu/shader_features.cpp
  src/gpu/gpu_scene.cpp
  src/gpu/gpu_vertex.cpp
  src/gpu/renderer.cpp
  src/gpu/offscreen.cpp
  src/gpu/swapchain.cpp
  src/gpu/window.cpp
  src/gpu/window_input.cpp
  src/gpu/script.cpp
  src/image/png.cpp
  src/image/png_encode.cpp
  src/image/deflate_runs.cpp
  src/image/icc.cpp
  src/image/mipmaps.cpp
  src/image/compare.cpp
  src/image/font.cpp
  src/image/sheet.cpp
  src/options.cpp
  src/frame_writer.cpp
  src/huge_pages.cpp
  src/process_exit.cpp
  src/sequence.cpp
  src/stats.cpp
  src/batch.cpp
  src/probe.cpp
  src/diff_command.cpp
  src/file_watch.cpp
  src/preview.cpp
)
add_dependencies(vkx3d_core shaders)
if(VKX3D_SANITIZE)
  # Every program linking the core (vkx3d, each test) keeps the Vulkan drivers loaded at exit.
  target_sources(vkx3d_core INTERFACE ${CMAKE_SOURCE_DIR}/tests/sanitizer_keep.cpp)
endif()
target_include_directories(vkx3d_core PUBLIC src shaders ${SHADER_HEADERS_DIR} ${STB_INCLUDE_DIR})
target_compile_definitions(vkx3d_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                           VKX3D_VERSION="${PROJECT_VERSION}")
target_link_libraries(vkx3d_core PUBLIC Vulkan::Vulkan tinyxml2::tinyxml2 glfw PkgConfig::LCMS2 ZLIB::ZLIB
                      Freetype::Freetype)

add_executable(vkx3d src/main.cpp)
target_link_libraries(vkx3d PRIVATE vkx3d_core)

enable_testing()
add_subdirectory(tests)
