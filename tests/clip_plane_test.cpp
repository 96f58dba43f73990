// ClipPlane (X3D 11.4.1): which draws a plane cuts and where it lies in the world (flatten),
// what the probe's rays pass through, and the pixels the GPU leaves out.
#include <gtest/gtest.h>

#include "scene/clip_planes.h"
#include "scene/probe.h"
#include "scene/raycast.h"
#include "test_support.h"

using namespace testing_support;

namespace {

const char* kBox = "<Shape><Appearance><Material/></Appearance><Box/></Shape>";

// Whether draw d keeps world point p.
bool keeps(const scene::DrawList& list, size_t d, glm::vec3 p) {
  return !scene::clippingPlane(list, list.draws.at(d), p).has_value();
}

}  // namespace

TEST(ClipPlane, ItCutsItsSiblingsAndTheirDescendantsWhereverItStands) {
  Flattened f = flattenXml(std::string("<Group>") + kBox + "<Transform>" + kBox +
                           "</Transform><ClipPlane plane='1 0 0 0'/></Group>" + kBox);
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_EQ(f.list.draws.size(), 3u);
  ASSERT_EQ(f.list.clipPlanes.size(), 1u);
  EXPECT_EQ(f.list.draws[0].clipPlanes.size(), 1u) << "a sibling before it";
  EXPECT_EQ(f.list.draws[1].clipPlanes.size(), 1u) << "a sibling's descendant";
  EXPECT_TRUE(f.list.draws[2].clipPlanes.empty()) << "outside its group";
  EXPECT_TRUE(keeps(f.list, 0, {0.5f, 0, 0}));
  EXPECT_FALSE(keeps(f.list, 0, {-0.5f, 0, 0}));
}

TEST(ClipPlane, ThePlaneIsInItsOwnCoordinates) {
  // Turned a quarter turn about z and moved 2 along x: local +x is world +y, and x >= -0.5
  // locally is y >= -0.5 in the world.
  Flattened f = flattenXml(std::string("<Transform translation='2 0 0' rotation='0 0 1 1.5707963'>"
                                       "<ClipPlane plane='1 0 0 0.5'/>") + kBox + "</Transform>");
  ASSERT_EQ(f.list.clipPlanes.size(), 1u);
  EXPECT_TRUE(keeps(f.list, 0, {2.0f, -0.4f, 0}));
  EXPECT_FALSE(keeps(f.list, 0, {2.0f, -0.6f, 0}));
  EXPECT_TRUE(keeps(f.list, 0, {-50.0f, 0.0f, 3.0f})) << "x does not matter in the world";
}

TEST(ClipPlane, DisabledPlanesDoNothingAndHopelessOnesAreWarned) {
  Flattened disabled = flattenXml(std::string("<Group><ClipPlane enabled='false'/>") + kBox + "</Group>");
  EXPECT_TRUE(disabled.list.draws.at(0).clipPlanes.empty());

  Flattened flat = flattenXml("\n" + std::string("<Group><ClipPlane plane='0 0 0 1'/>") + kBox + "</Group>");
  ASSERT_EQ(flat.parsed.diagnostics.items.size(), 1u);
  EXPECT_EQ(flat.parsed.diagnostics.items[0].format(),
            "test.x3d:5: warning: <ClipPlane> plane has no normal (a b c are 0); ignored");
  EXPECT_TRUE(flat.list.draws.at(0).clipPlanes.empty());

  std::string nested, closing;
  for (int i = 0; i < 7; ++i) nested += "<Group><ClipPlane plane='0 1 0 " + std::to_string(i + 1) + "'/>", closing += "</Group>";
  Flattened many = flattenXml(nested + kBox + closing);
  EXPECT_EQ(many.list.draws.at(0).clipPlanes.size(), scene::kMaxClipPlanes);
  ASSERT_EQ(many.parsed.diagnostics.items.size(), 1u);
  EXPECT_NE(many.parsed.diagnostics.items[0].message.find("at most 6 do (as in X_ITE)"), std::string::npos);
}

