// Textures, transparency, Background and Fog: from nodes to the DrawList (no device), and
// rendered pixels against closed-form values (on the device).
#include <gtest/gtest.h>

#include <stb_image_write.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "image/mipmaps.h"
#include "scene/flatten.h"
#include "scene/textures.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace scene;
using namespace testing_support;

namespace {

namespace fs = std::filesystem;

// A folder of its own per test (ctest runs tests in parallel).
std::filesystem::path tempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("vkx3d-appearance-" + std::string(info->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A 2x2 RGBA PNG: row 0 (the top of the image) red, green; row 1 blue, white.
void writeQuadrants(const std::filesystem::path& file, uint8_t alpha = 255) {
  const uint8_t px[16] = {255, 0, 0, alpha, 0, 255, 0, alpha, 0, 0, 255, alpha, 255, 255, 255, alpha};
  ASSERT_TRUE(stbi_write_png(file.string().c_str(), 2, 2, 4, px, 8));
}

const char* kQuad =
    "<IndexedFaceSet coordIndex='0 1 2 3'><Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/>"
    "</IndexedFaceSet>";

std::string texturedShape(const std::string& url, const std::string& material = "") {
  return "<Shape><Appearance>" + material + "<ImageTexture url='" + url + "'/></Appearance>" +
         kQuad + "</Shape>";
}

}  // namespace

TEST(Textures, UrlListIsTriedInOrderRelativeToTheScene) {
  auto dir = tempDir();
  std::filesystem::create_directories(dir / "img");
  writeQuadrants(dir / "img" / "q.png");
  Flattened f = flattenFile(dir / "s.x3d", texturedShape("\"missing.png\" \"img/q.png\""));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << f.parsed.diagnostics.items.at(0).format();
  ASSERT_EQ(f.list.textures.size(), 1u);
  ASSERT_EQ(f.list.draws.at(0).texture, 0);
  const Texture& t = f.list.textures[0];
  EXPECT_EQ(t.width, 2u);
  EXPECT_EQ(t.channels, 4u);
  // X3D's t = 0 is the bottom of the image: the first row uploaded is the file's last.
  EXPECT_EQ(t.rgba[0], 0);
  EXPECT_EQ(t.rgba[2], 255) << "bottom-left texel is blue";
  EXPECT_FALSE(t.translucent);
  EXPECT_FALSE(f.list.draws[0].transparent) << "an opaque RGBA file is not blended";
}

TEST(Textures, MissingOrCorruptImageIsOneWarningAndNoTexture) {
  auto dir = tempDir();
  std::ofstream(dir / "bad.png") << "not a png";
  Flattened f = flattenFile(dir / "s.x3d", texturedShape("\"nothere.png\" \"bad.png\"") +
                                               texturedShape("\"http://example.org/x.png\""));
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 2u);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 1);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("nothere.png"), std::string::npos);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("bad.png"), std::string::npos);
  EXPECT_NE(f.parsed.diagnostics.items[1].message.find("not a local file"), std::string::npos);
  ASSERT_EQ(f.list.draws.size(), 2u) << "the shapes are still drawn";
  EXPECT_EQ(f.list.draws[0].texture, -1);
  EXPECT_TRUE(f.list.textures.empty());
}

TEST(Textures, OneDecodePerNodeAndTranslucentTexelsBlend) {
  auto dir = tempDir();
  writeQuadrants(dir / "a.png", 128);
  Flattened f = flattenFile(
      dir / "s.x3d", "<Shape><Appearance><ImageTexture DEF='T' url='\"a.png\"'/></Appearance>" +
                         std::string(kQuad) + "</Shape><Shape><Appearance><ImageTexture USE='T'/>"
                         "</Appearance>" + kQuad + "</Shape>");
  EXPECT_EQ(f.list.textures.size(), 1u);
  ASSERT_EQ(f.list.draws.size(), 2u);
  EXPECT_EQ(f.list.draws[1].texture, 0);
  EXPECT_TRUE(f.list.textures[0].translucent);
  EXPECT_TRUE(f.list.draws[0].transparent);
}

TEST(Textures, TextureTransformAppliesInX3dOrder) {
  // Tc' = -C * S * R * C * T * Tc: translate (1,0), about centre (0.5,0.5) rotate 90 degrees,
  // scale 2. (0,0) -> T (1,0) -> C (1.5,0.5) -> R (-0.5,1.5) -> S (-1,3) -> -C (-1.5,2.5).
  x3d::TextureTransform t;
  t.translation = {1, 0};
  t.center = {0.5f, 0.5f};
  t.rotation = x3d::kPi / 2;
  t.scale = {2, 2};
  glm::vec4 p = textureMatrix(t) * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(p.x, -1.5f, 1e-5f);
  EXPECT_NEAR(p.y, 2.5f, 1e-5f);
}

TEST(Transparency, MaterialAndColorRgbaMakeADrawBlended) {
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Shape><Appearance><Material transparency='0.5'/></Appearance>" + std::string(kQuad) +
      "</Shape><Shape><Appearance><Material/></Appearance>" + kQuad + "</Shape>"
      "<Shape><IndexedFaceSet coordIndex='0 1 2'><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<ColorRGBA color='1 0 0 0.5 1 0 0 0.5 1 0 0 0.5'/></IndexedFaceSet></Shape>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty());
  ASSERT_EQ(f.list.draws.size(), 3u);
  EXPECT_TRUE(f.list.draws[0].transparent);
  EXPECT_FALSE(f.list.draws[1].transparent);
  EXPECT_TRUE(f.list.draws[2].transparent);
}

