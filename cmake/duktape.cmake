# Script's ECMAScript engine: duktape, from Debian's duktape-dev, which ships it as one source
# file with its configuration header. It is compiled in rather than linked as libduktape.so
# because the sandbox (src/scene/script_runtime.h) needs options the packaged library is
# built without: DUK_USE_EXEC_TIMEOUT_CHECK over the interrupt counter (a budget per call,
# which stops an endless loop), and C++ exceptions for duk_error, so that the C++ frames of
# the native functions unwind. The header is the package's, with those lines added where it
# says overrides go. Defines the object library vkx3d_duktape.
find_file(DUKTAPE_SOURCE duktape.c PATHS /usr/share/duktape NO_DEFAULT_PATH)
if(NOT DUKTAPE_SOURCE)
  message(FATAL_ERROR "duktape.c not found in /usr/share/duktape: install duktape-dev (make deps does)")
endif()
get_filename_component(DUKTAPE_SOURCE_DIR ${DUKTAPE_SOURCE} DIRECTORY)
set(DUKTAPE_DIR ${CMAKE_BINARY_DIR}/duktape)
file(READ ${DUKTAPE_SOURCE_DIR}/duk_config.h DUKTAPE_CONFIG)
set(DUKTAPE_OVERRIDES [=[
/* vkx3d (cmake/duktape.cmake): a budget per call, and C++ exceptions. */
#define DUK_USE_INTERRUPT_COUNTER
#define DUK_USE_EXEC_TIMEOUT_CHECK(udata) vkx3d_script_interrupt((udata))
#define DUK_USE_CPP_EXCEPTIONS
extern "C" int vkx3d_script_interrupt(void *udata);
]=])
string(FIND "${DUKTAPE_CONFIG}" "/* __OVERRIDE_DEFINES__ */" DUKTAPE_MARK)
if(DUKTAPE_MARK EQUAL -1)
  message(FATAL_ERROR "${DUKTAPE_SOURCE_DIR}/duk_config.h has no __OVERRIDE_DEFINES__ line")
endif()
string(REPLACE "/* __OVERRIDE_DEFINES__ */" "${DUKTAPE_OVERRIDES}" DUKTAPE_CONFIG "${DUKTAPE_CONFIG}")
# Written only when it differs, so that configuring again does not rebuild the engine.
file(WRITE ${DUKTAPE_DIR}/duk_config.h.new "${DUKTAPE_CONFIG}")
configure_file(${DUKTAPE_DIR}/duk_config.h.new ${DUKTAPE_DIR}/duk_config.h COPYONLY)
configure_file(${DUKTAPE_SOURCE_DIR}/duktape.h ${DUKTAPE_DIR}/duktape.h COPYONLY)
configure_file(${DUKTAPE_SOURCE} ${DUKTAPE_DIR}/duktape.cpp COPYONLY)  # .cpp: built as C++
add_library(vkx3d_duktape OBJECT ${DUKTAPE_DIR}/duktape.cpp)
target_include_directories(vkx3d_duktape BEFORE PUBLIC ${DUKTAPE_DIR})
target_compile_options(vkx3d_duktape PRIVATE -w)  # third-party code: its warnings are not ours
