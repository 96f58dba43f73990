include(GoogleTest)

# ../shared/refs beside the checkout holds the reference images (CI always has it).
get_filename_component(REFS_DIR ${CMAKE_SOURCE_DIR}/../shared/refs ABSOLUTE)

# Tests that need no device (and run no vkx3d binary): the ThreadSanitizer build runs only
# these, over the threaded parts below the GPU (PNG strips, the frame writer, parallel
# parsing and triangulation); lavapipe is not instrumented, so its threads would only add
# noise. Every other build runs them all.
set(CPU_TESTS fields long_attributes parser encodings options world url_root grouping inline prototypes geometry
    geometry2d text flatten lighting compare navigation limits png gpu_vertex frame_writer events scripts sensors drag_sensors key_sensors xml_writer shadows pixel_texture layers gltf
    gltf_compression)
set(DEVICE_TESTS appearance materials render conformance cli animation probe tools window
    bad_input instancing batch shader_features encoding_render tone_mapping oit cube_captures environment_light
    line_properties clip_plane layer_render point_properties multi_texture gltf_conformance)
if(VKX3D_TSAN)
  set(DEVICE_TESTS)
endif()
foreach(name ${CPU_TESTS} ${DEVICE_TESTS})
  add_executable(${name}_test ${name}_test.cpp test_support.cpp)
  target_link_libraries(${name}_test PRIVATE vkx3d_core GTest::gtest_main)
  target_compile_definitions(${name}_test PRIVATE
    VKX3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VKX3D_REFS_DIR="${REFS_DIR}"
    VKX3D_BUILD_DIR="${CMAKE_BINARY_DIR}"
    VKX3D_BINARY="$<TARGET_FILE:vkx3d>")
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
if(VKX3D_TSAN)
  return()  # the rest runs the binary or the device
endif()
# The probe's JSON is checked with a strict parser (nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
# The compression tests compress their meshes with the encoders of the decoders' libraries.
target_link_libraries(gltf_compression_test PRIVATE draco::draco meshoptimizer::meshoptimizer)
target_link_libraries(probe_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test vkx3d)
add_dependencies(tools_test vkx3d)
add_dependencies(tone_mapping_test vkx3d)
add_dependencies(oit_test vkx3d)
add_dependencies(cube_captures_test vkx3d)

# `cmake --build build --target report` (`make report` with the Makefile generator): runs the
# conformance cases with VKX3D_REPORT_DIR set, so each leaves its images and numbers in
# build/report, and lays them out in build/report/index.html. Failing cases belong in the
# report, so the test's exit status does not stop it.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(REPORT_DIR ${CMAKE_BINARY_DIR}/report)
  add_custom_target(report
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${REPORT_DIR}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${REPORT_DIR}
    COMMAND ${CMAKE_COMMAND} -E env VKX3D_REPORT_DIR=${REPORT_DIR}
            sh -c "'$<TARGET_FILE:conformance_test>' --gtest_filter='Refs/*' > '${REPORT_DIR}/conformance.log' 2>&1 || true"
    COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tests/make_report.py ${REPORT_DIR}
    DEPENDS conformance_test
    VERBATIM)
endif()
target_compile_definitions(tools_test PRIVATE VKX3D_PYTHON="${Python3_EXECUTABLE}")
target_compile_definitions(batch_test PRIVATE VKX3D_PYTHON="${Python3_EXECUTABLE}")
add_dependencies(window_test vkx3d)
add_dependencies(bad_input_test vkx3d)
add_dependencies(batch_test vkx3d)

# The installed library as a user meets it (tests/install_example.sh): not in the sanitizer
# build, whose instrumented library an uninstrumented example cannot load.
if(NOT VKX3D_SANITIZE)
  add_test(NAME install_example
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_example.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(install_example PROPERTIES TIMEOUT 300)
endif()

# The public API, linked as its users link it: libvkx3d and include/vkx3d only.
add_executable(api_test api_test.cpp)
if(VKX3D_SANITIZE)
  target_sources(api_test PRIVATE sanitizer_keep.cpp)
endif()
target_link_libraries(api_test PRIVATE libvkx3d GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(api_test PRIVATE VKX3D_BINARY="$<TARGET_FILE:vkx3d>")
add_dependencies(api_test vkx3d)
gtest_discover_tests(api_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
