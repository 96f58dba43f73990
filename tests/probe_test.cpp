// The pixel probe (src/probe.h) against the GPU: on bundled scenes, the colour the probe's
// equation gives agrees with the rendered pixel within 2 levels, in every shading mode, at
// every probed pixel where the mode allows a pixel-exact answer (see probeable()).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "image/sheet.h"
#include "scene/probe.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace testing_support;

namespace {

constexpr int kTolerance = 2;
constexpr uint32_t kWidth = 300, kHeight = 200, kStep = 5;

scene::DrawList drawListOfFile(const std::string& name) {
  auto parsed = x3d::parseFile(sceneFile(name));
  EXPECT_TRUE(parsed.ok()) << name;
  return scene::flatten(parsed.scene, {}, parsed.diagnostics);
}

// A pixel can be checked exactly when its 3x3 neighbourhood shows the same triangle (so no
// edge, where the rasterizer's and the ray's tie-breaks differ), or, for Phong and Gouraud,
// the same draw (their colours are continuous across its triangles). Textured, transparent
// and unlit surfaces are left out unless `textures` is set (the probe samples level 0, the GPU
// its mipmaps: equal only where the texture is not minified), and transparent ones always:
// blending mixes in what lies behind.
bool probeable(const scene::DrawList& list, const probe::Result& r, gpu::Shading shading,
               bool textures) {
  if (!r.hit || list.draws[r.hit->draw].transparent) return false;
  if (!textures && (r.textured || !r.stageTexels.empty() || !r.lit)) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      auto n = scene::castRay(list, kWidth, kHeight, r.x + dx, r.y + dy);
      if (!n || n->draw != r.hit->draw) return false;
      if (shading == gpu::Shading::Flat && n->primitive != r.hit->primitive) return false;
    }
  return true;
}

struct Params {
  const char* scene;
  gpu::Shading shading;
  bool textures = false;  // also probe textured and unlit surfaces
};

class ProbeAgrees : public ::testing::TestWithParam<Params> {};

TEST_P(ProbeAgrees, WithTheRenderedPixel) {
  REQUIRE_DEVICE(device);
  const Params& p = GetParam();
  REQUIRE_SCENE(p.scene);
  scene::DrawList list = drawListOfFile(p.scene);
  // One sample: the pixel is the colour at its centre, which is where the probe's ray goes.
  image::Image img = render(*device, list, kWidth, kHeight, p.shading, 1);
  int checked = 0, worst = 0;
  for (uint32_t y = 1; y + 1 < kHeight; y += kStep)
    for (uint32_t x = 1; x + 1 < kWidth; x += kStep) {
      probe::Result r = probe::probe(list, img, p.shading, x, y);
      if (!probeable(list, r, p.shading, p.textures)) continue;
      ++checked;
      glm::ivec3 expected = probe::toLevels(r.mode(p.shading).color);
      glm::ivec3 gap = glm::abs(expected - r.rendered);
      int largest = std::max({gap.x, gap.y, gap.z});
      worst = std::max(worst, largest);
      EXPECT_LE(largest, kTolerance) << probe::formatText(r, p.scene);
    }
  // Enough of the picture to mean something: every one of these scenes covers a good part.
  EXPECT_GE(checked, 100) << "too few probeable pixels in " << p.scene;
  std::cout << p.scene << ": " << checked << " pixels probed, worst " << worst << " levels\n";
}