TEST(Background, FirstIsBoundAndBadAngleListsAreCut) {
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Background skyColor='0 0 1 0 1 0 1 0 0' skyAngle='1 0.5' groundColor='0 0 0 1 1 1' "
      "groundAngle='1'/><Background skyColor='1 1 1'/>");
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << "the sky angles decrease";
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("skyColor"), std::string::npos);
  const scene::Background& b = f.list.background;
  EXPECT_EQ(b.skyColor.size(), 2u) << "cut to the valid part";
  EXPECT_EQ(b.skyAngle, std::vector<float>{1.0f});
  EXPECT_EQ(b.groundColor.size(), 2u);
}

// Files write pi/2 and pi rounded up: 1.5708 is the horizon, not an angle past it.
TEST(Background, AnglesRoundedUpToTheLimitAreTheLimit) {
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Background skyColor='0 0 1 0 1 0 1 0 0' skyAngle='1.5708 3.1416' "
      "groundColor='0 0 0 1 1 1 1 0 0' groundAngle='1 1.5708'/>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  const scene::Background& b = f.list.background;
  ASSERT_EQ(b.groundAngle.size(), 2u);
  EXPECT_FLOAT_EQ(b.groundAngle[1], x3d::kPi / 2);
  ASSERT_EQ(b.skyAngle.size(), 2u);
  EXPECT_FLOAT_EQ(b.skyAngle[1], x3d::kPi);
  // Past the rounding, the list is still cut with the warning.
  Flattened past = flattenFile(tempDir() / "p.x3d",
      "<Background groundColor='0 0 0 1 1 1' groundAngle='1.58'/>");
  EXPECT_EQ(past.parsed.diagnostics.items.size(), 1u);
}

// The panorama's urls are resolved and decoded as ImageTexture's are; a face that cannot be
// loaded is left out (the sky shows there) with one warning that names its field.
TEST(Background, FaceUrlsAreLoadedAndAMissingOneNamesItsField) {
  const fs::path dir = tempDir();
  fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/sky_front.png", dir / "front.png",
                fs::copy_options::overwrite_existing);
  fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/sky_top.png", dir / "top.png",
                fs::copy_options::overwrite_existing);
  Flattened f = flattenFile(dir / "s.x3d",
      "<Background frontUrl='\"front.png\"' topUrl='\"nowhere.png\" \"top.png\"' "
      "leftUrl='\"missing.png\"'/>");
  const scene::Background& b = f.list.background;
  ASSERT_GE(b.faceTextures[0], 0);
  ASSERT_GE(b.faceTextures[4], 0) << "the second url of the list";
  EXPECT_EQ(b.faceTextures[2], -1);
  for (int face : {1, 3, 5}) EXPECT_EQ(b.faceTextures[size_t(face)], -1) << face;
  EXPECT_EQ(f.list.textures[size_t(b.faceTextures[0])].width, 128u);
  EXPECT_EQ(f.list.textures[size_t(b.faceTextures[0])].sampling.wrapS, scene::TextureWrap::ClampToEdge)
      << "clamped at the edges";
  EXPECT_TRUE(f.list.textures[size_t(b.faceTextures[4])].translucent);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("<Background leftUrl> could not be loaded"),
            std::string::npos) << f.parsed.diagnostics.items[0].message;
}

// TextureBackground's faces are its texture nodes, each with its own repeatS and repeatT (a
// face's texture may be shared with a Shape); a face without one shows the sky. It shares the
// Background binding stack: the first of either is bound.
TEST(TextureBackground, FacesAreItsTextureNodesAndItBindsLikeABackground) {
  const fs::path dir = tempDir();
  fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/sky_back.png", dir / "back.png",
                fs::copy_options::overwrite_existing);
  fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/sky_top.png", dir / "top.png",
                fs::copy_options::overwrite_existing);
  Flattened f = flattenFile(dir / "s.x3d",
      "<TextureBackground skyColor='0.2 0.4 0.6' groundColor='0 0 0 1 1 1' "
      "groundAngle='1.5'>"
      "<ImageTexture DEF='b' containerField='backTexture' url='\"back.png\"' repeatS='false'/>"
      "<ImageTexture containerField='topTexture' url='\"top.png\"'/></TextureBackground>"
      "<Background skyColor='1 0 0'/>"
      "<Shape><Appearance><ImageTexture USE='b'/></Appearance><Box/></Shape>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  const scene::Background& b = f.list.background;
  ASSERT_EQ(b.skyColor.size(), 1u);
  EXPECT_EQ(b.skyColor[0], glm::vec3(0.2f, 0.4f, 0.6f)) << "the first one met is bound";
  ASSERT_EQ(b.groundAngle.size(), 1u);
  ASSERT_GE(b.faceTextures[1], 0);
  ASSERT_GE(b.faceTextures[4], 0);
  for (int face : {0, 2, 3, 5}) EXPECT_EQ(b.faceTextures[size_t(face)], -1) << face;
  const scene::Texture& back = f.list.textures[size_t(b.faceTextures[1])];
  EXPECT_EQ(back.sampling.wrapS, scene::TextureWrap::ClampToEdge);
  EXPECT_EQ(back.sampling.wrapT, scene::TextureWrap::Repeat)
      << "the node's own repeatT, not clamped as Background's urls";
  EXPECT_EQ(f.list.textures[size_t(b.faceTextures[4])].sampling.wrapS, scene::TextureWrap::Repeat);
  ASSERT_EQ(f.list.draws.size(), 1u);
  EXPECT_EQ(f.list.draws[0].texture, b.faceTextures[1]) << "one texture for the USE";
  // A node that is not a texture in a texture field is refused with its line.
  Flattened bad = flattenFile(dir / "t.x3d",
      "<TextureBackground>\n<Material containerField='frontTexture'/></TextureBackground>");
  ASSERT_FALSE(bad.parsed.diagnostics.items.empty());
  EXPECT_EQ(bad.list.background.faceTextures[0], -1);
  EXPECT_NE(allDiagnostics(bad.parsed.diagnostics).find(":2:"), std::string::npos)
      << allDiagnostics(bad.parsed.diagnostics);
}

