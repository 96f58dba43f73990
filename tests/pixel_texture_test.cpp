// PixelTexture (an SFImage's texels) and TextureProperties (how a texture is sampled), from
// nodes to the DrawList, in the three encodings; and the CPU twin of the samplers they choose.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <unordered_set>

#include "scene/flatten.h"
#include "scene/texel_sampling.h"
#include "scene/texture_sampling.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace scene;
using namespace testing_support;

namespace {

std::string shapeWith(const std::string& texture) {
  return "<Shape><Appearance><Material/>" + texture +
         "</Appearance><IndexedFaceSet coordIndex='0 1 2 3'>"
         "<Coordinate point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/></IndexedFaceSet></Shape>";
}

// The one texture of a one-shape scene, expecting no diagnostic.
Texture onlyTexture(const Flattened& f) {
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.list.textures.size(), 1u);
  EXPECT_EQ(f.list.draws.at(0).texture, 0);
  return f.list.textures.empty() ? Texture{} : f.list.textures[0];
}

std::array<int, 4> texelAt(const Texture& t, uint32_t x, uint32_t y) {
  const uint8_t* p = &t.rgba[(size_t(y) * t.width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

// The first diagnostic's message, or "" (and a failure) without one.
std::string firstMessage(const Flattened& f) {
  EXPECT_FALSE(f.parsed.diagnostics.items.empty()) << "a warning was expected";
  return f.parsed.diagnostics.items.empty() ? "" : f.parsed.diagnostics.items[0].format();
}

}  // namespace

TEST(PixelTexture, EachComponentCountIsItsBytesHighToLowAndTheFirstPixelIsBottomLeft) {
  {  // one component: intensity
    Texture t = onlyTexture(flattenXml(shapeWith("<PixelTexture image='2 1 1 0x20 0xF0'/>")));
    EXPECT_EQ(t.channels, 1u);
    EXPECT_EQ(texelAt(t, 0, 0), (std::array<int, 4>{0x20, 0x20, 0x20, 255}));
    EXPECT_EQ(texelAt(t, 1, 0), (std::array<int, 4>{0xF0, 0xF0, 0xF0, 255}));
    EXPECT_FALSE(t.translucent);
  }
  {  // two: intensity then alpha
    Texture t = onlyTexture(flattenXml(shapeWith("<PixelTexture image='1 1 2 0x8040'/>")));
    EXPECT_EQ(t.channels, 2u);
    EXPECT_EQ(texelAt(t, 0, 0), (std::array<int, 4>{0x80, 0x80, 0x80, 0x40}));
    EXPECT_TRUE(t.translucent);
  }
  {  // three: RGB; row 0 is the image's first row, the bottom one (t = 0)
    Texture t = onlyTexture(flattenXml(shapeWith("<PixelTexture image='1 2 3 0xFF8000 0x0000FF'/>")));
    EXPECT_EQ(t.channels, 3u);
    EXPECT_EQ(texelAt(t, 0, 0), (std::array<int, 4>{255, 0x80, 0, 255}));
    EXPECT_EQ(texelAt(t, 0, 1), (std::array<int, 4>{0, 0, 255, 255}));
    EXPECT_EQ(sampleTexture(t, {0.5f, 0.25f}), glm::vec4(1, 0x80 / 255.0f, 0, 1)) << "t = 0 is the first row";
  }
  {  // four: RGBA, decimal as well as hexadecimal
    Texture t = onlyTexture(flattenXml(shapeWith("<PixelTexture image='1 1 4 4278190335'/>")));
    EXPECT_EQ(texelAt(t, 0, 0), (std::array<int, 4>{255, 0, 0, 255}));  // 0xFF0000FF
  }
}

TEST(PixelTexture, TheDefaultImageIsNoTextureWithoutAWarning) {
  Flattened f = flattenXml(shapeWith("<PixelTexture/>"));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_TRUE(f.list.textures.empty());
  EXPECT_EQ(f.list.draws.at(0).texture, -1);
}

TEST(PixelTexture, AnImageThatDisagreesWithItselfIsWarnedAtItsLineAndDrawnUntextured) {
  const std::pair<const char*, const char*> cases[] = {
      {"2 2 3 0xFF 0xFF 0xFF", "is 2 x 2 but has 3 pixels"},
      {"2 2 5 1 2 3 4", "has 5 components (1 to 4)"},
      {"-1 2 1 0 0", "negative width or height"},
      {"0 2 1 7", "has pixels but a width or height of 0"},
      {"2", "needs width, height and components first"},
  };
  for (const auto& [image, why] : cases) {
    Flattened f = flattenXml("\n" + shapeWith(std::string("<PixelTexture image='") + image + "'/>"));
    const std::string message = firstMessage(f);
    EXPECT_NE(message.find("test.x3d:5"), std::string::npos) << message;
    EXPECT_NE(message.find(why), std::string::npos) << image << ": " << message;
    EXPECT_EQ(f.list.draws.at(0).texture, -1) << image;
  }
}

TEST(PixelTexture, AHugeSizeWithFewPixelsIsAnErrorNotAnAllocation) {
  const auto start = std::chrono::steady_clock::now();
  Flattened f = flattenXml(shapeWith("<PixelTexture image='2000000000 2000000000 4 0xFF'/>"));
  EXPECT_NE(firstMessage(f).find("but has 1 pixels"), std::string::npos);
  EXPECT_EQ(f.list.draws.at(0).texture, -1);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(PixelTexture, PixelValuesWiderThanTheirComponentsAreWarnedAndMasked) {
  Flattened f = flattenXml(shapeWith("<PixelTexture image='1 1 1 0x1FF'/>"));
  EXPECT_NE(firstMessage(f).find("wider than 1 byte(s)"), std::string::npos);
  ASSERT_EQ(f.list.textures.size(), 1u);
  EXPECT_EQ(texelAt(f.list.textures[0], 0, 0), (std::array<int, 4>{255, 255, 255, 255}));
}

TEST(PixelTexture, ClassicAndJsonEncodingsGiveTheSameTexels) {
  const std::string classic =
      "#X3D V4.0 utf8\nShape { appearance Appearance { texture PixelTexture {\n"
      "  image 2 1 3 0xFF0000 0x00FF00 repeatS FALSE } }\n"
      "geometry IndexedFaceSet { coord Coordinate { point [-1 -1 0, 1 -1 0, 1 1 0] } coordIndex [0 1 2] } }\n";
  const std::string json = R"({"X3D": {"Scene": {"-children": [{"Shape": {
      "-appearance": {"Appearance": {"-texture": {"PixelTexture": {"@image": [2, 1, 3, 16711680, 65280],
      "@repeatS": false}}}},
      "-geometry": {"IndexedFaceSet": {"@coordIndex": [0, 1, 2],
        "-coord": {"Coordinate": {"@point": [-1, -1, 0, 1, -1, 0, 1, 1, 0]}}}}}}]}}})";
  for (const std::string& text : {classic, json}) {
    x3d::ParseResult parsed = x3d::parseString(text, "scene");
    DrawList list = flatten(parsed.scene, {}, parsed.diagnostics);
    EXPECT_TRUE(parsed.diagnostics.items.empty()) << allDiagnostics(parsed.diagnostics);
    ASSERT_EQ(list.textures.size(), 1u) << text;
    const Texture& t = list.textures[0];
    EXPECT_EQ(t.width, 2u);
    EXPECT_EQ(texelAt(t, 0, 0), (std::array<int, 4>{255, 0, 0, 255}));
    EXPECT_EQ(texelAt(t, 1, 0), (std::array<int, 4>{0, 255, 0, 255}));
    EXPECT_EQ(t.sampling.wrapS, TextureWrap::ClampToEdge);
    EXPECT_EQ(t.sampling.wrapT, TextureWrap::Repeat);
  }
}

