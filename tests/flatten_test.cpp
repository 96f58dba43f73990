#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"
#include "scene/flatten.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

DrawList flattenXml(const std::string& body, FlattenOptions options = {}) {
  auto r = x3d::parseString("<X3D><Scene>" + body + "</Scene></X3D>");
  EXPECT_TRUE(r.ok());
  DrawList list = flatten(r.scene, options, r.diagnostics);
  for (const auto& d : r.diagnostics.items) ADD_FAILURE() << d.format();
  return list;
}

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

const char* kTri = "<Shape><TriangleSet><Coordinate point='0 0 0 1 0 0 0 1 0'/></TriangleSet></Shape>";

}  // namespace

TEST(Flatten, TransformAppliesInX3dOrder) {
  x3d::Transform t;
  t.translation = {10, 0, 0};
  t.center = {1, 0, 0};
  t.rotation = {0, 0, 1, x3d::kPi / 2};
  t.scale = {2, 1, 1};
  // P' = T * C * R * S * -C * P: (2,0,0) -> -C (1,0,0) -> S (2,0,0) -> R (0,2,0) -> C (1,2,0) -> T
  glm::vec4 p = transformMatrix(t) * glm::vec4(2, 0, 0, 1);
  expectNear(glm::vec3(p), {11, 2, 0});
}

TEST(Flatten, ScaleOrientationRotatesTheScaleAxes) {
  x3d::Transform t;
  t.scale = {2, 1, 1};
  t.scaleOrientation = {0, 0, 1, x3d::kPi / 2};  // scale along Y instead of X
  expectNear(glm::vec3(transformMatrix(t) * glm::vec4(1, 1, 0, 1)), {1, 2, 0});
}

TEST(Flatten, NestedTransformsCompose) {
  DrawList list = flattenXml(std::string("<Transform translation='1 0 0'><Transform scale='3 3 3'>") +
                             kTri + "</Transform></Transform>");
  ASSERT_EQ(list.draws.size(), 1u);
  expectNear(glm::vec3(list.draws[0].worldFromLocal * glm::vec4(1, 0, 0, 1)), {4, 0, 0});
}

TEST(Flatten, UsedGeometrySharesOneMesh) {
  DrawList list = flattenXml(
      "<Shape><Box DEF='b'/></Shape><Transform translation='3 0 0'><Shape><Box USE='b'/></Shape></Transform>");
  EXPECT_EQ(list.draws.size(), 2u);
  EXPECT_EQ(list.meshes.size(), 1u);
}

TEST(Flatten, NoMaterialMeansUnlit) {
  DrawList list = flattenXml(std::string(kTri) +
                             "<Shape><Appearance><Material/></Appearance><Box/></Shape>");
  ASSERT_EQ(list.draws.size(), 2u);
  EXPECT_FALSE(list.draws[0].material.has_value());
  EXPECT_TRUE(list.draws[1].material.has_value());
}

TEST(Flatten, HeadlightFollowsNavigationInfoAndTheOverride) {
  DrawList on = flattenXml(kTri);
  EXPECT_TRUE(on.headlight) << "headlight on by default";
  EXPECT_TRUE(on.lights.empty()) << "the headlight is per frame, not a scene light";
  LightInstance headlight = headlightFor(on.camera);
  expectNear(headlight.direction, {0, 0, -1});
  EXPECT_EQ(headlight.ambientIntensity, 0.0f);
  EXPECT_EQ(headlight.intensity, 1.0f);

  DrawList off = flattenXml(std::string("<NavigationInfo headlight='false'/>") + kTri);
  EXPECT_FALSE(off.headlight);
  DrawList forced = flattenXml(std::string("<NavigationInfo headlight='false'/>") + kTri,
                               {.headlight = true});
  EXPECT_TRUE(forced.headlight);
}

TEST(Flatten, HeadlightPointsWhereTheViewerLooks) {
  // Looking down -X from +X: the headlight travels along -X in world space.
  DrawList list = flattenXml(std::string("<Viewpoint position='10 0 0' orientation='0 1 0 1.5707963'/>") + kTri);
  expectNear(headlightFor(list.camera).direction, {-1, 0, 0});
  expectNear(list.camera.position(), {10, 0, 0});
}

