// Layering on the GPU: each layer drawn over the ones before it, inside its Viewport, with its
// depth cleared, its own camera and background; the same picture single-sampled, multisampled
// and with --oit; the window's picture the same as the offscreen one.
#include <gtest/gtest.h>

#include <algorithm>

#include "image/compare.h"
#include "image/png.h"
#include "test_support.h"

using namespace testing_support;

namespace {

std::string glowing(const std::string& color, const std::string& geometry) {
  return "<Shape><Appearance><Material diffuseColor='0 0 0' emissiveColor='" + color + "'/></Appearance>" +
         geometry + "</Shape>";
}

CommandResult cli(const std::string& args) {
  return runCommand(std::string(VKX3D_BINARY) + " --validation --device llvmpipe " + args + " 2>&1");
}

const std::string kScene = VKX3D_SOURCE_DIR "/scenes/layers.x3d";

std::optional<image::Image> renderScene(const std::string& args, const std::string& name) {
  auto out = testTempDir("vkx3d_layer_render_test") / name;
  CommandResult r = cli("--offscreen -w 300 -h 200 " + args + " " + kScene + " " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return image::readPng(out.string());
}

}  // namespace

TEST(LayerRender, ALaterLayerIsDrawnOverAnEarlierOneWhateverItsDepth) {
  REQUIRE_DEVICE(device);
  // Layer 0: a Box 1 unit from the camera, filling the picture; layer 1: a small Sphere 50
  // units away. With one depth buffer the Box would hide it.
  Flattened f = flattenXml("<Viewpoint position='0 0 2'/>" + glowing("1 0 0", "<Box size='20 20 0.1'/>") +
                           "<LayerSet order='0 1'><Layer><Viewpoint position='0 0 50'/>" +
                           glowing("0 1 0", "<Sphere radius='5'/>") + "</Layer></LayerSet>");
  ASSERT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong, 1);
  EXPECT_EQ(pixelAt(img, 32, 32), glm::ivec3(0, 255, 0));
  EXPECT_EQ(pixelAt(img, 2, 2), glm::ivec3(255, 0, 0)) << "layer 1 has no Background: layer 0 shows";
}

TEST(LayerRender, ALayerFillsItsViewportOnlyAndSeesThroughItsOwnCamera) {
  REQUIRE_DEVICE(device);
  // Layer 1 in the lower left quarter (32x32 pixels), with a blue Background and a Box seen
  // from z = 4: its front face, 3 units away, spans 2 / (6 tan(pi/8)) of the quarter, pixels 3
  // to 29 across. Through layer 0's camera (10 units) it would span pixels 12 to 20.
  Flattened f = flattenXml("<Background skyColor='1 0 0'/><LayerSet order='0 1'><Layer>"
                           "<Viewport clipBoundary='0 0.5 0 0.5'/><Background skyColor='0 0 1'/>"
                           "<Viewpoint position='0 0 4'/>" + glowing("0 1 0", "<Box/>") + "</Layer></LayerSet>");
  image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong, 4);
  EXPECT_EQ(pixelAt(img, 16, 16), glm::ivec3(255, 0, 0)) << "upper left: layer 0";
  EXPECT_EQ(pixelAt(img, 48, 48), glm::ivec3(255, 0, 0)) << "lower right: layer 0";
  EXPECT_EQ(pixelAt(img, 1, 33), glm::ivec3(0, 0, 255)) << "lower left corner: layer 1's Background";
  EXPECT_EQ(pixelAt(img, 16, 48), glm::ivec3(0, 255, 0)) << "the middle of layer 1: its Box";
  EXPECT_EQ(pixelAt(img, 5, 48), glm::ivec3(0, 255, 0)) << "layer 1's own camera";
}

TEST(LayerRender, ALayerSetThatDrawsNothingClearsThePicture) {
  REQUIRE_DEVICE(device);
  Flattened f = flattenXml("<Background skyColor='1 0 0'/><LayerSet order=''/>");
  image::Image img = render(*device, f.list, 16, 16, gpu::Shading::Phong, 1);
  EXPECT_EQ(pixelAt(img, 8, 8), glm::ivec3(0, 0, 0));
}

TEST(LayerRender, MultisamplingAndOitMakeTheSamePictureOfLayers) {
  REQUIRE_DEVICE(device);
  auto four = renderScene("--msaa 4", "msaa4.png");
  auto one = renderScene("--msaa 1", "msaa1.png");
  auto oit = renderScene("--msaa 4 --oit", "oit4.png");
  auto oitOne = renderScene("--msaa 1 --oit", "oit1.png");
  ASSERT_TRUE(four && one && oit && oitOne);
  // Measured: MSAA 4 against 1, MAE 0.21 (edges only); --oit against sorted, MAE 0.00 to 0.01
  // (one translucent panel).
  EXPECT_LT(image::compare(*four, *one).meanAbsoluteError, 0.5);
  EXPECT_LT(image::compare(*four, *oit).meanAbsoluteError, 0.05);
  EXPECT_LT(image::compare(*one, *oitOne).meanAbsoluteError, 0.05);
  // And not because all four are empty: layer 1's Background is in its Viewport (0.3 * 255 is
  // 76.5, which lavapipe's clear stores as 76).
  const glm::ivec3 off = glm::abs(pixelAt(*four, 10, 185) - toLevels(glm::vec3(0.3f, 0.08f, 0.1f)));
  EXPECT_LE(std::max({off.r, off.g, off.b}), 1) << off.r << " " << off.g << " " << off.b;
}