TEST(PixelTexture, AnImageSetAfterTheFirstFlattenIsDecodedAgainAndFlagged) {
  Flattened f = flattenXml(shapeWith("<PixelTexture DEF='p' image='1 1 1 0x10'/>"));
  FlattenCache cache;
  FlattenOptions options{.cache = &cache};
  DrawList first = flatten(f.parsed.scene, options, f.parsed.diagnostics);
  EXPECT_FALSE(first.texelsChanged);
  auto& node = static_cast<x3d::PixelTexture&>(*f.parsed.scene.defs.at("p"));
  node.image = {1, 1, 1, 0xC0};
  DrawList unchanged = flatten(f.parsed.scene, options, f.parsed.diagnostics);
  EXPECT_EQ(texelAt(unchanged.textures.at(0), 0, 0)[0], 0x10) << "the cache, without a change";
  std::unordered_set<const x3d::Node*> changed{&node};
  options.changed = &changed;
  DrawList second = flatten(f.parsed.scene, options, f.parsed.diagnostics);
  EXPECT_TRUE(second.texelsChanged);
  EXPECT_EQ(texelAt(second.textures.at(0), 0, 0)[0], 0xC0);
}

// Without a TextureProperties, as X_ITE samples (texture_sampling.h).
TEST(TextureSampling, WithoutPropertiesSmallTexturesAreNearestAndTheRestTrilinear) {
  auto image = [](int size) {
    std::string s = std::to_string(size) + " " + std::to_string(size) + " 1";
    for (int i = 0; i < size * size; ++i) s += " 0x80";
    return s;
  };
  Texture small = onlyTexture(flattenXml(shapeWith("<PixelTexture image='" + image(15) + "' repeatT='false'/>")));
  EXPECT_TRUE(small.sampling.nearestMagnification);
  EXPECT_TRUE(small.sampling.nearestMinification);
  EXPECT_EQ(small.sampling.mipmaps, MipmapMode::None);
  EXPECT_EQ(small.sampling.wrapS, TextureWrap::Repeat);
  EXPECT_EQ(small.sampling.wrapT, TextureWrap::ClampToEdge);
  Texture large = onlyTexture(flattenXml(shapeWith("<PixelTexture image='" + image(16) + "'/>")));
  EXPECT_EQ(large.sampling, TextureSampling{}) << "bilinear, trilinear mipmaps, repeat";
}