std::string paramName(const ::testing::TestParamInfo<Params>& info) {
  std::string name = info.param.scene;
  name = name.substr(0, name.find('.'));
  return name + (info.param.shading == gpu::Shading::Flat      ? "_flat"
                 : info.param.shading == gpu::Shading::Gouraud ? "_gouraud"
                                                               : "_phong");
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ProbeAgrees,
    ::testing::Values(Params{"mineiro.x3d", gpu::Shading::Phong}, Params{"mineiro.x3d", gpu::Shading::Gouraud},
                      Params{"mineiro.x3d", gpu::Shading::Flat},
                      Params{"point_spot.x3d", gpu::Shading::Phong},
                      Params{"point_spot.x3d", gpu::Shading::Gouraud},
                      Params{"point_spot.x3d", gpu::Shading::Flat},
                      Params{"scoped_lights.x3d", gpu::Shading::Phong},
                      Params{"scoped_lights.x3d", gpu::Shading::Gouraud},
                      Params{"scoped_lights.x3d", gpu::Shading::Flat},
                      Params{"two_sided.x3d", gpu::Shading::Phong},
                      Params{"crease_angle.x3d", gpu::Shading::Phong},
                      Params{"crease_angle.x3d", gpu::Shading::Gouraud},
                      Params{"physical_material.x3d", gpu::Shading::Phong},
                      Params{"physical_material.x3d", gpu::Shading::Gouraud},
                      Params{"unlit_material.x3d", gpu::Shading::Phong},
                      Params{"shadows.x3d", gpu::Shading::Phong},
                      Params{"shadows.x3d", gpu::Shading::Gouraud},
                      Params{"shadows.x3d", gpu::Shading::Flat},
                      Params{"shadows_point.x3d", gpu::Shading::Phong},
                      Params{"shadows_point.x3d", gpu::Shading::Flat},
                      // Flat: too few pixels whose 3x3 shows one of the spheres' triangles.
                      Params{"environment_light.x3d", gpu::Shading::Phong},
                      // Magnified PixelTextures: nearest, bilinear, clamped, mirrored, repeated.
                      Params{"pixel_texture.x3d", gpu::Shading::Phong, true},
                      // Rays through what ClipPlanes cut away, to the surfaces behind.
                      Params{"clip_plane.x3d", gpu::Shading::Phong},
                      // Each layer through its own camera and headlight, in its Viewport.
                      Params{"layers.x3d", gpu::Shading::Phong},
                      Params{"layers.x3d", gpu::Shading::Gouraud}),
    paramName);

// Where a texture is magnified the GPU reads level 0 bilinearly, as the probe does: a quad that
// shows 16 texels of each 64x64 texture over some 60 pixels, lit, one texture replacing the
// colour and one (grey) modulating it, unlit and lit.
TEST(Probe, SamplesMagnifiedTexturesLikeTheGpu) {
  REQUIRE_DEVICE(device);
  const std::string dir = VKX3D_SOURCE_DIR "/scenes/textures/";
  auto quad = [&](const std::string& x, const std::string& file, bool lit) {
    return "<Transform translation='" + x + " 0 0'><Shape><Appearance>" +
           (lit ? "<Material diffuseColor='0.9 0.6 0.3' specularColor='0.3 0.3 0.3'/>" : "") +
           "<ImageTexture url='\"" + dir + file + "\"'/></Appearance>"
           "<IndexedFaceSet coordIndex='0 1 2 3' texCoordIndex='0 1 2 3'>"
           "<Coordinate point='-1 -1.5 0 1 -1.5 0 1 1.5 0 -1 1.5 0'/>"
           "<TextureCoordinate point='0.1 0.2 0.35 0.2 0.35 0.55 0.1 0.55'/></IndexedFaceSet>"
           "</Shape></Transform>";
  };
  scene::DrawList list = drawListOf(
      "<X3D><Scene><NavigationInfo headlight='false'/>"
      "<PointLight location='0 1 4' color='1 0.9 0.8'/>" +
      quad("-3.3", "checker.png", true) + quad("-1.1", "grey.png", true) +
      quad("1.1", "stripes.jpg", false) + quad("3.3", "grey.png", false) + "</Scene></X3D>");
  for (gpu::Shading shading : {gpu::Shading::Phong, gpu::Shading::Gouraud, gpu::Shading::Flat}) {
    image::Image img = render(*device, list, kWidth, kHeight, shading, 1);
    int checked = 0;
    for (uint32_t y = 1; y + 1 < kHeight; y += 3)
      for (uint32_t x = 1; x + 1 < kWidth; x += 3) {
        probe::Result r = probe::probe(list, img, shading, x, y);
        if (!probeable(list, r, shading, true)) continue;
        ++checked;
        glm::ivec3 gap = glm::abs(probe::toLevels(r.mode(shading).color) - r.rendered);
        EXPECT_LE(std::max({gap.x, gap.y, gap.z}), kTolerance) << probe::formatText(r, "inline.x3d");
      }
    EXPECT_GE(checked, 400);
  }
}

