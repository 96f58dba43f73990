// libvkx3d's public API (include/vkx3d/vkx3d.h), linked as a user links it: only the shared
// library and its public header. Its pictures are the command line's, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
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
  EXPECT_EQ(image.channels, 3u);
  EXPECT_EQ(image.pixels, expected->pixels);

  // The same World taken to that time from 0 draws the same picture.
  auto stepped = vkx3d::World::loadFile(scene.string());
  vkx3d::Image atZero = renderer()->render(*stepped, {.width = 160, .height = 120, .shading = vkx3d::Shading::Gouraud});
  EXPECT_NE(atZero.pixels, image.pixels) << "the box has turned by t = 1.2";
  EXPECT_FALSE(stepped->goTo(1.2));
  EXPECT_EQ(renderer()->render(*stepped, {.width = 160, .height = 120, .shading = vkx3d::Shading::Gouraud}).pixels,
            image.pixels);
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
  const size_t centre = (24 * 64 + 32) * 3;
  EXPECT_GT(before.pixels[centre], before.pixels[centre + 2]) << "orange";
  EXPECT_LT(after.pixels[centre], after.pixels[centre + 2]) << "blue";
  std::optional<vkx3d::Diagnostic> bad = world->setField("Paint", "diffuseColor", "blue");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->severity, vkx3d::Diagnostic::Severity::Error);
  EXPECT_EQ(renderer()->render(*world, {.width = 64, .height = 48}).pixels, after.pixels);
}

TEST(Api, ABrokenSceneIsDiagnosticsNotAnException) {
  auto world = vkx3d::World::loadString("<X3D><Scene><Shape>", "broken.x3d");
  EXPECT_FALSE(world->ok());
  ASSERT_FALSE(world->diagnostics().empty());
  EXPECT_EQ(world->diagnostics()[0].severity, vkx3d::Diagnostic::Severity::Error);
  EXPECT_NE(world->diagnostics()[0].format().find("broken.x3d:1: error: malformed XML"), std::string::npos)
      << world->diagnostics()[0].format();
  // A ClassicVRML syntax error also says the column.
  auto classic = vkx3d::World::loadString("#X3D V3.3 utf8\nShape { geometry Box { size [ 1 }\n", "broken.x3dv");
  ASSERT_FALSE(classic->diagnostics().empty());
  EXPECT_EQ(classic->diagnostics()[0].line, 2);
  EXPECT_EQ(classic->diagnostics()[0].column, 33);
  EXPECT_EQ(classic->diagnostics()[0].format().substr(0, 35), "broken.x3dv:2:33: error: '}' inside");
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
  vkx3d::Image black{64, 48, 3, std::vector<uint8_t>(64 * 48 * 3, 0)};
  EXPECT_GT(vkx3d::compare(image, black).meanAbsoluteError, 1.0);
}

// A quad facing the viewer at a known distance: the depth image against its closed form.
const char* kQuadAt(double distance, bool ortho) {
  static std::string text;
  text = std::string("<X3D><Scene>") +
         (ortho ? "<OrthoViewpoint DEF='Front' position='0 0 0' fieldOfView='-2 -2 2 2'/>"
                : "<Viewpoint DEF='Front' position='0 0 0' fieldOfView='0.8'/>") +
         "<Viewpoint description='Far away' position='0 0 50'/>" +
         "<Background skyColor='0.2 0.3 0.4'/>" +
         "<Transform translation='0 0 -" + std::to_string(distance) + "'><Shape><Appearance><Material/></Appearance>"
         "<IndexedFaceSet coordIndex='0 1 2 3 -1'><Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/></IndexedFaceSet>"
         "</Shape></Transform></Scene></X3D>";
  return text.c_str();
}

