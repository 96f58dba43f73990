// GeneratedCubeMapTexture's captures (gpu/cube_captures.h): the six face cameras, and what each
// update mode draws over the frames of a sequence, under the validation layer. Their picture
// against X_ITE is a conformance case (generated_cube_map).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gpu/cube_captures.h"
#include "image/compare.h"
#include "image/png.h"
#include "test_support.h"

using namespace testing_support;

namespace {

std::filesystem::path tempDir() { return testTempDir("vkx3d_cube_captures_test"); }

// A box at the origin showing its generated cube through COORD, its +Z face to the viewer; the
// cube's +Z face sees a red block behind the viewer, which moves from left to right in 1 s.
std::string sceneWith(const std::string& update) {
  return "<X3D><Scene><Viewpoint position='0 0 5'/><Background skyColor='0.3 0.4 0.6'/>"
         "<Shape><Appearance><GeneratedCubeMapTexture update='" + update + "' size='32'/></Appearance>"
         "<IndexedFaceSet coordIndex='0 1 2 3 -1'><Coordinate point='-1 -1 1 1 -1 1 1 1 1 -1 1 1'/>"
         "<TextureCoordinateGenerator mode='COORD'/></IndexedFaceSet></Shape>"
         "<Transform DEF='block' translation='-4 0 10'><Shape><Appearance><Material emissiveColor='1 0 0'/>"
         "</Appearance><Box size='4 4 1'/></Shape></Transform>"
         "<TimeSensor DEF='clock' cycleInterval='1' loop='true'/>"
         "<PositionInterpolator DEF='move' key='0 1' keyValue='-4 0 10 4 0 10'/>"
         "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>"
         "<ROUTE fromNode='move' fromField='value_changed' toNode='block' toField='translation'/>"
         "</Scene></X3D>";
}

// Frames 0 and 1 (t = 0 and 0.5 s) of the scene with `update`.
std::pair<image::Image, image::Image> twoFrames(const std::string& update) {
  const auto dir = tempDir() / update;
  std::filesystem::create_directories(dir);
  const std::string scene = (dir / "scene.x3d").string();
  std::ofstream(scene) << sceneWith(update);
  CommandResult r = runCommand(std::string(VKX3D_BINARY) + " --offscreen --validation --device llvmpipe "
                               "-w 120 -h 90 --frames 2 --fps 2 " + scene + " " + (dir / "f%d.png").string() + " 2>&1");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  auto a = image::readPng((dir / "f0.png").string()), b = image::readPng((dir / "f1.png").string());
  if (!a || !b) {
    ADD_FAILURE() << "no frames: " << r.output;
    return {};
  }
  return {*a, *b};
}

}  // namespace

// Each face looks along its axis with OpenGL's cube-map up (-Y; +Z for +Y, -Z for -Y), in the
// cube's own frame.
TEST(CubeCaptures, EachFaceLooksAlongItsAxis) {
  const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  glm::mat4 worldFromCube(1.0f);
  worldFromCube[3] = glm::vec4(1, 2, 3, 1);
  for (uint32_t layer = 0; layer < 6; ++layer) {
    SCOPED_TRACE(layer);
    const glm::mat4 v = gpu::worldFromFaceView(worldFromCube, layer);
    EXPECT_NEAR(glm::distance(-glm::vec3(v[2]), forward[layer]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(glm::vec3(v[1]), up[layer]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::determinant(glm::mat3(v)), 1.0f, 1e-6f) << "a rotation, not a mirror";
    EXPECT_EQ(glm::vec3(v[3]), glm::vec3(1, 2, 3));
  }
}

// ALWAYS draws the cube every frame: the block it sees moves. NEXT_FRAME_ONLY draws it in the
// first frame and keeps that picture. NONE never draws it: the box stays black.
TEST(CubeCaptures, EachUpdateModeDrawsWhenItSays) {
  REQUIRE_DEVICE(device);
  auto [always0, always1] = twoFrames("ALWAYS");
  auto [once0, once1] = twoFrames("NEXT_FRAME_ONLY");
  auto [none0, none1] = twoFrames("NONE");
  ASSERT_EQ(always0.width, 120u);
  EXPECT_EQ(image::compare(always0, once0).maxDifference, 0) << "the same first frame";
  EXPECT_GT(image::compare(always0, always1).meanAbsoluteError, 1.0) << "the reflection moved";
  EXPECT_EQ(image::compare(once0, once1).maxDifference, 0) << "kept from the first frame";
  const uint8_t* centre = none1.pixel(60, 45);
  EXPECT_EQ(centre[0] + centre[1] + centre[2], 0) << "NONE: never drawn, black";
  const uint8_t* drawn = always0.pixel(60, 45);
  EXPECT_GT(drawn[0] + drawn[1] + drawn[2], 60) << "ALWAYS: the sky or the block";
}
