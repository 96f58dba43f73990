cmake_minimum_required(VERSION 3.25)
project(vkx3d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Every layer also goes into libvkx3d.so: position-independent code, and only the public API
# (VKX3D_API in include/vkx3d/vkx3d.h) exported from it.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
# -fPIC lets every default-visibility function be interposed at load time, so GCC would not
# inline the standard library's templates across calls as it does in the -fPIE binary; no
# symbol of vkx3d is ever interposed, so the code can be the executable's.
add_compile_options(-fno-semantic-interposition)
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

# Sources of the layers without Vulkan (base, image, x3d, scene): the libraries below and the
# fuzz target build them.
set(VKX3D_BASE_SOURCES src/base/data_url.cpp src/base/huge_pages.cpp src/base/url_resolver.cpp)
set(VKX3D_IMAGE_SOURCES
  src/image/png.cpp src/image/png_encode.cpp src/image/deflate_runs.cpp src/image/icc.cpp
  src/image/mipmaps.cpp src/image/compare.cpp src/image/font.cpp src/image/sheet.cpp)
set(VKX3D_SCENE_SOURCES
  src/x3d/diagnostics.cpp src/x3d/fields.cpp src/x3d/long_attributes.cpp src/x3d/node_tables.cpp
  src/x3d/node_types.cpp src/x3d/parser.cpp src/x3d/front_end.cpp src/x3d/xml_front_end.cpp src/x3d/classic_front_end.cpp src/x3d/json_front_end.cpp src/x3d/gltf_front_end.cpp src/x3d/gltf_accessors.cpp src/x3d/gltf_animations.cpp src/x3d/gltf_decompress.cpp src/x3d/gltf_materials.cpp src/x3d/gltf_scenes.cpp src/x3d/gltf_tree.cpp src/x3d/tiny_gltf.cpp src/x3d/units.cpp src/x3d/scene_builder.cpp
  src/x3d/scene_builder_protos.cpp src/x3d/scene_builder_inline.cpp
  src/x3d/script_node.cpp src/x3d/scene_builder_script.cpp src/x3d/xml_writer.cpp
  src/scene/geometry.cpp src/scene/grouping.cpp src/scene/primitives.cpp src/scene/extrusion.cpp
  src/scene/elevation_grid.cpp src/scene/geometry2d.cpp src/scene/lines.cpp
  src/scene/triangulate.cpp src/scene/flatten.cpp src/scene/interpolators.cpp
  src/scene/animation.cpp src/scene/event_utilities.cpp src/scene/event_stepping.cpp src/scene/followers.cpp
  src/scene/environment_sensors.cpp src/scene/pointing_sensors.cpp src/scene/drag_sensors.cpp src/scene/key_sensors.cpp
  src/scene/script_runtime.cpp src/scene/script_browser.cpp src/scene/script_nodes.cpp src/scene/script_values.cpp src/scene/script_prelude.cpp src/scene/textures.cpp src/scene/cube_maps.cpp src/scene/flatten_textures.cpp src/scene/environment_light.cpp src/scene/background_binding.cpp src/scene/image_based_light.cpp src/scene/texel_sampling.cpp src/scene/texture_sampling.cpp src/scene/materials.cpp src/scene/multi_texture.cpp src/scene/camera.cpp
  src/scene/text.cpp src/scene/text_layout.cpp src/scene/fonts.cpp src/scene/outline.cpp
  src/scene/tone_mapping.cpp
  src/scene/shadows.cpp src/scene/texture_generation.cpp
  src/scene/raycast.cpp src/scene/navigation.cpp src/scene/world.cpp src/scene/probe.cpp src/scene/probe_format.cpp src/scene/clip_planes.cpp src/scene/layers.cpp src/scene/placement.cpp)

# VKX3D_TSAN: ThreadSanitizer over everything (`make test-tsan`, build dir build-tsan); the
# tests without a device run (tests/CMakeLists.txt says why).
option(VKX3D_TSAN "Build with -fsanitize=thread" OFF)
if(VKX3D_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

include(cmake/duktape.cmake)

# VKX3D_FUZZ: only the libFuzzer target over parse, animate and flatten (no Vulkan, no GPU);
# needs clang (`make fuzz`, build dir build-fuzz).
option(VKX3D_FUZZ "Build the libFuzzer target only (clang)" OFF)
if(VKX3D_FUZZ)
  find_package(tinyxml2 REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
  find_package(Freetype REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
  find_package(draco REQUIRED)
  find_package(meshoptimizer REQUIRED)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
  add_executable(fuzz_scene tests/fuzz/fuzz_scene.cpp ${VKX3D_BASE_SOURCES} ${VKX3D_IMAGE_SOURCES}
                 ${VKX3D_SCENE_SOURCES} $<TARGET_OBJECTS:vkx3d_duktape>)
  target_include_directories(fuzz_scene BEFORE PRIVATE ${DUKTAPE_DIR})
  target_include_directories(fuzz_scene PRIVATE src include shaders ${STB_INCLUDE_DIR})
  target_compile_definitions(fuzz_scene PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                             VKX3D_VERSION="${PROJECT_VERSION}")
  target_compile_options(fuzz_scene PRIVATE -g -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_scene PRIVATE tinyxml2::tinyxml2 PkgConfig::LCMS2 ZLIB::ZLIB Freetype::Freetype
                        nlohmann_json::nlohmann_json draco::draco meshoptimizer::meshoptimizer)
  return()
endif()

include(GNUInstallDirs)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(tinyxml2 REQUIRED)
find_package(glfw3 REQUIRED)
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
# Text: glyph outlines (libfreetype-dev); the fonts themselves are read at run time.
find_package(Freetype REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)  # the JSON front end (header only)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)  # the glTF front end (libtinygltf-dev)
# glTF's compressed geometry (x3d/gltf_decompress.h): libdraco-dev, libmeshoptimizer-dev.
find_package(draco REQUIRED)
find_package(meshoptimizer REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

# Shaders: GLSL -> SPIR-V -> C header (uint32_t array) in the build tree, at build time.
set(SHADER_HEADERS_DIR ${CMAKE_BINARY_DIR}/shaders)
set(SHADER_INCLUDES shaders/shared.h shaders/bindings.glsl shaders/lighting.glsl
    shaders/physical.glsl shaders/tone_mapping.glsl)
set(SHADER_HEADERS)
foreach(shader mesh.vert mesh.frag lines.vert background.vert background.frag shadow.vert
        fullscreen.vert oit_compose.frag environment_filter.frag)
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
# mesh.frag again with a define: OIT, its fragments into --oit's two targets (gpu/oit.h);
# POINT_SPRITES, points of PointProperties covering a share of each pixel's samples
# (gl_SampleMask), which only their pipelines pay for.
foreach(build oit:OIT points:POINT_SPRITES)
  string(REPLACE ":" ";" parts ${build})
  list(GET parts 0 stem)
  list(GET parts 1 define)
  set(out ${SHADER_HEADERS_DIR}/mesh_${stem}_frag.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SHADER_HEADERS_DIR}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 --quiet -D${define} -S frag
            --vn mesh_${stem}_frag_spv -o ${out} ${CMAKE_SOURCE_DIR}/shaders/mesh.frag
    DEPENDS shaders/mesh.frag ${SHADER_INCLUDES}
    COMMENT "Compiling shader mesh.frag with ${define}")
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

# The layers, bottom up, each a library that links only the layers below it, so what a layer
# may use is what it links: base (utilities) <- image <- x3d + scene (no Vulkan) <- gpu
# (Vulkan) <- window (GLFW) <- app (the command line). `vkx3d diff` (vkx3d_diff) links image
# only. The source lists are shared with the fuzz target above.
add_library(vkx3d_base STATIC ${VKX3D_BASE_SOURCES})
add_library(vkx3d_image STATIC ${VKX3D_IMAGE_SOURCES})
add_library(vkx3d_scene STATIC ${VKX3D_SCENE_SOURCES})
add_library(vkx3d_gpu STATIC
  src/gpu/device.cpp
  src/gpu/resources.cpp
  src/gpu/pipelines.cpp
  src/gpu/shader_features.cpp
  src/gpu/shadow_maps.cpp src/gpu/oit.cpp src/gpu/fullscreen_pipeline.cpp src/gpu/environment_maps.cpp src/gpu/scene_pass.cpp src/gpu/cube_captures.cpp
  src/gpu/gpu_scene.cpp src/gpu/texture_upload.cpp
  src/gpu/gpu_vertex.cpp
  src/gpu/renderer.cpp
  src/gpu/offscreen.cpp
  src/gpu/script.cpp
)
add_library(vkx3d_window STATIC
  src/gpu/swapchain.cpp
  src/gpu/window.cpp
  src/gpu/window_input.cpp
  src/gpu/window_controls.cpp
)
add_library(vkx3d_diff STATIC src/app/diff_command.cpp)
add_library(vkx3d_app STATIC
  src/app/options.cpp
  src/app/frame_writer.cpp
  src/app/process_exit.cpp
  src/app/process_memory.cpp
  src/app/sequence.cpp
  src/app/stats.cpp
  src/app/batch.cpp
  src/app/file_watch.cpp
  src/app/preview.cpp
)
target_include_directories(vkx3d_base PUBLIC src include)
target_compile_definitions(vkx3d_base PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                           VKX3D_VERSION="${PROJECT_VERSION}")
target_include_directories(vkx3d_image PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(vkx3d_image PUBLIC vkx3d_base PRIVATE PkgConfig::LCMS2 ZLIB::ZLIB)
target_sources(vkx3d_scene PRIVATE $<TARGET_OBJECTS:vkx3d_duktape>)
target_include_directories(vkx3d_scene BEFORE PRIVATE ${DUKTAPE_DIR})
target_link_libraries(vkx3d_scene PUBLIC vkx3d_image tinyxml2::tinyxml2 Freetype::Freetype
                      PRIVATE ZLIB::ZLIB $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                      $<BUILD_INTERFACE:draco::draco> $<BUILD_INTERFACE:meshoptimizer::meshoptimizer>)
add_dependencies(vkx3d_gpu shaders)
target_include_directories(vkx3d_gpu PUBLIC shaders ${SHADER_HEADERS_DIR})
target_link_libraries(vkx3d_gpu PUBLIC vkx3d_scene Vulkan::Vulkan)
target_link_libraries(vkx3d_window PUBLIC vkx3d_gpu glfw)
target_link_libraries(vkx3d_diff PUBLIC vkx3d_image)
target_link_libraries(vkx3d_app PUBLIC vkx3d_window vkx3d_diff)
# What the tests link: every layer.
add_library(vkx3d_core INTERFACE)
target_link_libraries(vkx3d_core INTERFACE vkx3d_app)
target_include_directories(vkx3d_core INTERFACE ${STB_INCLUDE_DIR})
if(VKX3D_SANITIZE)
  # Every program linking the core (vkx3d, each test) keeps the Vulkan drivers loaded at exit.
  target_sources(vkx3d_core INTERFACE ${CMAKE_SOURCE_DIR}/tests/sanitizer_keep.cpp)
endif()

# libvkx3d: the shared library of the public API (include/vkx3d/), over every layer but the
# window and the command line; it does not link GLFW. `cmake --install` puts it, its headers,
# a CMake package (find_package(vkx3d): vkx3d::vkx3d) and vkx3d.pc under the prefix, with
# the vkx3d binary.
add_library(libvkx3d SHARED src/api/vkx3d.cpp)
set_target_properties(libvkx3d PROPERTIES OUTPUT_NAME vkx3d EXPORT_NAME vkx3d
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(libvkx3d PRIVATE vkx3d_gpu)
target_include_directories(libvkx3d PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(libvkx3d INTERFACE cxx_std_20)
# Only the API leaves the library: the static layers' symbols (tinyxml2's users, glm...) stay
# inside, so a program linking it sees nothing but vkx3d::.
target_link_options(libvkx3d PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

include(CMakePackageConfigHelpers)
install(TARGETS libvkx3d EXPORT vkx3dTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vkx3d DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT vkx3dTargets NAMESPACE vkx3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkx3d)
# The build tree is a CMake package too (find_package(vkx3d) with vkx3d_DIR=build): the Python
# package's build links the library `make` has built instead of compiling it again.
export(EXPORT vkx3dTargets NAMESPACE vkx3d:: FILE ${CMAKE_BINARY_DIR}/vkx3dTargets.cmake)
configure_package_config_file(cmake/vkx3dConfig.cmake.in ${CMAKE_BINARY_DIR}/vkx3dConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkx3d)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/vkx3dConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/vkx3dConfig.cmake ${CMAKE_BINARY_DIR}/vkx3dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkx3d)
file(RELATIVE_PATH PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(cmake/vkx3d.pc.in ${CMAKE_BINARY_DIR}/vkx3d.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/vkx3d.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

add_executable(vkx3d src/main.cpp)
target_link_libraries(vkx3d PRIVATE vkx3d_app)
install(TARGETS vkx3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(VKX3D_SANITIZE)
  target_sources(vkx3d PRIVATE tests/sanitizer_keep.cpp)
endif()

enable_testing()
add_subdirectory(tests)