// A TextureCoordinateGenerator fills a geometry's texCoord field; its mode becomes the draw's
// (the mesh keeps default coordinates); a mode vkx3d does not make is one warning at its line,
// and the geometry's own coordinates are used.
TEST(TextureCoordinateGenerator, ItsModeIsTheDrawsAndAnUnknownOneIsWarnedAtItsLine) {
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Shape><IndexedFaceSet coordIndex='0 1 2'><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<TextureCoordinateGenerator mode='CAMERASPACEREFLECTIONVECTOR'/></IndexedFaceSet></Shape>"
      "<Shape><ElevationGrid xDimension='2' zDimension='2' height='0 0 0 0'>"
      "<TextureCoordinateGenerator mode='COORD-EYE'/></ElevationGrid></Shape>"
      "<Shape><TriangleSet><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<TextureCoordinateGenerator/></TriangleSet></Shape>"
      "<Shape><TriangleSet><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<TextureCoordinate point='0 0 1 0 0 1'/></TriangleSet></Shape>\n"
      "<Shape><TriangleSet><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<TextureCoordinateGenerator mode='NOISE'/></TriangleSet></Shape>");
  ASSERT_EQ(f.list.draws.size(), 5u);
  EXPECT_EQ(f.list.draws[0].texGen, TextureGeneration::CameraSpaceReflectionVector);
  EXPECT_EQ(f.list.draws[1].texGen, TextureGeneration::CoordEye);
  EXPECT_EQ(f.list.draws[2].texGen, TextureGeneration::Sphere) << "X3D's default mode";
  EXPECT_EQ(f.list.draws[3].texGen, TextureGeneration::None);
  EXPECT_EQ(f.list.draws[4].texGen, TextureGeneration::None);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 2);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("mode 'NOISE' is not supported"),
            std::string::npos) << f.parsed.diagnostics.items[0].message;
}

// A ComposedCubeMapTexture in Appearance.texture is one cube texture of its six faces (X3D 3's
// field names too); a missing face, or faces of different sizes, is one warning and no texture.
TEST(ComposedCubeMapTexture, SixSquareFacesOfOneSizeMakeACubeAndOthersAreWarned) {
  const fs::path dir = tempDir();
  for (const char* face : {"front", "back", "left", "right", "top", "bottom"})
    fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/sky_" + std::string(face) + ".png",
                  dir / (std::string(face) + ".png"), fs::copy_options::overwrite_existing);
  fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/checker.png", dir / "small.png",
                fs::copy_options::overwrite_existing);
  auto cube = [](const std::string& fields) {
    std::string out = "<ComposedCubeMapTexture>";
    for (const char* face : {"front", "back", "left", "right", "top", "bottom"})
      out += "<ImageTexture containerField='" + std::string(face) + fields + "' url='\"" +
             (std::string(face) == "top" && fields == "Texture" ? std::string("front") : face) + ".png\"'/>";
    return out + "</ComposedCubeMapTexture>";
  };
  Flattened f = flattenFile(dir / "s.x3d",
      "<Shape><Appearance>" + cube("Texture") + "</Appearance><Box/></Shape>"
      "<Shape><Appearance>" + cube("") + "</Appearance><Box/></Shape>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 2u);
  for (const Draw& d : f.list.draws) {
    ASSERT_GE(d.texture, 0);
    const Texture& t = f.list.textures[size_t(d.texture)];
    EXPECT_TRUE(t.cube);
    EXPECT_EQ(t.width, 128u);
    EXPECT_EQ(t.rgba.size(), 6u * 128 * 128 * 4);
  }
  // Layer 2 (+Y) is the top face: sky_front.png in the first cube, sky_top.png (translucent)
  // in the second.
  const Texture& first = f.list.textures[size_t(f.list.draws[0].texture)];
  EXPECT_FALSE(first.translucent);
  EXPECT_TRUE(f.list.textures[size_t(f.list.draws[1].texture)].translucent);
  Flattened bad = flattenFile(dir / "t.x3d",
      "<Shape><Appearance><ComposedCubeMapTexture>"
      "<ImageTexture containerField='frontTexture' url='\"front.png\"'/>"
      "<ImageTexture containerField='backTexture' url='\"small.png\"'/>"
      "<ImageTexture containerField='leftTexture' url='\"left.png\"'/>"
      "<ImageTexture containerField='rightTexture' url='\"right.png\"'/>"
      "<ImageTexture containerField='topTexture' url='\"front.png\"'/>"
      "<ImageTexture containerField='bottomTexture' url='\"bottom.png\"'/>"
      "</ComposedCubeMapTexture></Appearance><Box/></Shape>\n"
      "<Shape><Appearance><ComposedCubeMapTexture/></Appearance><Box/></Shape>");
  ASSERT_EQ(bad.list.draws.size(), 2u);
  EXPECT_EQ(bad.list.draws[0].texture, -1);
  EXPECT_EQ(bad.list.draws[1].texture, -1);
  ASSERT_EQ(bad.parsed.diagnostics.items.size(), 2u) << allDiagnostics(bad.parsed.diagnostics);
  EXPECT_NE(bad.parsed.diagnostics.items[0].message.find("(a face is 64x64)"), std::string::npos)
      << bad.parsed.diagnostics.items[0].message;
  EXPECT_EQ(bad.parsed.diagnostics.items[1].loc.line, 2);
  EXPECT_NE(bad.parsed.diagnostics.items[1].message.find("needs six readable square faces"),
            std::string::npos) << bad.parsed.diagnostics.items[1].message;
}