// A TextureCoordinateGenerator's coordinates on the CPU (scene/texture_generation.cpp) are
// the GPU's: every mode, on a bumpy lit ElevationGrid turned off the axes (so local, world and
// camera space differ) whose generated coordinates span a fraction of the texture, magnified.
TEST(Probe, GeneratedTextureCoordinatesAreTheGpus) {
  REQUIRE_DEVICE(device);
  const std::string dir = VKX3D_SOURCE_DIR "/scenes/textures/";
  for (const char* mode : {"SPHERE", "SPHERE-LOCAL", "CAMERASPACENORMAL", "CAMERASPACEPOSITION",
                           "CAMERASPACEREFLECTIONVECTOR", "COORD", "COORD-EYE", "WORLDSPACENORMAL",
                           "WORLDSPACEREFLECTIONVECTOR"}) {
    // Scaled so that even the normal modes (st within -1..1) show a few texels over the grid.
    const std::string scale = std::string(mode).find("POSITION") != std::string::npos ||
                                      std::string(mode).find("COORD") != std::string::npos
                                  ? "0.05 0.05"
                                  : "0.2 0.2";
    scene::DrawList list = drawListOf(
        "<X3D><Scene><Viewpoint position='0 0 3'/><NavigationInfo headlight='false'/>"
        "<DirectionalLight direction='-0.2 -0.3 -1'/>"
        "<Transform rotation='0.3 1 0.2 0.5'><Transform rotation='1 0 0 1.5708' translation='-1 1 0'>"
        "<Shape><Appearance><Material diffuseColor='1 1 1'/><ImageTexture url='\"" + dir +
        "checker.png\"'/><TextureTransform scale='" + scale + "'/></Appearance>"
        "<ElevationGrid xDimension='5' zDimension='5' xSpacing='0.5' zSpacing='0.5' creaseAngle='3'"
        " height='0 0.1 0.2 0.1 0 0.1 0.3 0.4 0.3 0.1 0.2 0.4 0.5 0.4 0.2 0.1 0.3 0.4 0.3 0.1 0 0.1 0.2 0.1 0'>"
        "<TextureCoordinateGenerator mode='" + std::string(mode) + "'/></ElevationGrid></Shape>"
        "</Transform></Transform></Scene></X3D>");
    ASSERT_EQ(list.draws.size(), 1u);
    ASSERT_NE(list.draws[0].texGen, scene::TextureGeneration::None) << mode;
    for (gpu::Shading shading : {gpu::Shading::Phong, gpu::Shading::Flat}) {
      image::Image img = render(*device, list, kWidth, kHeight, shading, 1);
      int checked = 0, worst = 0;
      for (uint32_t y = 1; y + 1 < kHeight; y += kStep)
        for (uint32_t x = 1; x + 1 < kWidth; x += kStep) {
          probe::Result r = probe::probe(list, img, shading, x, y);
          if (!probeable(list, r, shading, true)) continue;
          ++checked;
          glm::ivec3 gap = glm::abs(probe::toLevels(r.mode(shading).color) - r.rendered);
          worst = std::max({worst, gap.x, gap.y, gap.z});
          EXPECT_LE(std::max({gap.x, gap.y, gap.z}), kTolerance) << mode << "\n" << probe::formatText(r, "s.x3d");
        }
      EXPECT_GE(checked, 200) << mode;
      std::cout << mode << (shading == gpu::Shading::Flat ? " flat" : " phong") << ": " << checked
                << " pixels probed, worst " << worst << " levels\n";
    }
  }
}