TEST(Flatten, DirectionalLightLightsOnlyItsGroup) {
  DrawList list = flattenXml(std::string("<NavigationInfo headlight='false'/>") +
                             "<Group><DirectionalLight direction='0 -1 0'/>" + kTri +
                             "<Transform>" + kTri + "</Transform></Group>" + kTri);
  ASSERT_EQ(list.draws.size(), 3u);
  ASSERT_EQ(list.lights.size(), 1u);
  EXPECT_EQ(list.draws[0].lights, std::vector<uint32_t>{0}) << "sibling";
  EXPECT_EQ(list.draws[1].lights, std::vector<uint32_t>{0}) << "descendant of a sibling";
  EXPECT_TRUE(list.draws[2].lights.empty()) << "outside the group";
}

TEST(Flatten, LightAfterItsSiblingsStillLightsThem) {
  DrawList list = flattenXml(std::string("<NavigationInfo headlight='false'/><Group>") + kTri +
                             "<DirectionalLight/></Group>");
  EXPECT_EQ(list.draws.at(0).lights.size(), 1u);
}

TEST(Flatten, GlobalLightsLightEverything) {
  DrawList list = flattenXml(std::string("<NavigationInfo headlight='false'/>") + kTri +
                             "<Group><DirectionalLight global='true'/></Group>"
                             "<Group><PointLight location='0 5 0'/></Group>");
  ASSERT_EQ(list.lights.size(), 2u);
  EXPECT_EQ(list.draws.at(0).lights.size(), 2u);
}

TEST(Flatten, LightsThatAreOffAreDropped) {
  DrawList list = flattenXml(std::string("<NavigationInfo headlight='false'/><DirectionalLight on='false'/>") + kTri);
  EXPECT_TRUE(list.lights.empty());
}

TEST(Flatten, LightDirectionAndLocationAreInWorldSpace) {
  DrawList list = flattenXml(
      "<NavigationInfo headlight='false'/>"
      "<Transform rotation='0 0 1 1.5707963' translation='0 0 2' scale='2 2 2'>"
      "<DirectionalLight direction='1 0 0' global='true'/><PointLight location='1 0 0'/></Transform>");
  ASSERT_EQ(list.lights.size(), 2u);
  expectNear(list.lights[0].direction, {0, 1, 0});
  expectNear(list.lights[1].location, {0, 2, 2});
  EXPECT_NEAR(list.lights[1].lightFromWorldScale, 0.5f, 1e-6f) << "radius and attenuation in light space";
}

TEST(Flatten, FirstViewpointIsBound) {
  DrawList list = flattenXml("<Transform translation='0 1 0'><Viewpoint position='0 0 5' fieldOfView='0.5'/></Transform>"
                             "<Viewpoint position='9 9 9'/>");
  expectNear(list.camera.position(), {0, 1, 5});
  EXPECT_FLOAT_EQ(list.camera.fieldOfView, 0.5f);
}

TEST(Flatten, EveryViewpointIsListedInDocumentOrder) {
  DrawList list = flattenXml("<Transform translation='0 1 0'><Viewpoint position='0 0 5' fieldOfView='0.5'/></Transform>"
                             "<Viewpoint position='9 9 9'/>");
  ASSERT_EQ(list.viewpoints.size(), 2u);
  expectNear(list.viewpoints[0].position(), {0, 1, 5});
  expectNear(list.viewpoints[1].position(), {9, 9, 9});
  EXPECT_TRUE(flattenXml(kTri).viewpoints.empty());
}

TEST(Camera, FieldOfViewSpansTheSmallerSide) {
  EXPECT_FLOAT_EQ(verticalFieldOfView(0.8f, 600, 400), 0.8f);
  // Portrait: the horizontal angle is 0.8, the vertical one wider.
  float v = verticalFieldOfView(0.8f, 400, 600);
  EXPECT_NEAR(std::tan(v / 2), std::tan(0.4f) * 1.5f, 1e-6f);
}

TEST(Camera, ProjectionIsUprightWithReversedDepth) {
  Camera camera;  // clipFromView works in view space: the camera looks down -Z
  glm::mat4 clip = clipFromView(camera, 100, 100);
  glm::vec4 up = clip * glm::vec4(0, 1, -5, 1);
  EXPECT_LT(up.y / up.w, 0.0f) << "Vulkan's y points down: world up maps to negative y";
  glm::vec4 nearPoint = clip * glm::vec4(0, 0, -camera.zNear, 1);
  glm::vec4 farPoint = clip * glm::vec4(0, 0, -camera.zFar, 1);
  EXPECT_NEAR(nearPoint.z / nearPoint.w, 1.0f, 1e-6f);
  EXPECT_NEAR(farPoint.z / farPoint.w, 0.0f, 1e-6f);
}