// An ImageCubeMapTexture's one image is a cube: a 4:3 cross cut into its cells (each face as
// the separate face file reads), a 2:1 panorama resampled to faces of half its height; an
// image of another shape is one warning at the node's line and no texture.
TEST(ImageCubeMapTexture, CrossAndPanoramaMakeCubesAndOtherShapesAreWarned) {
  const fs::path dir = tempDir();
  for (const char* file : {"cube_cross.png", "cube_panorama.png", "cube_front.png", "cube_top.png", "checker.png"})
    fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/" + std::string(file), dir / file,
                  fs::copy_options::overwrite_existing);
  Flattened f = flattenFile(dir / "s.x3d",
      "<Shape><Appearance><ImageCubeMapTexture url='\"cube_cross.png\"'/></Appearance><Box/></Shape>"
      "<Shape><Appearance><ImageCubeMapTexture url='\"cube_panorama.png\"'/></Appearance><Box/></Shape>"
      "<Shape><Appearance><ImageTexture url='\"cube_front.png\"'/></Appearance><Box/></Shape>"
      "<Shape><Appearance><ImageTexture url='\"cube_top.png\"'/></Appearance><Box/></Shape>\n"
      "<Shape><Appearance><ImageCubeMapTexture url='\"checker.png\"'/></Appearance><Box/></Shape>");
  ASSERT_EQ(f.list.draws.size(), 5u);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 2);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("neither a 4:3 cross nor a 2:1 panorama"),
            std::string::npos) << f.parsed.diagnostics.items[0].message;
  EXPECT_EQ(f.list.draws[4].texture, -1);
  for (int i : {0, 1, 2, 3}) ASSERT_GE(f.list.draws[size_t(i)].texture, 0);
  const Texture& cross = f.list.textures[size_t(f.list.draws[0].texture)];
  const Texture& front = f.list.textures[size_t(f.list.draws[2].texture)];
  const Texture& top = f.list.textures[size_t(f.list.draws[3].texture)];
  ASSERT_TRUE(cross.cube);
  ASSERT_EQ(cross.width, 128u);
  ASSERT_EQ(cross.rgba.size(), 6u * 128 * 128 * 4);
  const size_t face = 128 * 128 * 4;
  // Layer 4 (+Z) is the cross's front cell, layer 2 (+Y) its top cell, texel for texel.
  EXPECT_TRUE(std::equal(front.rgba.begin(), front.rgba.end(), cross.rgba.begin() + 4 * face));
  EXPECT_TRUE(std::equal(top.rgba.begin(), top.rgba.end(), cross.rgba.begin() + 2 * face));
  EXPECT_TRUE(cross.translucent);  // the top cell is
  const Texture& panorama = f.list.textures[size_t(f.list.draws[1].texture)];
  ASSERT_TRUE(panorama.cube);
  EXPECT_EQ(panorama.width, 64u);
  EXPECT_FALSE(panorama.translucent);
  // X_ITE's panorama faces: the -Y layer looks down, at the panorama's dark bottom band (every
  // sector's colour times 0.4); the +Y layer up, at its light top band.
  auto brightness = [&](uint32_t layer) {
    double sum = 0;
    for (size_t i = layer * 64 * 64 * 4; i < (layer + 1) * 64 * 64 * 4; i += 4)
      sum += panorama.rgba[i] + panorama.rgba[i + 1] + panorama.rgba[i + 2];
    return sum / (64 * 64 * 3);
  };
  EXPECT_LT(brightness(3), 0.6 * brightness(2));
}

