// Layering (X3D 35) below the GPU: which layers a LayerSet draws and in what order, what each
// binds and lights, where on the picture each lies, and what a ray through a pixel meets.
#include <gtest/gtest.h>

#include "scene/layers.h"
#include "scene/probe.h"
#include "scene/raycast.h"
#include "test_support.h"

using namespace testing_support;

namespace {

std::string box(const std::string& color) {
  return "<Shape><Appearance><Material diffuseColor='" + color + "'/></Appearance><Box/></Shape>";
}

// Layer 0: a Box and a global light; layer 1: a Viewport at the lower left, a plain
// Background, a Viewpoint at z = 6, no headlight; layer 2: nothing but a Sphere; layer 3:
// invisible. Drawn 0, 1, 3, 2; the viewer navigates layer 2.
const std::string kLayered =
    "<DirectionalLight direction='0 0 -1'/>" + box("1 0 0") +
    "<LayerSet order='0 1 3 2' activeLayer='2'>"
    "<Layer><Viewport clipBoundary='0 0.5 0 0.25'/><Background skyColor='0 0 1'/>"
    "<NavigationInfo headlight='false'/><Viewpoint position='0 0 6'/>" + box("0 1 0") + "</Layer>"
    "<Layer><Shape><Appearance><Material/></Appearance><Sphere/></Shape></Layer>"
    "<Layer visible='false'>" + box("1 0 1") + "</Layer>"
    "</LayerSet>";

}  // namespace

TEST(Layers, WithoutALayerSetTheSceneIsOneLayer) {
  Flattened f = flattenXml(box("1 0 0"));
  EXPECT_TRUE(f.list.layers.empty());
  EXPECT_TRUE(f.list.layerOrder.empty());
  EXPECT_EQ(f.list.draws.at(0).layer, 0u);
}

TEST(Layers, EachLayerIsFlattenedOnceAndDrawnInOrder) {
  Flattened f = flattenXml(kLayered);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.layers.size(), 3u) << "layer 3 is invisible: not flattened";
  EXPECT_EQ(f.list.layers[0].index, 0u);
  EXPECT_EQ(f.list.layers[1].index, 1u);
  EXPECT_EQ(f.list.layers[2].index, 2u);
  EXPECT_EQ(f.list.layerOrder, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(f.list.activeLayer, 2u);
  ASSERT_EQ(f.list.draws.size(), 3u);
  EXPECT_EQ(f.list.draws[0].layer, 0u);
  EXPECT_EQ(f.list.draws[1].layer, 1u);
  EXPECT_EQ(f.list.draws[2].layer, 2u);
}

TEST(Layers, EachLayerBindsItsOwnNodesAndTheActiveOnesAreTheLists) {
  Flattened f = flattenXml(kLayered);
  ASSERT_EQ(f.list.layers.size(), 3u);
  const scene::Layer& zero = f.list.layers[0];
  const scene::Layer& one = f.list.layers[1];
  const scene::Layer& two = f.list.layers[2];
  ASSERT_TRUE(zero.background.has_value()) << "layer 0 always clears to a Background (black)";
  EXPECT_EQ(zero.background->skyColor.at(0), glm::vec3(0.0f));
  ASSERT_TRUE(one.background.has_value());
  EXPECT_EQ(one.background->skyColor.at(0), glm::vec3(0, 0, 1));
  EXPECT_FALSE(two.background.has_value()) << "no Background: the layers below show through";
  EXPECT_EQ(one.camera.position(), glm::vec3(0, 0, 6));
  EXPECT_EQ(two.camera.position(), glm::vec3(0, 0, 10)) << "the default Viewpoint, not layer 1's";
  EXPECT_FALSE(one.headlight);
  EXPECT_TRUE(two.headlight);
  EXPECT_EQ(one.viewport, glm::vec4(0, 0.5f, 0, 0.25f));
  EXPECT_EQ(two.viewport, glm::vec4(0, 1, 0, 1));
  // The active layer (2) fills the list's own fields, which the window and the probe read.
  EXPECT_EQ(f.list.camera.position(), glm::vec3(0, 0, 10));
  EXPECT_TRUE(f.list.headlight);
  EXPECT_TRUE(f.list.viewpoints.empty()) << "layer 1's Viewpoint is not the active layer's";
}