// A ComposedCubeMapTexture read along generated directions: the probe's face, s and t are the
// GPU's (a box that shows the faces from outside, and a bumpy mirror), magnified.
TEST(Probe, CubeMapTexelsAreTheGpus) {
  REQUIRE_DEVICE(device);
  const std::string dir = VKX3D_SOURCE_DIR "/scenes/textures/sky_";
  std::string cube = "<ComposedCubeMapTexture>";
  // The top face is sky_bottom.png: sky_top.png is translucent, and blended draws are not probed.
  for (const char* face : {"front", "back", "left", "right", "top", "bottom"})
    cube += std::string("<ImageTexture containerField='") + face + "Texture' url='\"" + dir +
            (std::string(face) == "top" ? "bottom" : face) + ".png\"'/>";
  cube += "</ComposedCubeMapTexture>";
  for (const char* mode : {"COORD", "CAMERASPACEREFLECTIONVECTOR"}) {
    scene::DrawList list = drawListOf(
        "<X3D><Scene><Viewpoint position='0 0 1.1' fieldOfView='0.6'/>"
        "<Transform rotation='0.4 1 0.1 0.7'><Transform rotation='1 0 0 1.5708' translation='-1 0.3 -1'>"
        "<Shape><Appearance>" + cube + "</Appearance>"
        "<ElevationGrid xDimension='5' zDimension='5' xSpacing='0.5' zSpacing='0.5' creaseAngle='3'"
        " height='0 0.1 0.2 0.1 0 0.1 0.3 0.4 0.3 0.1 0.2 0.4 0.5 0.4 0.2 0.1 0.3 0.4 0.3 0.1 0 0.1 0.2 0.1 0'>"
        "<TextureCoordinateGenerator mode='" + std::string(mode) + "'/></ElevationGrid></Shape>"
        "</Transform></Transform></Scene></X3D>");
    ASSERT_EQ(list.textures.size(), 1u);
    ASSERT_TRUE(list.textures[0].cube);
    image::Image img = render(*device, list, kWidth, kHeight, gpu::Shading::Phong, 1);
    int checked = 0, worst = 0, agree = 0;
    for (uint32_t y = 1; y + 1 < kHeight; y += kStep)
      for (uint32_t x = 1; x + 1 < kWidth; x += kStep) {
        probe::Result r = probe::probe(list, img, gpu::Shading::Phong, x, y);
        if (!probeable(list, r, gpu::Shading::Phong, true)) continue;
        ++checked;
        glm::ivec3 gap = glm::abs(probe::toLevels(r.mode(gpu::Shading::Phong).color) - r.rendered);
        worst = std::max({worst, gap.x, gap.y, gap.z});
        agree += std::max({gap.x, gap.y, gap.z}) <= kTolerance;
      }
    EXPECT_GE(checked, 1000) << mode;
    // A wrong face, orientation or s t would miss most pixels. The few that miss lie on texel
    // edges (a grid line, a letter's outline), where the GPU's cube map LOD is not level 0,
    // which is what the probe samples: measured 99.6% (COORD) and 98.1% within the tolerance.
    EXPECT_GE(agree, checked * 98 / 100) << mode << ": " << agree << " of " << checked;
    std::cout << mode << ": " << checked << " pixels probed, " << agree << " within " << kTolerance
              << " levels, worst " << worst << "\n";
  }
}