// A GeneratedCubeMapTexture is a cube with no texels, drawn by the renderer at the origin of
// its first Shape's coordinate system (its axes without their scale), with its update mode; a
// size out of range is one warning and no texture, an unknown mode NONE with a warning.
TEST(GeneratedCubeMapTexture, PlacedAtItsShapesOriginWithItsUpdateMode) {
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Transform translation='1 2 3' rotation='0 1 0 1.5707963' scale='2 2 2'>"
      "<Shape><Appearance><GeneratedCubeMapTexture DEF='g' update='ALWAYS' size='32'/></Appearance><Box/></Shape>"
      "</Transform>"
      "<Shape><Appearance><GeneratedCubeMapTexture USE='g'/></Appearance><Sphere/></Shape>"
      "<Shape><Appearance><GeneratedCubeMapTexture update='NEXT_FRAME_ONLY'/></Appearance><Box/></Shape>\n"
      "<Shape><Appearance><GeneratedCubeMapTexture size='0'/></Appearance><Box/></Shape>\n"
      "<Shape><Appearance><GeneratedCubeMapTexture update='SOMETIMES'/></Appearance><Box/></Shape>");
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 2u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].loc.line, 2);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("size 0 is not 1 to 2048"), std::string::npos);
  EXPECT_EQ(f.parsed.diagnostics.items[1].loc.line, 3);
  EXPECT_NE(f.parsed.diagnostics.items[1].message.find("update 'SOMETIMES'"), std::string::npos);
  ASSERT_EQ(f.list.draws.size(), 5u);
  ASSERT_EQ(f.list.generatedCubes.size(), 3u);
  EXPECT_EQ(f.list.draws[0].texture, f.list.draws[1].texture) << "one cube, where it was first used";
  EXPECT_EQ(f.list.draws[3].texture, -1);
  const scene::GeneratedCube& first = f.list.generatedCubes[0];
  ASSERT_EQ(size_t(f.list.draws[0].texture), first.texture);
  const Texture& t = f.list.textures[first.texture];
  EXPECT_TRUE(t.cube && t.generated && t.rgba.empty());
  EXPECT_EQ(t.width, 32u);
  EXPECT_EQ(first.update, scene::CubeUpdate::Always);
  const glm::vec4 origin = first.worldFromCube * glm::vec4(0, 0, 0, 1);
  const glm::vec4 x = first.worldFromCube * glm::vec4(1, 0, 0, 0);
  EXPECT_NEAR(glm::distance(glm::vec3(origin), glm::vec3(1, 2, 3)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(glm::vec3(x), glm::vec3(0, 0, -1)), 0.0f, 1e-5f) << "turned, not scaled";
  EXPECT_EQ(f.list.generatedCubes[1].update, scene::CubeUpdate::NextFrameOnly);
  EXPECT_EQ(f.list.textures[f.list.generatedCubes[1].texture].width, 128u) << "the default size";
  EXPECT_EQ(f.list.generatedCubes[2].update, scene::CubeUpdate::None);
}

TEST(Fog, TypeAndRangeInWorldUnits) {
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Transform scale='2 2 2'><Fog fogType='EXPONENTIAL' visibilityRange='10' color='1 0 0'/>"
      "</Transform>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty());
  EXPECT_EQ(f.list.fog.type, FogType::Exponential);
  EXPECT_FLOAT_EQ(f.list.fog.visibilityRange, 20.0f) << "the Fog's own units, scaled by 2";
  Flattened none = flattenFile(tempDir() / "t.x3d", "<Fog visibilityRange='0'/>");
  EXPECT_EQ(none.list.fog.type, FogType::None) << "visibilityRange 0 disables fog";
  Flattened bad = flattenFile(tempDir() / "u.x3d", "<Fog fogType='CLOUDY' visibilityRange='5'/>");
  EXPECT_EQ(bad.parsed.diagnostics.items.size(), 1u);
  EXPECT_EQ(bad.list.fog.type, FogType::Linear);
}

// --- On the device --------------------------------------------------------------------------

namespace {

// The quad fills the view's middle: at 0 0 10 with the default field of view, the quad of
// half-size 1 at z = 0 spans pixels (width - h*0.48)/2 ... for a square image of 100.
image::Image renderSquare(const gpu::Device& device, const DrawList& list, uint32_t size = 100) {
  return render(device, list, size, size, gpu::Shading::Phong, 1);
}

}  // namespace