TEST(TextureSampling, PropertiesReplaceRepeatAndDefaultToNoMipmaps) {
  Texture t = onlyTexture(flattenXml(shapeWith(
      "<PixelTexture image='1 1 1 0xFF' repeatS='false'><TextureProperties boundaryModeT='MIRRORED_REPEAT'/>"
      "</PixelTexture>")));
  EXPECT_EQ(t.sampling.wrapS, TextureWrap::Repeat) << "boundaryModeS REPEAT, not repeatS";
  EXPECT_EQ(t.sampling.wrapT, TextureWrap::MirroredRepeat);
  EXPECT_FALSE(t.sampling.nearestMagnification) << "DEFAULT is X_ITE's NICEST, even this small";
  EXPECT_EQ(t.sampling.mipmaps, MipmapMode::None) << "generateMipMaps FALSE by default";

  Texture mipmapped = onlyTexture(flattenXml(shapeWith(
      "<PixelTexture image='1 1 1 0xFF'><TextureProperties generateMipMaps='true' "
      "minificationFilter='NEAREST_PIXEL_NEAREST_MIPMAP' magnificationFilter='NEAREST_PIXEL' "
      "boundaryModeS='CLAMP' boundaryModeT='CLAMP_TO_EDGE' anisotropicDegree='8'/></PixelTexture>")));
  EXPECT_TRUE(mipmapped.sampling.nearestMinification);
  EXPECT_TRUE(mipmapped.sampling.nearestMagnification);
  EXPECT_EQ(mipmapped.sampling.mipmaps, MipmapMode::Nearest);
  EXPECT_EQ(mipmapped.sampling.wrapS, TextureWrap::ClampToEdge) << "CLAMP is CLAMP_TO_EDGE";
  EXPECT_EQ(mipmapped.sampling.wrapT, TextureWrap::ClampToEdge);
  EXPECT_EQ(mipmapped.sampling.anisotropy, 8.0f);
}

TEST(TextureSampling, AnX3D3FileDefaultsTheFiltersToFastest) {
  x3d::ParseResult parsed = x3d::parseString(
      "<X3D version='3.3'><Scene>" +
      shapeWith("<PixelTexture image='1 1 1 0xFF'><TextureProperties/></PixelTexture>") +
      "</Scene></X3D>");
  DrawList list = flatten(parsed.scene, {}, parsed.diagnostics);
  ASSERT_EQ(list.textures.size(), 1u);
  EXPECT_TRUE(list.textures[0].sampling.nearestMagnification);
  EXPECT_TRUE(list.textures[0].sampling.nearestMinification);
}