TEST(Probe, SaysWhatItHitsAndWhenItHitsNothing) {
  scene::DrawList list = drawListOf(R"(<X3D><Scene><NavigationInfo headlight='false'/>
    <PointLight location='0 0 3' attenuation='1 0.5 0'/>
    <Shape DEF='Square'><Appearance><Material diffuseColor='0.8 0.4 0.2' emissiveColor='0.1 0 0'/>
      </Appearance><IndexedFaceSet coordIndex='0 1 2 3'>
      <Coordinate point='-2 -2 0 2 -2 0 2 2 0 -2 2 0'/></IndexedFaceSet></Shape></Scene></X3D>)");
  image::Image blank{kWidth, kHeight, std::vector<uint8_t>(kWidth * kHeight * 3, 0)};
  probe::Result center = probe::probe(list, blank, gpu::Shading::Phong, kWidth / 2, kHeight / 2);
  ASSERT_TRUE(center.hit);
  EXPECT_EQ(center.origin.def, "Square");
  EXPECT_EQ(center.origin.nodeType, "IndexedFaceSet");
  EXPECT_EQ(center.origin.loc.line, 3);
  const probe::ModeResult& phong = center.mode(gpu::Shading::Phong);
  ASSERT_EQ(phong.lights.size(), 1u);
  // d = 3 straight above: atten = 1 / (1 + 0.5 * 3), N.L = 1.
  EXPECT_NEAR(phong.lights[0].attenuation, 1 / 2.5f, 1e-3f);
  EXPECT_NEAR(phong.lights[0].diffuse.r, 0.8f / 2.5f, 2e-3f);
  EXPECT_NEAR(phong.color.r, 0.1f + 0.8f / 2.5f, 3e-3f);
  std::string text = probe::formatText(center, "inline.x3d");
  EXPECT_NE(text.find("Shape DEF 'Square' (IndexedFaceSet) at inline.x3d:3"), std::string::npos) << text;
  EXPECT_NE(text.find("#0 PointLight"), std::string::npos) << text;
  EXPECT_NE(probe::formatJson({center}).find("\"def\": \"Square\""), std::string::npos);

  probe::Result corner = probe::probe(list, blank, gpu::Shading::Phong, 0, 0);
  EXPECT_FALSE(corner.hit);
  EXPECT_NE(probe::formatText(corner, "inline.x3d").find("hits nothing"), std::string::npos);
  EXPECT_NE(probe::formatJson({corner}).find("\"hit\": false"), std::string::npos);
}

// JSON has no NaN or Infinity: such a value is null, and "not_finite" says which and what it
// was. nlohmann::json::parse is strict, so a bare NaN token would throw here.
// A shadowed pixel: which light, blocked by what, and how much it takes (scenes/shadows.x3d:
// the floor behind the crate, in the DirectionalLight's half-dark shadow and the SpotLight's
// full one, cast by the ball).
TEST(Probe, ExplainsAShadowedPixel) {
  REQUIRE_SCENE("shadows.x3d");
  scene::DrawList list = drawListOfFile("shadows.x3d");
  image::Image blank{kWidth, kHeight, std::vector<uint8_t>(kWidth * kHeight * 3, 0)};
  probe::Result r = probe::probe(list, blank, gpu::Shading::Phong, 130, 80);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.origin.def, "Floor");
  const probe::ModeResult& phong = r.mode(gpu::Shading::Phong);
  ASSERT_EQ(phong.lights.size(), 2u);
  const probe::LightTerm& sun = phong.lights[0];
  const probe::LightTerm& spot = phong.lights[1];
  ASSERT_TRUE(sun.castsShadows && sun.blocker && spot.blocker);
  EXPECT_EQ(sun.blocker->def, "Crate");
  EXPECT_EQ(spot.blocker->def, "Ball");
  EXPECT_TRUE(sun.shadowed && spot.shadowed);
  EXPECT_EQ(sun.coverage, 1.0f);
  // shadowIntensity 0.5 leaves half the DirectionalLight's diffuse term; 1 leaves none of the
  // SpotLight's. 0.7 * OD * N.L unshadowed.
  EXPECT_NEAR(sun.diffuse.r, 0.5f * 0.7f * 0.8f * sun.NdotL, 1e-4f);
  EXPECT_EQ(spot.diffuse, glm::vec3(0.0f));
  std::string text = probe::formatText(r, "shadows.x3d");
  EXPECT_NE(text.find("shadow: blocked by Shape DEF 'Crate' (Box) at"), std::string::npos) << text;
  EXPECT_NE(text.find("9 of the 9 map texels around it shadow it: shadowIntensity 0.5 takes 50%"),
            std::string::npos) << text;
  std::string json = probe::formatJson({r});
  EXPECT_NE(json.find("\"blocked_by\": {\"def\": \"Crate\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"shadowed\": true, \"coverage\": 1}"), std::string::npos) << json;
  // In the open, each light with shadows says that nothing blocks it.
  probe::Result open = probe::probe(list, blank, gpu::Shading::Phong, 60, 120);
  ASSERT_TRUE(open.hit);
  EXPECT_NE(probe::formatText(open, "shadows.x3d").find("shadow: none (shadows TRUE; nothing lies between"),
            std::string::npos) << probe::formatText(open, "shadows.x3d");
}