// A 4x4 RGBA PNG whose quadrants are 2x2 blocks of the writeQuadrants colours, so that
// bilinear sampling near a quadrant's centre gives its colour exactly.
void writeBlocks(const std::filesystem::path& file) {
  const uint8_t colors[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  uint8_t px[64];
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      std::copy(colors[(y / 2) * 2 + x / 2], colors[(y / 2) * 2 + x / 2] + 4, px + (y * 4 + x) * 4);
  ASSERT_TRUE(stbi_write_png(file.string().c_str(), 4, 4, 4, px, 16));
}

TEST(TextureRender, UnlitTextureShowsItsTexelsWithTheRightOrientation) {
  REQUIRE_DEVICE(device);
  auto dir = tempDir();
  writeBlocks(dir / "q.png");
  // A quad of half-size 4 at distance 10 fills the 100x100 view's middle 80%; its texture
  // coordinates run 0..1 corner to corner, so pixel quadrants show the texels.
  Flattened f = flattenFile(dir / "s.x3d",
      "<NavigationInfo headlight='false'/><Shape><Appearance><ImageTexture url='\"q.png\"'/>"
      "</Appearance><IndexedFaceSet coordIndex='0 1 2 3' texCoordIndex='0 1 2 3'>"
      "<Coordinate point='-4 -4 0 4 -4 0 4 4 0 -4 4 0'/>"
      "<TextureCoordinate point='0 0 1 0 1 1 0 1'/></IndexedFaceSet></Shape>");
  for (const auto& d : f.parsed.diagnostics.items) ADD_FAILURE() << d.format();
  uint32_t before = device->validationMessages();
  image::Image img = renderSquare(*device, f.list);
  EXPECT_EQ(device->validationMessages(), before);
  // Texel centres: the image's top row is at the top of the screen.
  EXPECT_EQ(pixelAt(img, 30, 30), glm::ivec3(255, 0, 0)) << "top left: red";
  EXPECT_EQ(pixelAt(img, 69, 30), glm::ivec3(0, 255, 0)) << "top right: green";
  EXPECT_EQ(pixelAt(img, 30, 69), glm::ivec3(0, 0, 255)) << "bottom left: blue";
  EXPECT_EQ(pixelAt(img, 69, 69), glm::ivec3(255, 255, 255)) << "bottom right: white";
  // Along the quad's diagonal (the edge between its two triangles) inside the green block: no
  // seam of too coarse mip levels (which averaged all four colours to grey there).
  for (uint32_t x = 64; x <= 84; ++x)
    EXPECT_EQ(pixelAt(img, x, 99 - x), glm::ivec3(0, 255, 0)) << "diagonal pixel " << x;
}

TEST(Textures, EmbeddedIccProfileIsConvertedToSrgb) {
  // The course's insper.png embeds Apple's "Generic RGB Profile" (gamma 1.8): its red
  // 215 0 27 is 225 33 34 in sRGB, which is what browsers (and the X_ITE references) show.
  auto scene = std::filesystem::path(VKX3D_REFS_DIR) / "scenes" / "textura" / "textura.x3d";
  if (!std::filesystem::exists(scene)) SKIP_OR_FAIL("reference scenes not found");
  auto r = x3d::parseFile(scene.string());
  DrawList list = flatten(r.scene, {}, r.diagnostics);
  ASSERT_EQ(list.textures.size(), 1u);
  const Texture& t = list.textures[0];
  const uint8_t* texel = &t.rgba[(size_t(5) * t.width + 5) * 4];
  EXPECT_NEAR(texel[0], 225, 1);
  EXPECT_NEAR(texel[1], 33, 1);
  EXPECT_NEAR(texel[2], 34, 1);
  // A file without a profile is taken as sRGB, untouched.
  auto dir = tempDir();
  writeQuadrants(dir / "q.png");
  Flattened f = flattenFile(dir / "s.x3d", texturedShape("\"q.png\""));
  EXPECT_EQ(f.list.textures.at(0).rgba[0], 0);
  EXPECT_EQ(f.list.textures.at(0).rgba[2], 255);
}

TEST(FogRender, LinearFogIsTheClosedForm) {
  REQUIRE_DEVICE(device);
  // An unlit white quad 10 units from the viewer in black LINEAR fog of range 25:
  // f = (25 - d) / 25 with d the distance to the eye, so I = f * 1 + (1 - f) * 0.
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Fog color='0 0 0' visibilityRange='25'/><Shape>" + std::string(kQuad) + "</Shape>");
  image::Image img = renderSquare(*device, f.list);
  auto hit = castRay(f.list, 100, 100, 50, 50);
  ASSERT_TRUE(hit);
  float d = glm::length(hit->position - f.list.camera.position());
  int expected = int(std::round(255 * (25 - d) / 25));
  EXPECT_NEAR(pixelAt(img, 50, 50).r, expected, 2);
  EXPECT_GT(expected, 100) << "the probe must see partial fog";
  EXPECT_LT(expected, 200);
}

TEST(FogRender, ExponentialFog) {
  REQUIRE_DEVICE(device);
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Fog color='1 1 1' fogType='EXPONENTIAL' visibilityRange='30'/><Shape>"
      "<Appearance><Material diffuseColor='0 0 0' emissiveColor='0 0 0'/></Appearance>" +
      std::string(kQuad) + "</Shape>");
  image::Image img = renderSquare(*device, f.list);
  auto hit = castRay(f.list, 100, 100, 50, 50);
  ASSERT_TRUE(hit);
  float d = glm::length(hit->position - f.list.camera.position());
  float fog = std::exp(-d / (30 - d));  // black surface, white fog: I = 1 - f
  EXPECT_NEAR(pixelAt(img, 50, 50).g, int(std::round(255 * (1 - fog))), 2);
}

TEST(BackgroundRender, SkyGradientByAngleFromTheZenith) {
  REQUIRE_DEVICE(device);
  // Looking straight down -Z, the view centre is 90 degrees from the zenith: halfway between
  // sky colours at 0 (black) and pi (white) -> grey 0.5; a plain sky is the clear colour.
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<Background skyColor='0 0 0 1 1 1' skyAngle='3.14159265'/>");
  image::Image img = renderSquare(*device, f.list);
  EXPECT_NEAR(pixelAt(img, 50, 50).r, 128, 2);
  EXPECT_LT(pixelAt(img, 50, 5).r, pixelAt(img, 50, 95).r) << "darker towards the zenith";
  Flattened plain = flattenFile(tempDir() / "t.x3d", "<Background skyColor='0.2 0.4 0.6'/>");
  image::Image flat = renderSquare(*device, plain.list);
  EXPECT_EQ(pixelAt(flat, 10, 10), glm::ivec3(51, 102, 153));
}