TEST(Layers, AGlobalLightLightsItsOwnLayerOnly) {
  Flattened f = flattenXml(kLayered);
  ASSERT_EQ(f.list.draws.size(), 3u);
  EXPECT_EQ(f.list.draws[0].lights.size(), 1u);
  EXPECT_TRUE(f.list.draws[1].lights.empty());
  EXPECT_TRUE(f.list.draws[2].lights.empty());
}

TEST(Layers, TheLastLayerSetAmongTheRootNodesLaysOutTheScene) {
  Flattened f = flattenXml("<LayerSet order='1'><Layer>" + box("1 0 0") + "</Layer></LayerSet>" +
                           "<LayerSet order='1 2'><Layer>" + box("0 1 0") + "</Layer><Layer>" + box("0 0 1") +
                           "</Layer></LayerSet><Group><LayerSet order='0'/></Group>");
  EXPECT_EQ(f.list.layerOrder.size(), 2u);
  ASSERT_EQ(f.list.draws.size(), 2u) << "the first LayerSet's layer is not drawn, nor is layer 0";
  EXPECT_EQ(f.list.draws[0].material->diffuseColor, glm::vec3(0, 1, 0));
}

TEST(Layers, OrderAndActiveLayerOutOfRangeAreWarnedAtTheLayerSet) {
  Flattened f = flattenXml("\n<LayerSet order='0 5 1' activeLayer='-1'><Layer>" + box("1 0 0") + "</Layer></LayerSet>");
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 2u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].format(),
            "test.x3d:5: warning: <LayerSet> order names layer 5, but it has 1 layers (0 is the root nodes); skipped");
  EXPECT_EQ(f.parsed.diagnostics.items[1].format(),
            "test.x3d:5: warning: <LayerSet> activeLayer -1 names no layer; the viewer navigates the topmost layer drawn");
  EXPECT_EQ(f.list.layerOrder.size(), 2u);
  EXPECT_EQ(f.list.activeLayer, f.list.layerOrder.back());
}

TEST(Layers, AGradientOutsideTheActiveLayerIsWarned) {
  Flattened f = flattenXml("\n<LayerSet order='0 1'><Layer><Background skyColor='0 0 0 1 1 1' skyAngle='1'/>"
                           "</Layer></LayerSet>");
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u);
  EXPECT_NE(f.parsed.diagnostics.items[0].message.find("layer 1's Background is its first sky colour"),
            std::string::npos);
}

TEST(Layers, AViewportIsRoundedAsX_ITERoundsIt) {
  scene::PixelRect r = scene::layerPixels({0.1f, 0.55f, 0.25f, 1.0f}, 101, 40);
  EXPECT_EQ(r.x, 10u);      // floor(10.1)
  EXPECT_EQ(r.width, 45u);  // floor(55.55) - 10
  EXPECT_EQ(r.yUp, 10u);
  EXPECT_EQ(r.height, 30u);
  EXPECT_EQ(r.yDown, 0u) << "its top is the picture's";
  scene::PixelRect empty = scene::layerPixels({0.6f, 0.4f, 0.0f, 1.0f}, 100, 100);
  EXPECT_EQ(empty.width, 0u);
}

TEST(Layers, AClipBoundaryIsClampedAndPartlyDefaulted) {
  Flattened f = flattenXml("<LayerSet order='1'><Layer><Viewport clipBoundary='-1 2'/></Layer></LayerSet>");
  ASSERT_EQ(f.list.layerOrder.size(), 1u);
  EXPECT_EQ(f.list.layers[f.list.layerOrder[0]].viewport, glm::vec4(0, 1, 0, 1));
}