TEST(ClipPlane, ARayGoesThroughWhatIsCutAwayAndSaysSo) {
  // A Box at z = 0 cut away on its left (x < 0), in front of a wide Box at z = -4.
  Flattened f = flattenXml(std::string("<Group><ClipPlane plane='1 0 0 0'/>") + kBox +
                           "</Group><Transform translation='0 0 -4' scale='6 6 1'>" + kBox + "</Transform>");
  // The default view (10 units away, pi/4) on 64x64: pixel 20 is x = -1.8 or so at z = 1.
  auto left = scene::castRay(f.list, 64, 64, 26, 32);
  ASSERT_TRUE(left.has_value());
  EXPECT_EQ(left->draw, 1u) << "the Box behind";
  ASSERT_TRUE(left->clippedNearer.has_value());
  EXPECT_EQ(left->clippedNearer->draw, 0u);
  EXPECT_EQ(left->clippedNearer->plane, 0u);
  auto right = scene::castRay(f.list, 64, 64, 38, 32);
  ASSERT_TRUE(right.has_value());
  EXPECT_EQ(right->draw, 0u);
  EXPECT_FALSE(right->clippedNearer.has_value());
}

TEST(ClipPlane, TheGpuLeavesOutWhatIsCutAwayAndTheProbeExplainsIt) {
  REQUIRE_DEVICE(device);
  Flattened f = flattenXml("<NavigationInfo headlight='false'/>"
                           "<Group><ClipPlane plane='1 0 0 0'/><Shape><Appearance><Material emissiveColor='1 0 0'/>"
                           "</Appearance><Box/></Shape><Shape><Appearance><Material emissiveColor='1 1 1'/></Appearance>"
                           "<IndexedLineSet coordIndex='0 1'><Coordinate point='-3 1.5 0 3 1.5 0'/></IndexedLineSet></Shape>"
                           "</Group>");
  image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong, 1);
  EXPECT_EQ(pixelAt(img, 26, 32), glm::ivec3(0, 0, 0)) << "the Box's cut-away left half";
  EXPECT_EQ(pixelAt(img, 38, 32), glm::ivec3(255, 0, 0));
  // The line at y = 1.5 (row 32 - 1.5 * 64 / 8.28 = 20): kept on the right only.
  int leftLine = 0, rightLine = 0;
  for (uint32_t y = 17; y < 24; ++y) leftLine += pixelAt(img, 12, y).g > 100, rightLine += pixelAt(img, 52, y).g > 100;
  EXPECT_EQ(leftLine, 0);
  EXPECT_GE(rightLine, 1);

  probe::Result r = probe::probe(f.list, img, gpu::Shading::Phong, 26, 32);
  EXPECT_FALSE(r.hit.has_value()) << "nothing behind the cut: the background";
  probe::Result back = probe::probe(f.list, img, gpu::Shading::Phong, 38, 32);
  ASSERT_TRUE(back.hit.has_value());
  EXPECT_FALSE(back.clipped.has_value());
}

TEST(ClipPlane, TheProbeNamesTheCutSurfaceAndThePlane) {
  Flattened f = flattenXml("\n<Group><ClipPlane plane='1 0 0 0'/>" + std::string(kBox) +
                           "</Group><Transform translation='0 0 -4' scale='6 6 1'>" + kBox + "</Transform>");
  image::Image img{.width = 64, .height = 64, .rgb = std::vector<uint8_t>(64 * 64 * 3, 0)};
  probe::Result r = probe::probe(f.list, img, gpu::Shading::Phong, 26, 32);
  ASSERT_TRUE(r.clipped.has_value());
  const std::string text = probe::formatText(r, "test.x3d");
  EXPECT_NE(text.find("clipped   in front of it, a Shape (Box) at test.x3d:5 is cut away here by the "
                      "ClipPlane at test.x3d:5"),
            std::string::npos)
      << text;
  const std::string json = probe::formatJson({r});
  EXPECT_NE(json.find("\"clipped\": {\"def\": \"\", \"node\": \"Box\""), std::string::npos) << json;
}
