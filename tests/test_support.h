// Shared test helpers: the Vulkan device for render tests, rendering inline scenes, CPU ray
// casts for pixel probes, and failure images.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "image/image.h"
#include "scene/drawlist.h"
#include "scene/flatten.h"
#include "scene/raycast.h"
#include "scene/world.h"
#include "x3d/parser.h"

namespace testing_support {

// The node a World's scene DEFs as `name`, as the type the test knows it has.
template <class T>
T& named(scene::World& w, const std::string& name) {
  return static_cast<T&>(*w.scene().defs.at(name));
}

// CI sets CI=true: there a missing device or missing references is a failure, not a skip.
bool inCI();

// Skips loudly outside CI, fails in CI.
#define SKIP_OR_FAIL(message)                                       \
  do {                                                              \
    if (::testing_support::inCI()) FAIL() << (message);             \
    GTEST_SKIP() << (message);                                      \
  } while (0)

// The device render tests use: lavapipe by default (deterministic), or VKX3D_TEST_DEVICE.
// Validation is always on. nullptr, with `why` set, when no such device exists.
gpu::Device* testDevice(std::string* why);

#define REQUIRE_DEVICE(device)                                            \
  std::string deviceMissing_;                                             \
  gpu::Device* device = ::testing_support::testDevice(&deviceMissing_);   \
  if (!device) SKIP_OR_FAIL("no Vulkan device for render tests: " + deviceMissing_)

// Parses inline XML (asserting no errors) and flattens it.
scene::DrawList drawListOf(const std::string& xml);

// `body` inside <X3D><Scene>, one element per line from line 4 on when it starts with one.
std::string x3dDocument(const std::string& body);
// Every diagnostic, formatted, one per line (for test failure messages).
std::string allDiagnostics(const x3d::Diagnostics& diagnostics);
// A scene as parsed (with its diagnostics, flatten's included) and its DrawList.
struct Flattened {
  x3d::ParseResult parsed;
  scene::DrawList list;
};
// x3dDocument(body), parsed as if read from `fileName`, then flattened.
Flattened flattenXml(const std::string& body, const std::string& fileName = "test.x3d",
                     const scene::FlattenOptions& options = {});
// Writes "<X3D><Scene>body</Scene></X3D>" on one line to `file` (so that urls in it are
// relative to the file's folder), parses it expecting no error, and flattens it.
Flattened flattenFile(const std::filesystem::path& file, const std::string& body);

image::Image render(const gpu::Device& device, const scene::DrawList& drawList, uint32_t width,
                    uint32_t height, gpu::Shading shading, uint32_t samples = 1,
                    gpu::TextureFilter textureFilter = gpu::TextureFilter::Trilinear);

// What a camera ray through the centre of pixel (x, y) hits (scene/raycast.h).
using Hit = scene::Hit;
using scene::castRay;

// The 8-bit value a UNORM target stores for c.
glm::ivec3 toLevels(glm::vec3 c);
glm::ivec3 pixelAt(const image::Image& img, uint32_t x, uint32_t y);

// A shell command's exit code and captured stdout (and stderr, when the command sends it
// there with 2>&1).
struct CommandResult {
  int exitCode;
  std::string output;
};
CommandResult runCommand(const std::string& command);

// A scene by file name: vkx3d's own under scenes/, else a course scene of
// ../shared/refs/scenes/STEM/NAME (the course's scenes are read from there, not copied).
std::string sceneFile(const std::string& name);
// SKIP_OR_FAIL when a scene of sceneFile() is missing (../shared is not beside the checkout).
#define REQUIRE_SCENE(name)                                                        \
  if (!std::filesystem::exists(::testing_support::sceneFile(name)))               \
  SKIP_OR_FAIL("scene not found: " + ::testing_support::sceneFile(name))

// An empty-or-existing folder of the current test's own under the temporary directory,
// /tmp/SUITE/TESTNAME: ctest runs tests in parallel processes.
std::filesystem::path testTempDir(const std::string& suite);

// `text` as one gzip member (zlib, level 9), as `gzip` writes a file.
std::string gzipCompressed(const std::string& text);

// Writes NAME-actual.png and NAME-diff.png into the build directory; returns the folder.
std::string writeFailureImages(const std::string& name, const image::Image& actual,
                               const image::Image& expected);

// A JSON array of flat objects (string, number, true/false and null values; no nesting), which
// is all refs/manifest.json is: enough to drive tests from it without a JSON dependency.
using JsonValue = std::variant<std::nullptr_t, bool, double, std::string>;
using JsonObject = std::map<std::string, JsonValue>;
// Throws std::runtime_error naming the offset of the first thing it cannot read.
std::vector<JsonObject> parseFlatJsonArray(const std::string& text);

}  // namespace testing_support