TEST(Probe, JsonStaysJsonWhenAValueIsNotFinite) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  probe::Result r;
  r.hit = scene::Hit{.draw = 0, .position = {nan, 0, 0}};
  r.material = scene::MaterialParams{};
  r.modes = {probe::ModeResult{.mode = gpu::Shading::Phong,
                               .normals = {{0, 0, 1}},
                               .lights = {probe::LightTerm{.NdotL = 1, .NdotH = nan, .attenuation = inf}}}};
  const std::string text = probe::formatJson({r});
  nlohmann::json json;
  ASSERT_NO_THROW(json = nlohmann::json::parse(text)) << text;
  ASSERT_TRUE(json.is_array());
  const nlohmann::json& first = json.at(0);
  EXPECT_TRUE(first.at("position").at(0).is_null());
  EXPECT_EQ(first.at("position").at(1), 0.0);
  const nlohmann::json& light = first.at("modes").at("phong").at("lights").at(0);
  EXPECT_TRUE(light.at("n_dot_h").is_null());
  EXPECT_TRUE(light.at("attenuation").is_null());
  EXPECT_EQ(light.at("n_dot_l"), 1.0);
  const nlohmann::json& notFinite = first.at("not_finite");
  ASSERT_EQ(notFinite.size(), 3u) << text;
  EXPECT_EQ(notFinite.at(0).at("field"), "position[0]");
  EXPECT_EQ(notFinite.at(0).at("value"), "NaN");
  EXPECT_EQ(notFinite.at(1).at("field"), "modes.phong.lights[0].n_dot_h");
  EXPECT_EQ(notFinite.at(2).at("field"), "modes.phong.lights[0].attenuation");
  EXPECT_EQ(notFinite.at(2).at("value"), "Infinity");

  // A finite result names nothing, and parses the same way.
  r.hit->position.x = 0.5f;
  r.modes[0].lights[0].NdotH = 0.25f, r.modes[0].lights[0].attenuation = 1;
  nlohmann::json clean = nlohmann::json::parse(probe::formatJson({r}));
  EXPECT_TRUE(clean.at(0).at("not_finite").empty());
  EXPECT_EQ(clean.at(0).at("modes").at("phong").at("lights").at(0).at("n_dot_h"), 0.25);
}

TEST(Sheet, PutsThePanelsSideBySideWithLabels) {
  image::Image red{90, 60, std::vector<uint8_t>(90 * 60 * 3)}, blue = red;
  for (size_t i = 0; i < red.rgb.size(); i += 3) red.rgb[i] = 200, blue.rgb[i + 2] = 200;
  image::Image sheet = image::sideBySide({red, blue}, {"flat", "Phong"});
  ASSERT_EQ(sheet.width, 180u);
  ASSERT_EQ(sheet.height, 60u);
  EXPECT_EQ(sheet.pixel(50, 50)[0], 200);  // red panel, below the label
  EXPECT_EQ(sheet.pixel(140, 50)[2], 200);
  // The label: some pure white font pixels in the top-left corner of each panel.
  auto whiteIn = [&](uint32_t x0) {
    int white = 0;
    for (uint32_t y = 0; y < 14; ++y)
      for (uint32_t x = x0; x < x0 + 40; ++x)
        white += sheet.pixel(x, y)[0] == 255 && sheet.pixel(x, y)[1] == 255;
    return white;
  };
  EXPECT_GT(whiteIn(0), 20);
  EXPECT_GT(whiteIn(90), 20);
}

}  // namespace
