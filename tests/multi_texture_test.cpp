// MultiTexture, MultiTextureTransform and MultiTextureCoordinate (X3D 18.4.3-18.4.5): what
// flatten reads of them, the stage combination (scene/multi_texture.cpp, X_ITE's rules), and
// the GPU's combination against it.
#include <gtest/gtest.h>

#include <array>

#include "scene/multi_texture.h"
#include "scene/probe.h"
#include "test_support.h"

using namespace testing_support;

namespace {

// A 6-unit box facing the default viewpoint, unlit, with `appearance` inside its Appearance.
std::string box(const std::string& appearance, const std::string& material = "") {
  return "<Shape><Appearance>" + material + appearance + "</Appearance><Box size='6 6 6'/></Shape>";
}

// Two 1x1 PixelTextures: (0.8, 0.4, 0.2) and (0.2, 0.4, 0.6).
const std::string kTwoTexels = "<PixelTexture image='1 1 3 0xCC6633'/><PixelTexture image='1 1 3 0x336699'/>";

scene::TextureStage stage(scene::TextureMode mode,
                          scene::TextureSource source = scene::TextureSource::Default,
                          scene::TextureFunction function = scene::TextureFunction::Default) {
  return {.mode = mode, .alphaMode = mode, .source = source, .function = function};
}

void expectNear(glm::vec4 got, glm::vec4 want, const char* what) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 1e-5f) << what << " channel " << c;
}

}  // namespace

TEST(MultiTexture, FlattenReadsStagesModesSourcesAndFunctions) {
  Flattened f = flattenXml(box("<MultiTexture mode='\"MODULATE\" \"ADD,REPLACE\" \"BOGUS\"' "
                               "source='\"\" \"FACTOR\"' function='\"COMPLEMENT\"' color='0.1 0.2 0.3' "
                               "alpha='0.5'>" + kTwoTexels + "<PixelTexture image='1 1 1 0x80'/></MultiTexture>"));
  const scene::Draw& d = f.list.draws.at(0);
  ASSERT_TRUE(d.multiTexture.has_value());
  EXPECT_EQ(d.texture, -1) << "the stages take the single texture's place";
  const std::vector<scene::TextureStage>& s = d.multiTexture->stages;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].mode, scene::TextureMode::Modulate);
  EXPECT_EQ(s[0].function, scene::TextureFunction::Complement);
  EXPECT_EQ(s[1].mode, scene::TextureMode::Add);
  EXPECT_EQ(s[1].alphaMode, scene::TextureMode::Replace) << "'RGB,ALPHA'";
  EXPECT_EQ(s[1].source, scene::TextureSource::Factor);
  EXPECT_EQ(s[2].mode, scene::TextureMode::Modulate) << "an unknown mode is MODULATE, as X_ITE's";
  for (const scene::TextureStage& t : s) EXPECT_GE(t.texture, 0);
  expectNear(d.multiTexture->factor, {0.1f, 0.2f, 0.3f, 0.5f}, "factor");
  const std::string all = allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(all.find("mode 'BOGUS'"), std::string::npos) << all;
  EXPECT_EQ(all.find("not drawn"), std::string::npos) << all;
  EXPECT_FALSE(d.transparent) << "X_ITE's rule: only a stage's texture makes it translucent";
}

TEST(MultiTexture, CastlesSlashPairsAreUnknownModesAsX_ITEReadsThem) {
  Flattened f = flattenXml(box("<MultiTexture mode='\"REPLACE\" \"SUBTRACT / SELECTARG2\"' "
                               "source='\"\" \" / FACTOR\"'>" + kTwoTexels + "</MultiTexture>"));
  ASSERT_TRUE(f.list.draws.at(0).multiTexture.has_value());
  const scene::TextureStage& s = f.list.draws[0].multiTexture->stages.at(1);
  EXPECT_EQ(s.mode, scene::TextureMode::Modulate);
  EXPECT_EQ(s.alphaMode, scene::TextureMode::Modulate);
  EXPECT_EQ(s.source, scene::TextureSource::Default);
  const std::string all = allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(all.find("mode 'SUBTRACT / SELECTARG2'"), std::string::npos) << all;
  EXPECT_NE(all.find("source '/ FACTOR'"), std::string::npos) << all;
}

TEST(MultiTexture, MoreThanFourStagesWarnAndKeepTheFirstFour) {
  std::string five;
  for (int i = 0; i < 5; ++i) five += "<PixelTexture image='1 1 1 0xFF'/>";
  Flattened f = flattenXml(box("<MultiTexture>" + five + "</MultiTexture>"));
  ASSERT_TRUE(f.list.draws.at(0).multiTexture.has_value());
  EXPECT_EQ(f.list.draws[0].multiTexture->stages.size(), scene::kMaxTextureStages);
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find("has 5 textures"), std::string::npos)
      << allDiagnostics(f.parsed.diagnostics);
}