TEST(Api, DepthIsTheViewDistanceAndInfinityElsewhere) {
  REQUIRE_RENDERER();
  for (bool ortho : {false, true})
    for (uint32_t msaa : {1u, 4u}) {
      SCOPED_TRACE(std::string(ortho ? "ortho" : "perspective") + " msaa " + std::to_string(msaa));
      auto world = vkx3d::World::loadString(kQuadAt(7.25, ortho), "quad.x3d");
      ASSERT_TRUE(world->ok());
      vkx3d::DepthImage depth;
      vkx3d::Image image = renderer()->render(*world, {.width = 80, .height = 60, .msaa = msaa}, &depth);
      ASSERT_EQ(depth.width, 80u);
      ASSERT_EQ(depth.height, 60u);
      ASSERT_EQ(depth.distance.size(), 80u * 60u);
      // The quad is flat and faces the viewer: every covered pixel is 7.25 away along -z. The
      // depth buffer is float32: reversed perspective depth keeps ~1e-6 relative; orthographic
      // depth is linear over [zNear, zFar = 1e5], so one step near the viewer is 1e5 * 2^-24.
      const double tolerance = ortho ? 2 * 1e5 * std::ldexp(1.0, -24) : 1e-4;
      EXPECT_NEAR(depth.distance[30 * 80 + 40], 7.25, tolerance);
      EXPECT_EQ(depth.distance[0], std::numeric_limits<float>::infinity()) << "the corner is sky";
      size_t covered = 0;
      for (float d : depth.distance)
        if (std::isfinite(d)) {
          ++covered;
          EXPECT_NEAR(d, 7.25, tolerance);
        }
      EXPECT_GT(covered, 100u);
      EXPECT_LT(covered, 80u * 60u);
      // Asking for depth does not change the picture.
      EXPECT_EQ(renderer()->render(*world, {.width = 80, .height = 60, .msaa = msaa}).pixels, image.pixels);
    }
  EXPECT_EQ(renderer()->validationMessages(), 0u);
}

TEST(Api, AlphaIsZeroWhereNothingIsDrawn) {
  REQUIRE_RENDERER();
  auto world = vkx3d::World::loadString(kQuadAt(5, false), "quad.x3d");
  vkx3d::Image rgb = renderer()->render(*world, {.width = 80, .height = 60});
  vkx3d::Image rgba = renderer()->render(*world, {.width = 80, .height = 60, .alpha = true});
  ASSERT_EQ(rgba.channels, 4u);
  ASSERT_EQ(rgba.pixels.size(), 80u * 60u * 4u);
  for (size_t i = 0; i < 80u * 60u; ++i)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(rgba.pixels[i * 4 + c], rgb.pixels[i * 3 + c]) << "pixel " << i;
  EXPECT_EQ(rgba.pixels[3], 0) << "the sky's corner";
  EXPECT_EQ(rgba.pixels[(30 * 80 + 40) * 4 + 3], 255) << "the quad";
}

TEST(Api, HeadlightCanBeOverriddenPerRender) {
  REQUIRE_RENDERER();
  auto world = vkx3d::World::loadString(kQuadAt(5, false), "quad.x3d");
  vkx3d::Image lit = renderer()->render(*world, {.width = 80, .height = 60});
  vkx3d::Image dark = renderer()->render(*world, {.width = 80, .height = 60, .headlight = false});
  const size_t centre = (30 * 80 + 40) * 3;
  EXPECT_GT(lit.pixels[centre], 100);
  EXPECT_EQ(dark.pixels[centre], 0) << "no light but the headlight";
}

TEST(Api, GetFieldAndViewpoints) {
  auto world = vkx3d::World::loadString(kTurning, "turning.x3d");
  vkx3d::Diagnostic error;
  std::optional<vkx3d::FieldValue> colour = world->getField("Paint", "diffuseColor", &error);
  ASSERT_TRUE(colour) << error.format();
  EXPECT_EQ(colour->type, "SFColor");
  EXPECT_FALSE(colour->multiple);
  EXPECT_EQ(colour->components, 3u);
  ASSERT_EQ(colour->numbers.size(), 3u);
  EXPECT_FLOAT_EQ(colour->numbers[0], 0.9f);
  EXPECT_FALSE(world->setField("Paint", "diffuseColor", "0 0.5 1"));
  EXPECT_FLOAT_EQ(world->getField("Paint", "diffuseColor")->numbers[1], 0.5f);
  std::optional<vkx3d::FieldValue> keys = world->getField("Turn", "keyValue");
  ASSERT_TRUE(keys);
  EXPECT_EQ(keys->type, "MFRotation");
  EXPECT_TRUE(keys->multiple);
  EXPECT_EQ(keys->numbers.size(), 8u);
  EXPECT_FALSE(world->getField("Nobody", "x", &error));
  EXPECT_NE(error.message.find("no node is named 'Nobody'"), std::string::npos) << error.message;
  EXPECT_FALSE(world->getField("Paint", "colour", &error));
  EXPECT_NE(error.message.find("no field 'colour'"), std::string::npos) << error.message;

  auto quad = vkx3d::World::loadString(kQuadAt(5, false), "quad.x3d");
  EXPECT_EQ(quad->viewpoints(), (std::vector<std::string>{"Front", "Far away"}));
  EXPECT_EQ(world->viewpoints(), std::vector<std::string>{""});
}