TEST(Flatten, WithoutAViewpointTheDefaultOneIsUsed) {
  DrawList list = flattenXml(kTri);
  expectNear(list.camera.position(), {0, 0, 10});
  expectNear(glm::vec3(list.camera.worldFromView * glm::vec4(0, 0, -1, 0)), {0, 0, -1});
  EXPECT_NEAR(list.camera.fieldOfView, x3d::kPi / 4, 1e-6f);
}

// Texture coordinates are made only for meshes that a textured draw uses; a geometry drawn
// untextured first and textured later (DEF/USE) is built again with them, its warnings given once.
TEST(Flatten, TextureCoordinatesAreMadeOnlyForTexturedDraws) {
  const std::string geometry =
      "<IndexedFaceSet DEF='g' coordIndex='0 1 2 -1 0 0 1'><Coordinate point='0 0 0 2 0 0 0 1 0'/>"
      "</IndexedFaceSet>";
  const std::string plain = "<Shape>" + geometry + "</Shape>";
  const std::string textured =
      "<Shape><Appearance><ImageTexture url='\"missing.png\"'/></Appearance>"
      "<IndexedFaceSet USE='g'/></Shape>";
  auto degenerateWarnings = [](const x3d::Diagnostics& d) {
    int count = 0;
    for (const auto& item : d.items) count += item.message.find("degenerate") != std::string::npos;
    return count;
  };
  for (bool cached : {false, true}) {
    FlattenCache cache;
    auto r = x3d::parseString("<X3D><Scene>" + plain + "</Scene></X3D>");
    DrawList untextured = flatten(r.scene, {.cache = cached ? &cache : nullptr}, r.diagnostics);
    ASSERT_EQ(untextured.meshes.size(), 1u);
    EXPECT_TRUE(untextured.meshes[0].texCoordsOmitted);
    EXPECT_TRUE(untextured.meshes[0].texCoords.empty());
    EXPECT_EQ(degenerateWarnings(r.diagnostics), 1);

    // The untextured draw comes first: the mesh is built again for the textured one.
    FlattenCache both;
    auto s = x3d::parseString("<X3D><Scene>" + plain + textured + "</Scene></X3D>");
    DrawList list = flatten(s.scene, {.cache = cached ? &both : nullptr}, s.diagnostics);
    ASSERT_EQ(list.draws.size(), 2u);
    ASSERT_EQ(list.meshes.size(), 1u) << "one mesh for both draws";
    const Mesh& mesh = list.meshes[0];
    EXPECT_FALSE(mesh.texCoordsOmitted);
    ASSERT_EQ(mesh.texCoords.size(), mesh.vertexCount());
    // X3D 13.3.6 defaults: S along X (the longest side, 2), T along Y over the same length.
    EXPECT_EQ(mesh.vertex(1).texCoord, glm::vec2(1.0f, 0.0f));
    EXPECT_EQ(mesh.vertex(2).texCoord, glm::vec2(0.0f, 0.5f));
    EXPECT_EQ(degenerateWarnings(s.diagnostics), 1) << "the second build is quiet";
    if (cached) {
      ASSERT_EQ(both.meshes.size(), 1u);
      EXPECT_FALSE(both.meshes.begin()->second.texCoordsOmitted) << "the cache keeps the full mesh";
    }
  }
}

// X3D 23.4.4: the near plane is avatarSize[0] / 2 and the far one visibilityLimit (0: none).
TEST(Flatten, NavigationInfoSetsTheNearAndFarPlanes) {
  DrawList plain = flattenXml(kTri);
  EXPECT_FLOAT_EQ(plain.camera.zNear, 0.125f);
  EXPECT_FLOAT_EQ(plain.camera.zFar, 1e5f);
  DrawList small = flattenXml(std::string("<NavigationInfo avatarSize='0.002 1.6 0.75' visibilityLimit='0.5'/>") + kTri);
  EXPECT_FLOAT_EQ(small.camera.zNear, 0.001f);
  EXPECT_FLOAT_EQ(small.camera.zFar, 0.5f);
}
