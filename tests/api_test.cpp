// libvkx3d's public API (include/vkx3d/vkx3d.h), linked as a user links it: only the shared
// library and its public header. Its pictures are the command line's, byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "vkx3d/vkx3d.h"

namespace fs = std::filesystem;

namespace {

bool inCI() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// lavapipe, as the other render tests use; no device outside CI skips loudly.
vkx3d::Renderer* renderer() {
  static std::unique_ptr<vkx3d::Renderer> made = [] {
    try {
      return std::make_unique<vkx3d::Renderer>(vkx3d::Renderer::Options{.device = "llvmpipe"});
    } catch (const vkx3d::Error& e) {
      std::fprintf(stderr, "no Vulkan device: %s\n", e.what());
      return std::unique_ptr<vkx3d::Renderer>();
    }
  }();
  return made.get();
}

#define REQUIRE_RENDERER()                                         \
  if (!renderer()) {                                               \
    if (inCI()) FAIL() << "no Vulkan device for the API test";     \
    GTEST_SKIP() << "no Vulkan device (Debian: mesa-vulkan-drivers)"; \
  }

const char* kTurning = R"(<X3D><Scene>
<Viewpoint position='0 0 6'/>
<Transform DEF='Spin'><Shape><Appearance><Material DEF='Paint' diffuseColor='0.9 0.4 0.1' specularColor='1 1 1'/>
</Appearance><Box/></Shape></Transform>
<TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
<OrientationInterpolator DEF='Turn' key='0 1' keyValue='0 1 0 0 0 1 0 3.14'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Turn' toField='set_fraction'/>
<ROUTE fromNode='Turn' fromField='value_changed' toNode='Spin' toField='set_rotation'/>
</Scene></X3D>)";

fs::path tempDir() {
  fs::path dir = fs::temp_directory_path() / "vkx3d_api_test" /
                 ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Api, RendersTheCommandLinesPixels) {
  REQUIRE_RENDERER();
  const fs::path scene = tempDir() / "turning.x3d", cli = tempDir() / "cli.png";
  std::ofstream(scene) << kTurning;
  const std::string command = std::string(VKX3D_BINARY) + " --offscreen --quiet --device llvmpipe -w 160 -h 120 " +
                              "--shading gouraud --time 1.2 " + scene.string() + " " + cli.string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::optional<vkx3d::Image> expected = vkx3d::readPng(cli.string());
  ASSERT_TRUE(expected);

  auto world = vkx3d::World::loadFile(scene.string(), {.time = 1.2});
  ASSERT_TRUE(world->ok());
  vkx3d::Image image = renderer()->render(*world, {.width = 160, .height = 120, .shading = vkx3d::Shading::Gouraud});
  ASSERT_EQ(image.width, 160u);
  ASSERT_EQ(image.height, 120u);
  EXPECT_EQ(image.rgba, expected->rgba);
  EXPECT_EQ(image.rgba[3], 255);

  // The same World taken to that time from 0 draws the same picture.
  auto stepped = vkx3d::World::loadFile(scene.string());
  vkx3d::Image atZero = renderer()->render(*stepped, {.width = 160, .height = 120, .shading = vkx3d::Shading::Gouraud});
  EXPECT_NE(atZero.rgba, image.rgba) << "the box has turned by t = 1.2";
  EXPECT_FALSE(stepped->goTo(1.2));
  EXPECT_EQ(renderer()->render(*stepped, {.width = 160, .height = 120, .shading = vkx3d::Shading::Gouraud}).rgba,
            image.rgba);
  EXPECT_EQ(renderer()->validationMessages(), 0u);
}

TEST(Api, SetFieldShowsInTheNextRender) {
  REQUIRE_RENDERER();
  auto world = vkx3d::World::loadString(kTurning, "turning.x3d");
  ASSERT_TRUE(world->ok());
  // Without the highlight, which is white at the centre of the face the headlight meets.
  EXPECT_FALSE(world->setField("Paint", "specularColor", "0 0 0"));
  vkx3d::Image before = renderer()->render(*world, {.width = 64, .height = 48});
  EXPECT_FALSE(world->setField("Paint", "diffuseColor", "0 0.2 1"));
  vkx3d::Image after = renderer()->render(*world, {.width = 64, .height = 48});
  const size_t centre = (24 * 64 + 32) * 4;
  EXPECT_GT(before.rgba[centre], before.rgba[centre + 2]) << "orange";
  EXPECT_LT(after.rgba[centre], after.rgba[centre + 2]) << "blue";
  std::optional<vkx3d::Diagnostic> bad = world->setField("Paint", "diffuseColor", "blue");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->severity, vkx3d::Diagnostic::Severity::Error);
  EXPECT_EQ(renderer()->render(*world, {.width = 64, .height = 48}).rgba, after.rgba);
}

TEST(Api, ABrokenSceneIsDiagnosticsNotAnException) {
  auto world = vkx3d::World::loadString("<X3D><Scene><Shape>", "broken.x3d");
  EXPECT_FALSE(world->ok());
  ASSERT_FALSE(world->diagnostics().empty());
  EXPECT_EQ(world->diagnostics()[0].severity, vkx3d::Diagnostic::Severity::Error);
  EXPECT_NE(world->diagnostics()[0].format().find("broken.x3d:1: error: malformed XML"), std::string::npos)
      << world->diagnostics()[0].format();
  auto limited = vkx3d::World::loadString(kTurning, "turning.x3d", {.maxTriangles = 4});
  EXPECT_FALSE(limited->ok());
}

TEST(Api, ProbeAndCompare) {
  REQUIRE_RENDERER();
  auto world = vkx3d::World::loadString(kTurning, "turning.x3d");
  vkx3d::Image image = renderer()->render(*world, {.width = 64, .height = 48});
  nlohmann::json probe = nlohmann::json::parse(vkx3d::probeJson(*world, image, 32, 24, vkx3d::Shading::Phong));
  EXPECT_EQ(probe.at(0).at("hit"), true);
  EXPECT_EQ(probe.at(0).at("node"), "Box");
  vkx3d::Difference same = vkx3d::compare(image, image);
  EXPECT_EQ(same.meanAbsoluteError, 0.0);
  vkx3d::Image black{64, 48, std::vector<uint8_t>(64 * 48 * 4, 0)};
  EXPECT_GT(vkx3d::compare(image, black).meanAbsoluteError, 1.0);
}