TEST(MultiTexture, AStagePastTheLastTransformOrCoordinateTakesTheLast) {
  const std::string three = kTwoTexels + "<PixelTexture image='1 1 1 0xFF'/>";
  Flattened f = flattenXml(
      "<Shape><Appearance><MultiTexture>" + three + "</MultiTexture><MultiTextureTransform>"
      "<TextureTransform scale='2 2'/><TextureTransform translation='0.5 0'/></MultiTextureTransform>"
      "</Appearance><IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<MultiTextureCoordinate><TextureCoordinate point='0 0 1 0 0 1'/>"
      "<TextureCoordinateGenerator mode='SPHERE'/></MultiTextureCoordinate></IndexedFaceSet></Shape>");
  const scene::Draw& d = f.list.draws.at(0);
  ASSERT_TRUE(d.multiTexture.has_value());
  const std::vector<scene::TextureStage>& s = d.multiTexture->stages;
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].textureFromTexCoord[0][0], 2.0f);
  EXPECT_EQ(s[1].textureFromTexCoord[3][0], 0.5f);
  EXPECT_EQ(s[2].textureFromTexCoord[3][0], 0.5f) << "the last transform";
  EXPECT_EQ(s[0].texGen, scene::TextureGeneration::None);
  EXPECT_EQ(s[1].texGen, scene::TextureGeneration::Sphere);
  EXPECT_EQ(s[2].texGen, scene::TextureGeneration::Sphere) << "the last coordinate entry";
  const scene::Mesh& mesh = f.list.meshes.at(d.mesh);
  ASSERT_FALSE(mesh.texCoords.empty()) << "the MultiTextureCoordinate's TextureCoordinate is the mesh's";
  EXPECT_EQ(mesh.texCoords.at(1), glm::vec2(1, 0));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
}

TEST(MultiTexture, ASecondTextureCoordinateSetWarns) {
  Flattened f = flattenXml(
      "<Shape><Appearance><MultiTexture>" + kTwoTexels + "</MultiTexture></Appearance>"
      "<IndexedFaceSet coordIndex='0 1 2 -1'><Coordinate point='0 0 0 1 0 0 0 1 0'/>"
      "<MultiTextureCoordinate><TextureCoordinate point='0 0 1 0 0 1'/>"
      "<TextureCoordinate point='0 0 2 0 0 2'/></MultiTextureCoordinate></IndexedFaceSet></Shape>");
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find("holds more than one TextureCoordinate"), std::string::npos)
      << allDiagnostics(f.parsed.diagnostics);
}

TEST(MultiTexture, StagesCombineAsX_ITEsGetTextureColor) {
  using M = scene::TextureMode;
  using S = scene::TextureSource;
  const glm::vec4 diffuse(0.5f, 0.5f, 0.5f, 0.8f), specular(0.3f, 0.3f, 0.3f, 0.8f);
  const std::array<glm::vec4, 2> texels{glm::vec4(0.8f, 0.4f, 0.2f, 1.0f), glm::vec4(0.2f, 0.4f, 0.6f, 0.5f)};
  auto combine = [&](std::vector<scene::TextureStage> stages, glm::vec4 factor = glm::vec4(1.0f)) {
    return scene::combineStages({.stages = std::move(stages), .factor = factor}, texels, diffuse, specular);
  };
  expectNear(combine({stage(M::Modulate), stage(M::Add)}), {0.6f, 0.6f, 0.7f, 1.3f}, "MODULATE, ADD");
  expectNear(combine({stage(M::Replace), stage(M::Subtract)}), {-0.6f, 0.0f, 0.4f, -0.5f}, "SUBTRACT: texel - current");
  expectNear(combine({stage(M::Modulate, S::Diffuse)}), {0.25f, 0.25f, 0.25f, 0.64f}, "DIFFUSE source");
  expectNear(combine({stage(M::Replace, S::Specular)}), specular, "SPECULAR source");
  expectNear(combine({stage(M::Replace), stage(M::BlendFactorAlpha, S::Factor)}, {0.0f, 0.0f, 1.0f, 0.25f}),
             {0.6f, 0.3f, 0.4f, 0.8125f}, "BLENDFACTORALPHA of the FACTOR colour");
  expectNear(combine({stage(M::Replace, S::Default, scene::TextureFunction::Complement)}),
             {0.2f, 0.6f, 0.8f, 0.0f}, "COMPLEMENT");
  expectNear(combine({stage(M::Replace, S::Default, scene::TextureFunction::AlphaReplicate)}),
             {0.8f, 0.4f, 0.2f, 0.8f}, "ALPHAREPLICATE takes the current alpha");
  expectNear(combine({stage(M::Replace), stage(M::Off)}), texels[0], "OFF leaves the colour");
  expectNear(combine({stage(M::Replace), stage(M::SelectArg2)}), texels[0], "SELECTARG2: the current colour");
  expectNear(combine({stage(M::Replace), stage(M::BlendTextureAlpha)}), {0.5f, 0.4f, 0.4f, 0.75f},
             "BLENDTEXTUREALPHA");
  expectNear(combine({stage(M::Replace), stage(M::DotProduct3)}), glm::vec4(-0.44f), "DOTPRODUCT3");
  scene::TextureStage split = stage(M::Modulate);
  split.alphaMode = M::Replace;
  expectNear(combine({split}), {0.4f, 0.2f, 0.1f, 1.0f}, "RGB MODULATE, alpha REPLACE");
}

