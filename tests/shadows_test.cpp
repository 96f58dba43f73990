// Shadows on the CPU (scene/shadows.h): where each light's shadow map looks, which Shapes are
// in it, and what the probe's ray cast says blocks a light. The GPU's shadows are held to
// X_ITE's by the conformance test (scenes/shadows.x3d) and to the probe by probe_test.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/shadows.h"
#include "test_support.h"

using namespace testing_support;

namespace {

glm::vec3 clipOf(const glm::mat4& clip, glm::vec3 p) {
  glm::vec4 c = clip * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

const char* kSun = "<DirectionalLight direction='0 -1 0' shadows='true'/>";

std::string box(glm::vec3 at, glm::vec3 size, const std::string& shapeAttributes = "") {
  char text[256];
  std::snprintf(text, sizeof text,
                "<Transform translation='%g %g %g'><Shape %s><Appearance><Material/></Appearance>"
                "<Box size='%g %g %g'/></Shape></Transform>",
                at.x, at.y, at.z, shapeAttributes.c_str(), size.x, size.y, size.z);
  return text;
}

TEST(Shadows, ADirectionalLightsMapFramesTheCastersItReachesAndNoOthers) {
  // Two casters in the light's group; a far box there with castShadow FALSE, and one outside
  // the group (a DirectionalLight lights only its own group), would each widen the map.
  Flattened f = flattenXml("<Group>" + std::string(kSun) + box({-2, 0, 0}, {1, 1, 1}) +
                           box({3, 1, -1}, {2, 2, 2}) + box({40, 0, 0}, {1, 1, 1}, "castShadow='false'") +
                           "</Group>" + box({-40, 0, 0}, {1, 1, 1}));
  // The same far box casting: the map widens to it.
  Flattened wide = flattenXml(std::string(kSun) + box({-2, 0, 0}, {1, 1, 1}) + box({40, 0, 0}, {1, 1, 1}));
  ASSERT_TRUE(f.parsed.ok()) << allDiagnostics(f.parsed.diagnostics);
  std::optional<glm::mat4> clip = scene::shadowClipFromWorld(f.list, 0);
  ASSERT_TRUE(clip);
  // Looking down -Y: the casters span x -2.5..4 and z -2..0 and, in depth, y -0.5..2 (top
  // nearest the light). Every corner is inside, and the extreme ones are on the box's faces.
  for (glm::vec3 p : {glm::vec3(-2.5f, -0.5f, -0.5f), glm::vec3(4, 2, 0), glm::vec3(2, 0, -2)}) {
    glm::vec3 c = clipOf(*clip, p);
    EXPECT_LE(glm::length(glm::max(glm::abs(c) - 1.0f, 0.0f)), 1e-4f) << c.x << " " << c.y << " " << c.z;
  }
  EXPECT_NEAR(std::abs(clipOf(*clip, {-2.5f, 0, 0}).x), 1.0f, 1e-4f);
  EXPECT_NEAR(std::abs(clipOf(*clip, {4, 0, 0}).x), 1.0f, 1e-4f);
  EXPECT_NEAR(clipOf(*clip, {0, 2, -1}).z, -1.0f, 1e-4f);   // the top: nearest the light
  EXPECT_NEAR(clipOf(*clip, {0, -0.5f, -1}).z, 1.0f, 1e-4f);  // the bottom: farthest
  std::optional<glm::mat4> wideClip = scene::shadowClipFromWorld(wide.list, 0);
  ASSERT_TRUE(wideClip);
  EXPECT_NEAR(std::abs(clipOf(*wideClip, {40.5f, 0, 0}).x), 1.0f, 1e-4f);
}

TEST(Shadows, ASpotLightsMapIsItsConeSeenFromItsLocation) {
  Flattened f = flattenXml("<SpotLight location='0 5 0' direction='0 -1 0' cutOffAngle='0.6' shadows='true'/>" +
                           box({0, 0, 0}, {2, 1, 2}));
  std::optional<glm::mat4> clip = scene::shadowClipFromWorld(f.list, 0);
  ASSERT_TRUE(clip);
  // X_ITE's perspective: near 0.125, far 10000, 2 * cutOffAngle wide.
  const float n = 0.125f, far = 10000.0f, d = 4.5f;  // the box's top, 4.5 below the light
  glm::vec3 top = clipOf(*clip, {0, 0.5f, 0});
  EXPECT_NEAR(top.x, 0.0f, 1e-5f);
  EXPECT_NEAR(top.y, 0.0f, 1e-5f);
  EXPECT_NEAR(top.z, (far + n) / (far - n) - 2 * far * n / ((far - n) * d), 1e-5f);
  // A point at the cone's edge is at the edge of the map.
  glm::vec3 edge = clipOf(*clip, {d * std::tan(0.6f), 0.5f, 0});
  EXPECT_NEAR(std::abs(edge.x) + std::abs(edge.y), 1.0f, 1e-4f);
}

TEST(Shadows, NoMapWithoutShadowsOrCasters) {
  Flattened off = flattenXml("<DirectionalLight direction='0 -1 0'/>" + box({0, 0, 0}, {1, 1, 1}));
  Flattened none = flattenXml("<DirectionalLight direction='0 -1 0' shadows='true' shadowIntensity='0'/>" +
                              box({0, 0, 0}, {1, 1, 1}));
  Flattened behind = flattenXml("<SpotLight location='0 -5 0' direction='0 -1 0' shadows='true'/>" +
                                box({0, 0, 0}, {1, 1, 1}));
  Flattened empty = flattenXml(kSun);
  for (const Flattened* f : {&off, &none, &behind, &empty}) {
    ASSERT_FALSE(f->list.lights.empty());
    EXPECT_FALSE(scene::shadowClipFromWorld(f->list, 0));
  }
  EXPECT_EQ(off.list.lights[0].shadowIntensity, 0.0f);
}

TEST(Shadows, FieldsAreClampedAsXiteClampsThem) {
  Flattened f = flattenXml("<DirectionalLight shadows='true' shadowIntensity='3' shadowBias='-1'/>"
                           "<SpotLight shadows='true' shadowIntensity='0.25' shadowBias='0.02'/>");
  ASSERT_EQ(f.list.lights.size(), 2u);
  EXPECT_EQ(f.list.lights[0].shadowIntensity, 1.0f);
  EXPECT_EQ(f.list.lights[0].shadowBias, 0.0f);
  EXPECT_EQ(f.list.lights[1].shadowIntensity, 0.25f);
  EXPECT_FLOAT_EQ(f.list.lights[1].shadowBias, 0.02f);
}

// Each map is a 4 MiB layer of one image: a file with hundreds of lights with shadows would
// exhaust memory or the device's layer limit. Past kMaxShadowLights they light without shadows.
TEST(Shadows, LightsPastTheLimitLightWithoutShadowsAndSaySo) {
  std::string lights;
  for (uint32_t i = 0; i < scene::kMaxShadowLights + 4; ++i)
    lights += "<PointLight location='0 3 0' intensity='0.01' shadows='true'/>";
  Flattened f = flattenXml(lights + box({0, 0, 0}, {1, 1, 1}));
  ASSERT_EQ(f.list.lights.size(), scene::kMaxShadowLights + 4);
  uint32_t casting = 0;
  for (const scene::LightInstance& l : f.list.lights) casting += scene::castsShadows(l);
  EXPECT_EQ(casting, scene::kMaxShadowLights);
  EXPECT_TRUE(scene::castsShadows(f.list.lights.front()));
  EXPECT_FALSE(scene::castsShadows(f.list.lights.back()));
  EXPECT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_NE(allDiagnostics(f.parsed.diagnostics).find("light instances with shadows TRUE"),
            std::string::npos);
}

// A PointLight's six views and its lookup (X_ITE's compact cube layout) agree: the place and
// depth the lookup reads for a direction are where and how deep the face that sees it drew it.
TEST(Shadows, APointLightsLookupReadsWhereItsSixViewsDraw) {
  Flattened f = flattenXml("<PointLight location='1 2 3' shadows='true'/>" + box({0, 0, 0}, {1, 1, 1}));
  ASSERT_EQ(f.list.lights.size(), 1u);
  std::optional<scene::ShadowMapPlan> plan = scene::planShadowMap(f.list, 0);
  ASSERT_TRUE(plan);
  ASSERT_EQ(plan->views.size(), 6u);
  const float texel = 1.0f / (2.0f * scene::kShadowMapSize);
  int checked = 0;
  for (float a = 0.05f; a < 6.28f; a += 0.37f)
    for (float b = -1.4f; b < 1.5f; b += 0.23f) {
      const glm::vec3 v = 3.0f * glm::vec3(std::cos(b) * std::cos(a), std::sin(b), std::cos(b) * std::sin(a));
      const glm::vec2 st = scene::pointShadowTexCoord(v, texel);
      int seen = 0;
      for (const scene::ShadowView& view : plan->views) {
        glm::vec4 c = view.clipFromWorld * glm::vec4(glm::vec3(1, 2, 3) + v, 1.0f);
        if (c.w <= 0.0f) continue;
        glm::vec3 ndc = glm::vec3(c) / c.w;
        // Clear of the faces' edges, where the lookup's inset moves it to the neighbour.
        if (std::abs(ndc.x) > 0.98f || std::abs(ndc.y) > 0.98f) continue;
        ++seen;
        const glm::vec4 vp = view.viewport;
        glm::vec2 drawn = glm::vec2(vp) + (glm::vec2(ndc) * 0.5f + 0.5f) * glm::vec2(vp.z, vp.w);
        EXPECT_LT(glm::length(drawn - st), 2.0f / scene::kShadowMapSize)
            << "v " << v.x << " " << v.y << " " << v.z << ": read at " << st.x << " " << st.y
            << ", drawn at " << drawn.x << " " << drawn.y;
        EXPECT_NEAR(0.5f * ndc.z + 0.5f, scene::pointShadowDepth(v), 1e-6f);
      }
      if (seen) ++checked;
      EXPECT_LE(seen, 1);
    }
  EXPECT_GT(checked, 200);  // of 221 directions, on every face (the rest lie on an edge)
}

TEST(Shadows, TheRayCastNamesWhatBlocksALightAndHonoursTheBias) {
  // A floor, a box above it, a plate 0.002 above the floor (within the bias), a box that
  // casts no shadow.
  const std::string floor = box({0, -0.05f, 0}, {20, 0.1f, 20});
  Flattened f = flattenXml(std::string(kSun) + floor + box({0, 2, 0}, {1, 1, 1}) +
                           box({5, 0.0025f, 0}, {1, 0.001f, 1}) +
                           box({-5, 2, 0}, {1, 1, 1}, "castShadow='false'"));
  ASSERT_EQ(f.list.draws.size(), 4u);
  auto below = scene::shadowAt(f.list, 0, {0, 0, 0});
  ASSERT_TRUE(below && below->blocker);
  EXPECT_EQ(below->blocker->draw, 1u);
  EXPECT_NEAR(below->blocker->distance, 2.5f, 1e-4f);  // its top face: what the map holds
  EXPECT_TRUE(below->blocker->shadows);
  EXPECT_EQ(below->coverage, 1.0f);
  auto open = scene::shadowAt(f.list, 0, {2, 0, 0});  // open sky
  ASSERT_TRUE(open);
  EXPECT_FALSE(open->blocker);
  EXPECT_EQ(open->coverage, 0.0f);
  auto unseen = scene::shadowAt(f.list, 0, {-5, 0, 0});  // under castShadow FALSE
  ASSERT_TRUE(unseen);
  EXPECT_FALSE(unseen->blocker);
  auto plate = scene::shadowAt(f.list, 0, {5, 0, 0});
  ASSERT_TRUE(plate && plate->blocker);
  EXPECT_EQ(plate->blocker->draw, 2u);
  EXPECT_FALSE(plate->blocker->shadows);  // the map cannot tell it from the floor
  EXPECT_EQ(plate->coverage, 0.0f);
  // At the box's shadow edge (x = 0.5 below it) the 3x3 texels straddle it: some shadow.
  auto edge = scene::shadowAt(f.list, 0, {0.5f, 0, 0});
  ASSERT_TRUE(edge);
  EXPECT_GT(edge->coverage, 0.0f);
  EXPECT_LT(edge->coverage, 1.0f);
}

}  // namespace