TEST(TextureSampling, ClampToBoundaryReadsTheBorderColourAsTheSpecSays) {
  Texture white = onlyTexture(flattenXml(shapeWith(
      "<PixelTexture image='1 1 3 0xFF0000'><TextureProperties boundaryModeS='CLAMP_TO_BOUNDARY' "
      "borderColor='1 1 1 1' magnificationFilter='NEAREST_PIXEL'/></PixelTexture>")));
  EXPECT_EQ(white.sampling.wrapS, TextureWrap::ClampToBorder);
  EXPECT_EQ(white.sampling.border, TextureBorder::OpaqueWhite);
  EXPECT_EQ(sampleTexture(white, {0.5f, 0.5f}), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(sampleTexture(white, {1.5f, 0.5f}), glm::vec4(1)) << "outside [0, 1] in s: the border";
  EXPECT_EQ(sampleTexture(white, {0.5f, 7.5f}), glm::vec4(1, 0, 0, 1)) << "t repeats";

  Flattened grey = flattenXml(shapeWith(
      "<PixelTexture image='1 1 3 0xFF0000'><TextureProperties boundaryModeT='CLAMP_TO_BOUNDARY' "
      "borderColor='0.2 0.2 0.2 1'/></PixelTexture>"));
  EXPECT_NE(firstMessage(grey).find("the nearest of them is used"), std::string::npos);
  ASSERT_EQ(grey.list.textures.size(), 1u);
  EXPECT_EQ(grey.list.textures[0].sampling.border, TextureBorder::OpaqueBlack);
}

TEST(TextureSampling, UnknownValuesAreWarnedWithWhatIsUsed) {
  Flattened f = flattenXml("\n\n" + shapeWith(
      "<PixelTexture image='1 1 1 0xFF'><TextureProperties minificationFilter='BLURRY' "
      "boundaryModeS='WRAP'/></PixelTexture>"));
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 2u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find("test.x3d:6: warning: <TextureProperties> minificationFilter 'BLURRY' is not an X3D value; AVG_PIXEL_AVG_MIPMAP is used"),
            std::string::npos) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find("boundaryModeS 'WRAP' is not an X3D value; REPEAT is used"),
            std::string::npos);
  ASSERT_EQ(f.list.textures.size(), 1u);
  EXPECT_EQ(f.list.textures[0].sampling.wrapS, TextureWrap::Repeat);
}

// The probe's twin of the samplers: what Vulkan's address modes give outside [0, 1].
TEST(TextureSampling, TheCpuTwinWrapsAsVulkanDoes) {
  Texture t{.width = 3, .height = 1, .rgba = {10, 0, 0, 255, 20, 0, 0, 255, 30, 0, 0, 255}};
  t.sampling = {.wrapS = TextureWrap::MirroredRepeat, .nearestMagnification = true};
  auto red = [&](float s) { return int(std::lround(sampleTexture(t, {s, 0.5f}).r * 255)); };
  EXPECT_EQ(red(0.1f), 10);
  EXPECT_EQ(red(1.1f), 30) << "mirrored: 1 to 2 runs backwards";
  EXPECT_EQ(red(1.9f), 10);
  EXPECT_EQ(red(2.1f), 10) << "and 2 to 3 forwards again";
  EXPECT_EQ(red(-0.1f), 10);
  t.sampling.wrapS = TextureWrap::Repeat;
  EXPECT_EQ(red(1.9f), 30);
  t.sampling.nearestMagnification = false;
  EXPECT_EQ(red(0.5f), 20);
  EXPECT_EQ(red(1.0f / 3.0f), 15) << "bilinear halfway between the first two texel centres";
}

TEST(TextureSampling, ACubeMapTakesItsPropertiesFiltersAndItsFacesMayBePixelTextures) {
  std::string faces;
  for (const char* field : {"front", "back", "left", "right", "top", "bottom"})
    faces += std::string("<PixelTexture containerField='") + field + "Texture' image='1 1 3 0x336699'/>";
  Flattened f = flattenXml(shapeWith(
      "<ComposedCubeMapTexture>" + faces +
      "<TextureProperties magnificationFilter='NEAREST_PIXEL' boundaryModeS='REPEAT'/></ComposedCubeMapTexture>"));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.textures.size(), 1u);
  const Texture& cube = f.list.textures[0];
  EXPECT_TRUE(cube.cube);
  EXPECT_EQ(texelAt(cube, 0, 0), (std::array<int, 4>{0x33, 0x66, 0x99, 255}));
  EXPECT_TRUE(cube.sampling.nearestMagnification);
  EXPECT_EQ(cube.sampling.mipmaps, MipmapMode::None);
  EXPECT_EQ(cube.sampling.wrapS, TextureWrap::ClampToEdge) << "boundary modes do not apply to a cube";
}
