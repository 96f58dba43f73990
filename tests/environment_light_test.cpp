// EnvironmentLight (scene/environment_light.h, gpu/environment_maps.h): which draws it lights,
// what a flatten keeps of it, and on the device that it is all the light of the draws it
// reaches, turned by its rotation. Its picture against X_ITE is a conformance case
// (environment_light).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <glm/gtc/constants.hpp>

#include "image/png.h"
#include "scene/probe.h"
#include "test_support.h"

using namespace testing_support;

namespace {

// An EnvironmentLight of the lettered cube faces of scenes/textures (front F red, back B blue).
std::string environmentLight(const std::string& fields) {
  const std::string dir = VKX3D_SOURCE_DIR "/scenes/textures/cube_";
  std::string faces;
  for (const char* face : {"front", "back", "left", "right", "top", "bottom"})
    faces += std::string("<ImageTexture containerField='") + face + "Texture' url='\"" + dir + face + ".png\"'/>";
  return "<EnvironmentLight " + fields + "><ComposedCubeMapTexture containerField='specularTexture'>" + faces +
         "</ComposedCubeMapTexture></EnvironmentLight>";
}

const std::string kMirror =
    "<Shape><Appearance><PhysicalMaterial metallic='1' roughness='0'/></Appearance><Sphere radius='2'/></Shape>";

// The first EnvironmentLight that has a cube lights the scene; one without a specularTexture
// lights nothing, and so does any after the first, each said at its line. global FALSE scopes
// it as any light; its colour times intensity and its turn in the world are kept.
TEST(EnvironmentLight, TheFirstWithACubeLightsTheDrawsInItsScope) {
  Flattened f = flattenXml(
      "<EnvironmentLight/>\n"
      "<Transform rotation='0 1 0 1.5707963' scale='3 3 3'><Group>" +
      environmentLight("global='false' color='1 0.5 0.25' intensity='0.5' rotation='1 0 0 0'") + kMirror +
      "</Group></Transform>\n<Transform><Group>" + environmentLight("") + "</Group></Transform>\n" + kMirror);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 2u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("no specularTexture"), std::string::npos);
  EXPECT_EQ(f.parsed.diagnostics.items[1].loc.line, f.parsed.diagnostics.items[0].loc.line + 2);
  EXPECT_NE(f.parsed.diagnostics.items[1].message.find("one <EnvironmentLight> a scene"), std::string::npos);
  ASSERT_TRUE(f.list.environment);
  const scene::EnvironmentLighting& env = *f.list.environment;
  EXPECT_TRUE(f.list.textures.at(env.texture).cube);
  EXPECT_NEAR(glm::distance(env.color, glm::vec3(0.5f, 0.25f, 0.125f)), 0.0f, 1e-6f);
  // Turned a quarter about +Y, not scaled: the world's -Z is the cube's +X.
  EXPECT_NEAR(glm::distance(env.cubeFromWorld * glm::vec3(0, 0, -1), glm::vec3(1, 0, 0)), 0.0f, 1e-5f);
  ASSERT_EQ(f.list.draws.size(), 2u);
  EXPECT_TRUE(f.list.draws[0].environmentLit) << "its sibling";
  EXPECT_FALSE(f.list.draws[1].environmentLit) << "outside its group";
  EXPECT_TRUE(f.list.draws[0].lights.empty()) << "not among the lights the shaders loop over";
  EXPECT_TRUE(f.list.lights.empty());
}

TEST(EnvironmentLight, AGeneratedCubeMapTextureIsNotDrawnIntoIt) {
  Flattened f = flattenXml("<EnvironmentLight><GeneratedCubeMapTexture containerField='specularTexture'/>"
                           "</EnvironmentLight>" + kMirror);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("GeneratedCubeMapTexture"), std::string::npos);
  EXPECT_FALSE(f.list.environment);
  EXPECT_FALSE(f.list.draws.at(0).environmentLit);
}

// A mirror ball facing the viewer with no headlight: near its centre (beside the letter there)
// it reflects the cube's face behind the viewer (+Z, X_ITE's front F, red), the blue back face
// once the light turns half about +Y, and black at intensity 0.
TEST(EnvironmentLight, IsAllTheLightOfAMirrorAndTurnsWithItsRotation) {
  REQUIRE_DEVICE(device);
  auto centre = [&](const std::string& fields) {
    Flattened f = flattenXml("<NavigationInfo headlight='false'/>" + environmentLight(fields) + kMirror);
    EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
    image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong);
    return pixelAt(img, 28, 28);
  };
  const glm::ivec3 front = centre(""), back = centre("rotation='0 1 0 3.14159265'"), dark = centre("intensity='0'");
  EXPECT_NEAR(front.r, 200, 3) << front.r << " " << front.g << " " << front.b;
  EXPECT_NEAR(front.g, 70, 3);
  EXPECT_NEAR(back.b, 200, 3) << back.r << " " << back.g << " " << back.b;
  EXPECT_NEAR(back.r, 60, 3);
  EXPECT_EQ(dark, glm::ivec3(0));
}