// The front face hangs at -Z: straight ahead its texel (the white of its letter F at the
// image's centre); straight up, where no top face is given, the sky.
TEST(BackgroundRender, PanoramaFacesShowWhereTheyHangAndTheSkyElsewhere) {
  REQUIRE_DEVICE(device);
  const fs::path dir = tempDir();
  fs::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/sky_front.png", dir / "front.png",
                fs::copy_options::overwrite_existing);
  const std::string background =
      "<Background skyColor='0.2 0.4 0.6' frontUrl='\"front.png\"'/>";
  Flattened ahead = flattenFile(dir / "a.x3d", background + "<Viewpoint position='0 0 0'/>");
  Flattened up = flattenFile(dir / "b.x3d", background +
                             "<Viewpoint position='0 0 0' orientation='1 0 0 1.5708'/>");
  EXPECT_EQ(pixelAt(renderSquare(*device, ahead.list), 50, 50), glm::ivec3(250, 250, 250));
  EXPECT_EQ(pixelAt(renderSquare(*device, up.list), 50, 50), glm::ivec3(51, 102, 153));
  // Near the left edge of the view ahead, the face's red with its grid: not the sky.
  glm::ivec3 side = pixelAt(renderSquare(*device, ahead.list), 5, 50);
  EXPECT_GT(side.r, side.b) << side.r << " " << side.g << " " << side.b;
}

TEST(TransparencyRender, BlendedOverTheOpaqueShapeBehind) {
  REQUIRE_DEVICE(device);
  // An opaque emissive red quad at z = -1 behind a 40% transparent emissive blue quad at z = 0
  // (listed first, so sorting is what puts it last): 0.6 * blue + 0.4 * red.
  Flattened f = flattenFile(tempDir() / "s.x3d",
      "<NavigationInfo headlight='false'/>"
      "<Shape><Appearance><Material diffuseColor='0 0 0' emissiveColor='0 0 1' "
      "transparency='0.4'/></Appearance>" + std::string(kQuad) + "</Shape>"
      "<Transform translation='0 0 -1'><Shape><Appearance><Material diffuseColor='0 0 0' "
      "emissiveColor='1 0 0'/></Appearance>" + kQuad + "</Shape></Transform>");
  image::Image img = renderSquare(*device, f.list);
  glm::ivec3 p = pixelAt(img, 50, 50);
  EXPECT_NEAR(p.r, 102, 2);
  EXPECT_NEAR(p.b, 153, 2);
}

TEST(Mipmaps, BoxAveragesAndNearestCopiesOneTexelOfEachBlock) {
  // A 2x2 image, rows bottom-up: (10, 20 / 30, 40) in the red channel.
  std::vector<uint8_t> rgba = {10, 0, 0, 255, 20, 0, 0, 255, 30, 0, 0, 255, 40, 0, 0, 255};
  auto box = image::mipChain(rgba.data(), 2, 2, image::MipFilter::Box);
  ASSERT_EQ(box.size(), 1u);
  EXPECT_EQ(box[0].width, 1u);
  EXPECT_EQ(box[0].rgba[0], 25);
  auto nearest = image::mipChain(rgba.data(), 2, 2, image::MipFilter::Nearest);
  EXPECT_EQ(nearest[0].rgba[0], 20) << "first stored row (the bottom), second column";
  auto odd = image::mipChain(std::vector<uint8_t>(5 * 3 * 4, 7).data(), 5, 3, image::MipFilter::Box);
  ASSERT_EQ(odd.size(), 2u) << "5x3 -> 2x1 -> 1x1";
  EXPECT_EQ(odd[0].width, 2u);
  EXPECT_EQ(odd[0].height, 1u);
  EXPECT_EQ(odd[1].rgba[0], 7);
}