TEST(Layers, ARayMeetsTheTopmostLayerDrawnThere) {
  Flattened f = flattenXml(kLayered);
  // 64x64: layer 1 covers x < 32 and the bottom 16 rows (y >= 48).
  auto sphere = castRay(f.list, 64, 64, 32, 32);
  ASSERT_TRUE(sphere.has_value());
  EXPECT_EQ(f.list.draws[sphere->draw].layer, 2u) << "layer 2's Sphere, over layer 0's Box";
  auto box0 = castRay(f.list, 64, 64, 38, 38);
  ASSERT_TRUE(box0.has_value()) << "beside the Sphere (radius 1 at 10 units), the Box (half size 1 at 9)";
  EXPECT_EQ(f.list.draws[box0->draw].layer, 0u);
  // Layer 1's own camera (z = 6) in its 32x16 rectangle: its Box fills the middle of it.
  auto green = castRay(f.list, 64, 64, 16, 56);
  ASSERT_TRUE(green.has_value());
  EXPECT_EQ(f.list.draws[green->draw].layer, 1u);
  EXPECT_FALSE(castRay(f.list, 64, 64, 1, 49).has_value()) << "layer 1's Background hides layer 0 there";
}

TEST(Layers, TheProbeNamesTheLayerAndUsesItsHeadlight) {
  Flattened f = flattenXml(kLayered);
  image::Image img{.width = 64, .height = 64, .rgb = std::vector<uint8_t>(64 * 64 * 3, 0)};
  probe::Result green = probe::probe(f.list, img, gpu::Shading::Phong, 16, 56);
  ASSERT_EQ(green.layer, std::optional<uint32_t>(1u));
  EXPECT_NE(probe::formatText(green, "test.x3d").find("  layer     1 of the LayerSet\n"), std::string::npos);
  EXPECT_NE(probe::formatJson({green}).find("\"layer\": 1"), std::string::npos);
  EXPECT_EQ(green.mode(vkx3d::Shading::Phong).lights.size(), 0u) << "layer 1 has no headlight and no light";
  probe::Result sphere = probe::probe(f.list, img, gpu::Shading::Phong, 32, 32);
  ASSERT_EQ(sphere.layer, std::optional<uint32_t>(2u));
  EXPECT_EQ(sphere.mode(vkx3d::Shading::Phong).lights.size(), 1u) << "layer 2's headlight only";
}

TEST(Layers, PointingSensorsPassThroughALayerThatIsNotPickable) {
  Flattened f = flattenXml(box("1 0 0") + "<LayerSet order='0 1'><Layer isPickable='false'>" + box("0 1 0") +
                           "</Layer></LayerSet>");
  auto seen = castRay(f.list, 64, 64, 32, 32);
  ASSERT_TRUE(seen.has_value());
  EXPECT_EQ(f.list.draws[seen->draw].layer, 1u) << "the probe sees the layer drawn on top";
  auto picked = scene::castPickRay(f.list, f.list.camera, 64, 64, 32, 32);
  ASSERT_TRUE(picked.has_value());
  EXPECT_EQ(f.list.draws[picked->draw].layer, 0u) << "a pointing sensor, the layer below";
}

TEST(Layers, AnOrderOfThousandsDrawsTheFirst64WithAWarning) {
  std::string order;
  for (int i = 0; i < 5000; ++i) order += "1 ";
  Flattened f = flattenXml("\n<LayerSet order='" + order + "'><Layer>" + box("1 0 0") + "</Layer></LayerSet>");
  EXPECT_EQ(f.list.layerOrder.size(), scene::kMaxDrawnLayers);
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].format(),
            "test.x3d:5: warning: <LayerSet> order draws more than 64 layers; the rest are not drawn");
}
