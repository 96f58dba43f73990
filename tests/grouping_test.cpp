// Grouping nodes: what Collision, Anchor, StaticGroup, CAD*, Switch, LOD and Billboard draw,
// LOD and Billboard from two camera positions, OrthoViewpoint's projection.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"
#include "scene/flatten.h"
#include "scene/grouping.h"
#include "scene/raycast.h"
#include "test_support.h"
#include "x3d/parser.h"

namespace {

using testing_support::allDiagnostics;
using testing_support::Flattened;
using testing_support::flattenXml;
using testing_support::x3dDocument;

// The draws' world-space x translations, in order.
std::vector<float> drawXs(const scene::DrawList& list) {
  std::vector<float> xs;
  for (const scene::Draw& d : list.draws) xs.push_back(d.worldFromLocal[3].x);
  return xs;
}

std::string shapeAt(float x) {
  return "<Transform translation='" + std::to_string(x) + " 0 0'><Shape><Box/></Shape></Transform>";
}

scene::Camera cameraAt(glm::vec3 p) {
  scene::Camera c;
  c.worldFromView = glm::translate(glm::mat4(1.0f), p);
  return c;
}

TEST(Grouping, ChildrenOfCollisionAnchorStaticGroupAndCadAreDrawnButNotTheProxy) {
  Flattened f = flattenXml(
      "<Collision><Shape containerField='proxy'><Box/></Shape>" + shapeAt(1) + "</Collision>"
      "<Anchor url='\"x.x3d\"' description='d'>" + shapeAt(2) + "</Anchor>"
      "<StaticGroup>" + shapeAt(3) + "</StaticGroup>"
      "<CADAssembly name='a'><CADLayer name='l'><CADPart name='p' translation='4 0 0'>"
      "<CADFace name='f'><Shape containerField='shape'><Box/></Shape></CADFace>"
      "</CADPart></CADLayer></CADAssembly>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(drawXs(f.list), (std::vector<float>{1, 2, 3, 4}));
}

TEST(Grouping, SwitchDrawsItsChoiceOnly) {
  const std::string children = shapeAt(0) + shapeAt(1) + shapeAt(2);
  EXPECT_EQ(drawXs(flattenXml("<Switch whichChoice='1'>" + children + "</Switch>").list),
            (std::vector<float>{1}));
  EXPECT_TRUE(flattenXml("<Switch>" + children + "</Switch>").list.draws.empty()) << "default -1";
  EXPECT_TRUE(flattenXml("<Switch whichChoice='3'>" + children + "</Switch>").list.draws.empty());
  // VRML's field name, still in old files.
  EXPECT_EQ(drawXs(flattenXml("<Switch whichChoice='2'>" + shapeAt(0) + shapeAt(1) +
                              "<Transform containerField='choice' translation='7 0 0'><Shape><Box/></Shape></Transform></Switch>")
                       .list),
            (std::vector<float>{7}));
}

TEST(Grouping, LodPicksTheLevelByDistanceFromTwoCameras) {
  const std::string lod = "<Transform translation='0 0 -5'><LOD range='10 20' center='0 0 1'>" +
                          shapeAt(0) + shapeAt(1) + shapeAt(2) + "</LOD></Transform>";
  // The center is at z = -4 in the world.
  auto levelFor = [&](glm::vec3 eye) {
    Flattened f = flattenXml(lod, "test.x3d", {.viewer = cameraAt(eye)});
    EXPECT_TRUE(f.list.viewDependent);
    return drawXs(f.list);
  };
  EXPECT_EQ(levelFor({0, 0, 5.9f}), (std::vector<float>{0}));   // 9.9
  EXPECT_EQ(levelFor({0, 0, 6.1f}), (std::vector<float>{1}));   // 10.1: range[0] <= d
  EXPECT_EQ(levelFor({0, 0, 16.5f}), (std::vector<float>{2}));  // 20.5
  EXPECT_EQ(levelFor({30, 0, -4}), (std::vector<float>{2}));
  // Without a viewer: the bound Viewpoint, even when it comes after the LOD.
  Flattened bound = flattenXml(lod + "<Viewpoint position='0 0 10'/>");
  EXPECT_EQ(drawXs(bound.list), (std::vector<float>{1}));  // 14 from the center
  EXPECT_EQ(drawXs(flattenXml(lod).list), (std::vector<float>{1})) << "the default viewpoint";
}

TEST(Grouping, LodWithoutRangeDrawsTheFirstLevelAndClampsToTheLast) {
  EXPECT_EQ(drawXs(flattenXml("<LOD>" + shapeAt(0) + shapeAt(1) + "</LOD>",
                              "test.x3d", {.viewer = cameraAt({0, 0, 1000})}).list),
            (std::vector<float>{0}));
  EXPECT_EQ(drawXs(flattenXml("<LOD range='1 2 3'>" + shapeAt(0) + shapeAt(1) + "</LOD>",
                              "test.x3d", {.viewer = cameraAt({0, 0, 1000})}).list),
            (std::vector<float>{1}));
}

TEST(Grouping, BillboardTurnsAboutItsAxisToTheViewer) {
  x3d::Billboard b;  // axis Y
  // Viewer on +X: local Z turns to +X (a quarter turn about Y).
  glm::mat4 r = scene::billboardRotation(b, glm::mat4(1.0f), cameraAt({10, 3, 0}));
  glm::vec3 z = glm::vec3(r * glm::vec4(0, 0, 1, 0));
  EXPECT_NEAR(z.x, 1.0f, 1e-5f);
  EXPECT_NEAR(z.y, 0.0f, 1e-5f) << "the height of the viewer does not tilt it";
  glm::vec3 y = glm::vec3(r * glm::vec4(0, 1, 0, 0));
  EXPECT_NEAR(y.y, 1.0f, 1e-5f);
  // A second camera position: from -Z, half a turn.
  z = glm::vec3(scene::billboardRotation(b, glm::mat4(1.0f), cameraAt({0, 0, -5})) * glm::vec4(0, 0, 1, 0));
  EXPECT_NEAR(z.z, -1.0f, 1e-5f);
  // In a moved coordinate system, the viewer is seen from the Billboard's origin.
  glm::mat4 moved = glm::translate(glm::mat4(1.0f), {10, 0, 10});
  z = glm::vec3(scene::billboardRotation(b, moved, cameraAt({10, 0, 20})) * glm::vec4(0, 0, 1, 0));
  EXPECT_NEAR(z.z, 1.0f, 1e-5f);
}

TEST(Grouping, ScreenAlignedBillboardFollowsTheViewersUp) {
  x3d::Billboard b;
  b.axisOfRotation = glm::vec3(0.0f);
  scene::Camera c = cameraAt({0, 5, 5});
  c.worldFromView = c.worldFromView * glm::rotate(glm::mat4(1.0f), -0.7853982f, glm::vec3(1, 0, 0));
  glm::mat4 r = scene::billboardRotation(b, glm::mat4(1.0f), c);
  glm::vec3 z = glm::vec3(r * glm::vec4(0, 0, 1, 0));
  glm::vec3 y = glm::vec3(r * glm::vec4(0, 1, 0, 0));
  EXPECT_NEAR(glm::dot(z, glm::normalize(glm::vec3(0, 1, 1))), 1.0f, 1e-5f);
  glm::vec3 up = glm::mat3(c.worldFromView) * glm::vec3(0, 1, 0);
  EXPECT_NEAR(glm::dot(y, up), 1.0f, 1e-5f);
}

TEST(Grouping, BillboardInTheDrawListFollowsTheCamera) {
  const std::string xml = "<Billboard><Shape><Box/></Shape></Billboard>";
  Flattened a = flattenXml(xml, "test.x3d", {.viewer = cameraAt({10, 0, 0})});
  Flattened b = flattenXml(xml, "test.x3d", {.viewer = cameraAt({0, 0, 10})});
  ASSERT_EQ(a.list.draws.size(), 1u);
  EXPECT_TRUE(a.list.viewDependent);
  EXPECT_NEAR(a.list.draws[0].worldFromLocal[2].x, 1.0f, 1e-5f);
  EXPECT_NEAR(b.list.draws[0].worldFromLocal[2].z, 1.0f, 1e-5f);
  EXPECT_FALSE(flattenXml("<Shape><Box/></Shape>").list.viewDependent) << "static scenes stay static";
}

TEST(Grouping, ANewLodLevelMarksItsMeshIndexForUpload) {
  // The same mesh index holds another geometry after the level changes: it must be uploaded.
  auto parsed = x3d::parseString(x3dDocument("<LOD range='10'><Shape><Box/></Shape><Shape><Box size='1 1 1'/></Shape></LOD>"));
  scene::FlattenCache cache;
  x3d::Diagnostics d;
  scene::flatten(parsed.scene, {.cache = &cache, .viewer = cameraAt({0, 0, 5})}, d);
  scene::flatten(parsed.scene, {.cache = &cache, .viewer = cameraAt({0, 0, 20})}, d);
  EXPECT_EQ(cache.rebuilt, (std::vector<uint32_t>{0}));
  scene::flatten(parsed.scene, {.cache = &cache, .viewer = cameraAt({0, 0, 21})}, d);
  EXPECT_TRUE(cache.rebuilt.empty());
}

TEST(OrthoViewpoint, ProjectsItsBoxWidenedToTheViewport) {
  Flattened f = flattenXml("<OrthoViewpoint position='0 0 10' fieldOfView='-3 -2 5 4'/>");
  ASSERT_TRUE(f.list.camera.orthographic);
  glm::mat4 clipFromView = scene::clipFromView(f.list.camera, 600, 400);
  auto ndc = [&](glm::vec3 v) { return glm::vec3(clipFromView * glm::vec4(v, 1.0f)); };
  // 3:2 is wider than the box's 8:6: all its height, its width widened about x = 1 to 9.
  EXPECT_NEAR(ndc({1, 1, -5}).x, 0.0f, 1e-5f);
  EXPECT_NEAR(ndc({5.5f, 1, -5}).x, 1.0f, 1e-5f);
  EXPECT_NEAR(ndc({1, 4, -5}).y, -1.0f, 1e-5f) << "maxY at the top (Vulkan's y is down)";
  EXPECT_NEAR(ndc({1, -2, -5}).y, 1.0f, 1e-5f);
  EXPECT_NEAR(ndc({1, 1, -5}).x, ndc({1, 1, -50}).x, 1e-6f) << "no perspective";
  // A tall viewport keeps the width instead.
  clipFromView = scene::clipFromView(f.list.camera, 400, 600);
  EXPECT_NEAR(ndc({5, 1, -5}).x, 1.0f, 1e-5f);
  EXPECT_NEAR(ndc({1, 7, -5}).y, -1.0f, 1e-5f);
}

TEST(OrthoViewpoint, PixelRaysAreParallel) {
  // A small box off the axis at x = 2: a perspective ray through its pixel from the eye
  // would pass it at an angle; the orthographic one goes straight down -Z and hits its front.
  Flattened f = flattenXml("<OrthoViewpoint position='0 0 10' fieldOfView='-3 -3 3 3'/>"
                      "<Transform translation='2 0 -20'><Shape><Box size='0.2 0.2 0.2'/></Shape></Transform>");
  // x = 2 of [-3, 3] across 60 pixels: column 50.
  auto hit = scene::castRay(f.list, 60, 60, 50, 30);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->position.z, -19.9f, 1e-3f);
}

TEST(OrthoViewpoint, ABadBoxWarnsAndKeepsTheDefault) {
  Flattened f = flattenXml("<OrthoViewpoint fieldOfView='1 1 -1 -1'/>");
  EXPECT_EQ(f.list.camera.orthoBox, glm::vec4(-1, -1, 1, 1));
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find("OrthoViewpoint fieldOfView needs"), std::string::npos);
}

}  // namespace

TEST(Grouping, AViewpointGroupsViewpointsAreTheScenes) {
  Flattened f = flattenXml("<ViewpointGroup description='views' center='0 0 0' size='10 10 10'>"
                           "<Viewpoint position='1 2 3'/><ViewpointGroup><Viewpoint DEF='Inner'/></ViewpointGroup>"
                           "</ViewpointGroup>");
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.list.camera.position(), glm::vec3(1, 2, 3));
  ASSERT_EQ(f.list.viewpointNames.size(), 2u);
  EXPECT_EQ(f.list.viewpointNames[1], "Inner");
}