TEST(TextureRender, TrilinearAveragesAMinifiedCheckerAndTheReferenceFilterAliases) {
  REQUIRE_DEVICE(device);
  // A 64x64 one-texel checker on a quad 32 pixels across, head on: minified exactly 2:1, so
  // the mip level is 1, where a box filter gives the mean grey and the reference browser's
  // point-sampled mipmaps give one of the two colours everywhere.
  auto dir = tempDir();
  std::vector<uint8_t> px(64 * 64 * 4);
  for (int i = 0; i < 64 * 64; ++i) {
    uint8_t v = ((i % 64) + (i / 64)) % 2 ? 255 : 0;
    px[i * 4] = px[i * 4 + 1] = px[i * 4 + 2] = v;
    px[i * 4 + 3] = 255;
  }
  ASSERT_TRUE(stbi_write_png((dir / "c.png").string().c_str(), 64, 64, 4, px.data(), 64 * 4));
  // 128 pixels span 2 * 10 * tan(pi/8) = 8.284 units at the default distance: 32 px = 2.071.
  Flattened f = flattenFile(dir / "s.x3d",
      "<NavigationInfo headlight='false'/><Shape><Appearance><ImageTexture url='\"c.png\"'/>"
      "</Appearance><IndexedFaceSet coordIndex='0 1 2 3' texCoordIndex='0 1 2 3'>"
      "<Coordinate point='-1.0355 -1.0355 0 1.0355 -1.0355 0 1.0355 1.0355 0 -1.0355 1.0355 0'/>"
      "<TextureCoordinate point='0 0 1 0 1 1 0 1'/></IndexedFaceSet></Shape>");
  image::Image trilinear = render(*device, f.list, 128, 128, gpu::Shading::Phong, 1);
  image::Image reference = render(*device, f.list, 128, 128, gpu::Shading::Phong, 1,
                                  gpu::TextureFilter::Reference);
  for (uint32_t p : {56u, 60u, 64u, 70u}) {
    EXPECT_NEAR(pixelAt(trilinear, p, p).r, 128, 2) << "pixel " << p;
    int r = pixelAt(reference, p, p).r;
    EXPECT_TRUE(r <= 2 || r >= 253) << "pixel " << p << ": " << r;
  }
}

// TextureProperties on the GPU: CLAMP_TO_BOUNDARY reads the border colour (the spec; X_ITE
// clamps to the edge), and NEAREST_PIXEL magnification gives the texels themselves.
TEST(TextureRender, ClampToBoundaryShowsTheBorderColour) {
  REQUIRE_DEVICE(device);
  // 30 pixels span 2 * 10 * tan(pi/8) = 8.284 units at the default distance; 90 span 24.85.
  Flattened f = flattenXml(
      "<NavigationInfo headlight='false'/><Shape><Appearance>"
      "<PixelTexture image='2 1 3 0xFF0000 0x0000FF'><TextureProperties boundaryModeS='CLAMP_TO_BOUNDARY' "
      "borderColor='1 1 1 1' magnificationFilter='NEAREST_PIXEL'/></PixelTexture></Appearance>"
      "<IndexedFaceSet coordIndex='0 1 2 3' texCoordIndex='0 1 2 3'>"
      "<Coordinate point='-12.426 -4.142 0 12.426 -4.142 0 12.426 4.142 0 -12.426 4.142 0'/>"
      "<TextureCoordinate point='-1 0 2 0 2 1 -1 1'/></IndexedFaceSet></Shape>");
  ASSERT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  image::Image img = render(*device, f.list, 90, 30, gpu::Shading::Phong, 1);
  // s = (x + 0.5) / 90 * 3 - 1: outside [0, 1] at x 5 and 85, red and blue texels at 40 and 50.
  EXPECT_EQ(pixelAt(img, 5, 15), glm::ivec3(255, 255, 255));
  EXPECT_EQ(pixelAt(img, 40, 15), glm::ivec3(255, 0, 0));
  EXPECT_EQ(pixelAt(img, 50, 15), glm::ivec3(0, 0, 255));
  EXPECT_EQ(pixelAt(img, 85, 15), glm::ivec3(255, 255, 255));
}

// generateMipMaps FALSE (TextureProperties' default) leaves level 0 alone: a one-texel checker
// minified 2:1 is point sampled into black or white; with mipmaps it averages to grey.
TEST(TextureRender, GenerateMipMapsDecidesWhetherAMinifiedTextureAverages) {
  REQUIRE_DEVICE(device);
  std::string checker = "64 64 1";
  for (int i = 0; i < 64 * 64; ++i) checker += ((i % 64) + (i / 64)) % 2 ? " 0xFF" : " 0x00";
  auto quad = [&](const std::string& properties) {
    return flattenXml(
        "<NavigationInfo headlight='false'/><Shape><Appearance><PixelTexture image='" + checker + "'>" +
        properties + "</PixelTexture></Appearance><IndexedFaceSet coordIndex='0 1 2 3' texCoordIndex='0 1 2 3'>"
        "<Coordinate point='-1.0355 -1.0355 0 1.0355 -1.0355 0 1.0355 1.0355 0 -1.0355 1.0355 0'/>"
        "<TextureCoordinate point='0 0 1 0 1 1 0 1'/></IndexedFaceSet></Shape>");
  };
  Flattened levelZero = quad("<TextureProperties minificationFilter='NEAREST_PIXEL'/>");
  Flattened mipmapped = quad("<TextureProperties generateMipMaps='true' minificationFilter='AVG_PIXEL_AVG_MIPMAP'/>");
  ASSERT_TRUE(levelZero.parsed.diagnostics.items.empty()) << allDiagnostics(levelZero.parsed.diagnostics);
  image::Image aliased = render(*device, levelZero.list, 128, 128, gpu::Shading::Phong, 1);
  image::Image averaged = render(*device, mipmapped.list, 128, 128, gpu::Shading::Phong, 1);
  for (uint32_t p : {56u, 60u, 64u, 70u}) {
    const int r = pixelAt(aliased, p, p).r;
    EXPECT_TRUE(r <= 2 || r >= 253) << "pixel " << p << ": " << r;
    EXPECT_NEAR(pixelAt(averaged, p, p).r, 128, 2) << "pixel " << p;
  }
}