TEST(MultiTexture, TheGpuCombinesStagesAsTheCpuTwin) {
  REQUIRE_DEVICE(device);
  const std::array<glm::vec4, 2> texels{glm::vec4(0.8f, 0.4f, 0.2f, 1.0f), glm::vec4(0.2f, 0.4f, 0.6f, 1.0f)};
  for (const char* mode : {"'\"MODULATE\" \"ADD\"'", "'\"REPLACE\" \"SUBTRACT\"' source='\"\" \"FACTOR\"' color='0.9 0.9 0.9'",
                           "'\"MODULATE\" \"MODULATE2X\"'"}) {
    Flattened f = flattenXml(box(std::string("<MultiTexture mode=") + mode + ">" + kTwoTexels + "</MultiTexture>"));
    ASSERT_TRUE(f.list.draws.at(0).multiTexture.has_value()) << mode;
    const glm::vec4 want = glm::clamp(
        scene::combineStages(*f.list.draws[0].multiTexture, texels, glm::vec4(1.0f), glm::vec4(1.0f)), 0.0f, 1.0f);
    for (gpu::Shading shading : {gpu::Shading::Phong, gpu::Shading::Gouraud}) {
      image::Image img = render(*device, f.list, 32, 32, shading, 1);
      const auto p = pixelAt(img, 16, 16);
      EXPECT_NEAR(p.r, want.r * 255.0f, 2.0f) << mode;
      EXPECT_NEAR(p.g, want.g * 255.0f, 2.0f) << mode;
      EXPECT_NEAR(p.b, want.b * 255.0f, 2.0f) << mode;
    }
  }
}

TEST(MultiTexture, TheProbeSaysWhatTheGpuDraws) {
  REQUIRE_DEVICE(device);
  // Lit: Phong and Flat combine before lighting, Gouraud with the lit colour (X_ITE's order).
  Flattened f = flattenXml(box("<MultiTexture mode='\"MODULATE\" \"ADD\" \"MODULATE2X\"'>" + kTwoTexels +
                                   "<PixelTexture image='1 1 1 0x60'/></MultiTexture>",
                               "<Material diffuseColor='0.5 0.6 0.7' specularColor='0.3 0.3 0.3'/>"));
  for (gpu::Shading shading : {gpu::Shading::Phong, gpu::Shading::Gouraud, gpu::Shading::Flat}) {
    const image::Image img = render(*device, f.list, 32, 32, shading, 1);
    const probe::Result r = probe::probe(f.list, img, shading, 16, 12);
    ASSERT_EQ(r.stageTexels.size(), 3u);
    const glm::ivec3 gap = glm::abs(probe::toLevels(r.mode(shading).color) - r.rendered);
    EXPECT_LE(std::max({gap.x, gap.y, gap.z}), 2) << probe::formatText(r, "box");
  }
}

TEST(MultiTexture, APhysicalMaterialCombinesBeforeLightingInEveryMode) {
  REQUIRE_DEVICE(device);
  // Lit per pixel in every mode (X_ITE has no per-vertex physical lighting): a black REPLACE
  // stage leaves the white base colour black in GOURAUD too.
  Flattened f = flattenXml(box("<MultiTexture mode='\"REPLACE\"'><PixelTexture image='1 1 3 0x000000'/></MultiTexture>",
                               "<PhysicalMaterial baseColor='1 1 1' metallic='0' roughness='1'/>"));
  Flattened plain = flattenXml(box("", "<PhysicalMaterial baseColor='1 1 1' metallic='0' roughness='1'/>"));
  for (gpu::Shading shading : {gpu::Shading::Phong, gpu::Shading::Gouraud, gpu::Shading::Flat}) {
    EXPECT_LT(pixelAt(render(*device, f.list, 32, 32, shading, 1), 16, 16).g, 20);
    EXPECT_GT(pixelAt(render(*device, plain.list, 32, 32, shading, 1), 16, 16).g, 100) << "the test's premise";
  }
}