// The probe's twin (scene/image_based_light.h) gives the rendered colour of such a pixel, on
// the mirror (its cube's texels) and on a rough dielectric (the filtered cubes and the BRDF
// table), and says what part is the environment's.
TEST(EnvironmentLight, TheProbeComputesItAsTheGpuDoes) {
  REQUIRE_DEVICE(device);
  for (const char* material : {"metallic='1' roughness='0'", "baseColor='0.8 0.3 0.2' metallic='0' roughness='0.55'"}) {
    Flattened f = flattenXml("<NavigationInfo headlight='false'/>" + environmentLight("rotation='0 1 0 0.5'") +
                             "<Shape><Appearance><PhysicalMaterial " + material +
                             "/></Appearance><Sphere radius='2'/></Shape>");
    image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong);
    int checked = 0;
    for (uint32_t y = 22; y <= 42; y += 4)
      for (uint32_t x = 22; x <= 42; x += 4) {
        probe::Result r = probe::probe(f.list, img, gpu::Shading::Phong, x, y);
        ASSERT_TRUE(r.hit);
        ASSERT_TRUE(r.mode(gpu::Shading::Phong).environment);
        const glm::ivec3 gap = glm::abs(probe::toLevels(r.mode(gpu::Shading::Phong).color) - r.rendered);
        EXPECT_LE(std::max({gap.x, gap.y, gap.z}), 2) << material << "\n" << probe::formatText(r, "test.x3d");
        ++checked;
      }
    EXPECT_EQ(checked, 36);
  }
  Flattened f = flattenXml("<NavigationInfo headlight='false'/>" + environmentLight("") + kMirror);
  image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong);
  probe::Result r = probe::probe(f.list, img, gpu::Shading::Phong, 28, 28);
  EXPECT_NE(probe::formatText(r, "test.x3d").find("EnvironmentLight (its cube filtered"), std::string::npos);
  EXPECT_NE(probe::formatJson({r}).find("\"environment\": {\"diffuse\""), std::string::npos);
}

// PhysicalMaterial's occlusion texture (R 0.25 here, strength 0.8) darkens the
// EnvironmentLight's light by 1 + 0.8 (0.25 - 1) = 0.4, and not a DirectionalLight's; the
// probe applies it too.
TEST(EnvironmentLight, TheOcclusionTextureDarkensItAndNothingElse) {
  REQUIRE_DEVICE(device);
  const auto dir = testTempDir("vkx3d_environment_light_test");
  std::filesystem::create_directories(dir);
  const std::string occlusion = (dir / "occlusion.png").string();
  ASSERT_TRUE(image::writePng(occlusion, image::Image{.width = 4, .height = 4, .rgb = std::vector<uint8_t>(48, 64)}));
  auto picture = [&](const std::string& light, bool occluded) {
    Flattened f = flattenXml(
        "<NavigationInfo headlight='false'/>" + light +
        "<Shape><Appearance><PhysicalMaterial baseColor='0.9 0.9 0.9' metallic='0' roughness='0.6' occlusionStrength='0.8'>" +
        (occluded ? "<ImageTexture containerField='occlusionTexture' url='\"" + occlusion + "\"'/>" : std::string()) +
        "</PhysicalMaterial></Appearance><Sphere radius='2'/></Shape>");
    EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
    image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong);
    probe::Result r = probe::probe(f.list, img, gpu::Shading::Phong, 30, 30);
    const glm::ivec3 gap = glm::abs(probe::toLevels(r.mode(gpu::Shading::Phong).color) - r.rendered);
    EXPECT_LE(std::max({gap.x, gap.y, gap.z}), 2) << probe::formatText(r, "test.x3d");
    return r;
  };
  const std::string environment = environmentLight(""), sun = "<DirectionalLight direction='0 0 -1'/>";
  const probe::Result open = picture(environment, false), occluded = picture(environment, true);
  ASSERT_TRUE(open.hit && occluded.hit);
  EXPECT_NEAR(occluded.mode(gpu::Shading::Phong).environment->occlusion, 1.0f + 0.8f * (64.0f / 255 - 1), 1e-3f);
  // Linear light 0.4 times: the 1/2.2 encoding makes it 0.4^(1/2.2) = 0.66 of the level.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(occluded.rendered[c], 0.66 * open.rendered[c], 4) << c;
  EXPECT_EQ(picture(sun, true).rendered, picture(sun, false).rendered);
}

}  // namespace
