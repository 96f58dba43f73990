// Closed-form values of the X3D lighting equation (scene/lighting.h).
#include <gtest/gtest.h>

#include <cmath>

#include "scene/lighting.h"
#include "x3d/nodes.h"

using namespace scene;

namespace {

const glm::vec3 kEye{0, 0, 10};
const glm::vec3 kOrigin{0, 0, 0};
const glm::vec3 kUp{0, 0, 1};  // the surface normal, facing the eye

LightInstance directional(glm::vec3 direction) {
  return LightInstance{.type = LightType::Directional, .direction = glm::normalize(direction)};
}

MaterialParams diffuseOnly(glm::vec3 color) {
  return {.diffuseColor = color, .specularColor = glm::vec3(0), .ambientIntensity = 0};
}

void expectNear(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

}  // namespace

TEST(Lighting, HeadOnDiffuseIsTheDiffuseColour) {
  LightInstance light = directional({0, 0, -1});
  MaterialParams m = diffuseOnly({0.2f, 0.4f, 0.6f});
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), {0.2f, 0.4f, 0.6f});
}

TEST(Lighting, DiffuseFollowsLambertsCosine) {
  LightInstance light = directional({0, -1, -1});  // 45 degrees
  MaterialParams m = diffuseOnly({1, 1, 1});
  float c = std::cos(x3d::kPi / 4);
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), glm::vec3(c));
}

TEST(Lighting, LightFromBehindGivesNoDiffuse) {
  LightInstance light = directional({0, 0, 1});
  MaterialParams m = diffuseOnly({1, 1, 1});
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), glm::vec3(0));
}

TEST(Lighting, IntensityAndColourScaleTheLight) {
  LightInstance light = directional({0, 0, -1});
  light.intensity = 0.5f;
  light.color = {1, 0.5f, 0};
  MaterialParams m = diffuseOnly({0.8f, 0.8f, 0.8f});
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), {0.4f, 0.2f, 0.0f});
}

TEST(Lighting, AmbientIsIiaTimesOdTimesOa) {
  LightInstance light = directional({0, 0, 1});  // from behind: only ambient remains
  light.ambientIntensity = 0.5f;
  light.intensity = 0.9f;  // does not scale the ambient term
  MaterialParams m = diffuseOnly({0.8f, 0.4f, 0.2f});
  m.ambientIntensity = 0.5f;
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), {0.2f, 0.1f, 0.05f});
}

TEST(Lighting, EmissiveIsAddedOnceWithoutLights) {
  MaterialParams m{.emissiveColor = {0.1f, 0.2f, 0.3f}};
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {}), {0.1f, 0.2f, 0.3f});
  LightInstance lights[2] = {directional({0, 0, 1}), directional({0, 0, 1})};
  // Not once per light:
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, lights), {0.1f, 0.2f, 0.3f});
}

TEST(Lighting, SpecularUsesTheHalfwayVectorAndShininessTimes128) {
  // Light along -Z, viewer on +Z: H = N, so the highlight is full strength.
  LightInstance light = directional({0, 0, -1});
  MaterialParams m{.diffuseColor = glm::vec3(0), .specularColor = {0.5f, 0.5f, 0.5f},
                   .shininess = 0.25f, .ambientIntensity = 0};
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), glm::vec3(0.5f));
  // Light at 60 degrees from N in the YZ plane: H is at 30 degrees; 0.5 * cos(30)^32.
  LightInstance tilted = directional({0, -std::sin(x3d::kPi / 3), -std::cos(x3d::kPi / 3)});
  float expected = 0.5f * std::pow(std::cos(x3d::kPi / 6), 32.0f);
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&tilted, 1}), glm::vec3(expected));
}

TEST(Lighting, ShininessZeroGivesTheFullSpecularColour) {
  LightInstance light = directional({0, -1, -0.2f});
  MaterialParams m{.diffuseColor = glm::vec3(0), .specularColor = {0.3f, 0.3f, 0.3f},
                   .shininess = 0, .ambientIntensity = 0};
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&light, 1}), glm::vec3(0.3f));
}

TEST(Lighting, ResultIsClampedToOne) {
  LightInstance lights[2] = {directional({0, 0, -1}), directional({0, 0, -1})};
  MaterialParams m = diffuseOnly({0.8f, 0.8f, 0.8f});
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, lights), glm::vec3(1.0f));
}

TEST(Lighting, PointLightAttenuation) {
  LightInstance point{.type = LightType::Point, .location = {0, 0, 4}, .attenuation = {0, 0, 0.25f}};
  // d = 4: 1 / max(0.25 * 16, 1) = 1/4, head-on.
  EXPECT_FLOAT_EQ(attenuation(point, kOrigin), 0.25f);
  MaterialParams m = diffuseOnly({1, 1, 1});
  expectNear(shade(m, m.diffuseColor, kOrigin, kUp, kEye, {&point, 1}), glm::vec3(0.25f));
  point.attenuation = {0.5f, 0, 0};
  EXPECT_FLOAT_EQ(attenuation(point, kOrigin), 1.0f) << "the denominator is at least 1";
  point.radius = 3.9f;
  EXPECT_FLOAT_EQ(attenuation(point, kOrigin), 0.0f) << "beyond the radius";
  point.radius = 10;
  point.lightFromWorldScale = 0.5f;  // the light's Transform scales by 2: d = 2 in its space
  point.attenuation = {0, 1, 0};
  EXPECT_FLOAT_EQ(attenuation(point, kOrigin), 0.5f);
}

TEST(Lighting, SpotFactorIsLinearBetweenBeamWidthAndCutOff) {
  LightInstance spot{.type = LightType::Spot, .location = {0, 0, 1}, .direction = {0, 0, -1},
                     .beamWidth = 0.2f, .cutOffAngle = 0.6f};
  auto factorAt = [&](float angle) {
    glm::vec3 toLight = -glm::vec3(std::sin(angle), 0, -std::cos(angle));  // L for that angle
    return spotFactor(spot, toLight);
  };
  EXPECT_FLOAT_EQ(factorAt(0.1f), 1.0f);
  EXPECT_NEAR(factorAt(0.4f), 0.5f, 1e-5f);
  EXPECT_FLOAT_EQ(factorAt(0.7f), 0.0f);
  spot.beamWidth = 1.0f;  // wider than the cut-off: clamped to it, a hard edge
  EXPECT_FLOAT_EQ(factorAt(0.5f), 1.0f);
  EXPECT_FLOAT_EQ(factorAt(0.61f), 0.0f);
}

// --- PhysicalMaterial (X_ITE's metallic-roughness model) -------------------------------------

namespace {

MaterialParams physical(glm::vec3 base, float metallic, float roughness) {
  return {.model = MaterialModel::Physical, .diffuseColor = base, .emissiveColor = glm::vec3(0),
          .metallic = metallic, .roughness = roughness};
}

glm::vec3 shadeP(const MaterialParams& m, const LightInstance& light, glm::vec3 N = kUp) {
  return shadePhysical(m, m.diffuseColor, kOrigin, N, kEye, {&light, 1});
}

}  // namespace

TEST(PhysicalLighting, HeadOnRoughDielectricIsLambertPlusTheFresnelFloor) {
  // N = L = V = H: F = 0.04; a = 1 makes D = 1/pi and V = 1/4. Diffuse 1/pi, weighted 0.96.
  MaterialParams m = physical(glm::vec3(1.0f), 0.0f, 1.0f);
  float expected = (0.96f + 0.04f * 0.25f) / kPi;
  expectNear(shadeP(m, directional({0, 0, -1})), glm::vec3(expected));
}

TEST(PhysicalLighting, HeadOnRoughMetalHasNoDiffuseAndTakesTheBaseColourAsF0) {
  MaterialParams m = physical({0.9f, 0.5f, 0.2f}, 1.0f, 1.0f);
  expectNear(shadeP(m, directional({0, 0, -1})), m.diffuseColor * 0.25f / kPi);
}

TEST(PhysicalLighting, MetallicMixesTheTwoLobesLinearly) {
  LightInstance light = directional({0.3f, -0.2f, -1});
  glm::vec3 base(0.7f, 0.4f, 0.1f);
  glm::vec3 half = shadeP(physical(base, 0.5f, 0.4f), light);
  glm::vec3 mixed = 0.5f * (shadeP(physical(base, 0.0f, 0.4f), light) +
                            shadeP(physical(base, 1.0f, 0.4f), light));
  expectNear(half, mixed);
}

TEST(PhysicalLighting, SmootherSurfacesConcentrateTheHighlight) {
  // Mirror direction (N.H = 1): D grows as roughness falls; off it, D falls.
  LightInstance light = directional({0, 0, -1});
  float rough = shadeP(physical(glm::vec3(1), 1, 0.6f), light).x;
  float smooth = shadeP(physical(glm::vec3(1), 1, 0.2f), light).x;
  EXPECT_GT(smooth, 10 * rough);
  LightInstance oblique = directional({0, -1, -1});
  EXPECT_LT(shadeP(physical(glm::vec3(1), 1, 0.2f), oblique).x,
            shadeP(physical(glm::vec3(1), 1, 0.6f), oblique).x);
  EXPECT_EQ(shadeP(physical(glm::vec3(1), 1, 0.0f), oblique), glm::vec3(0.0f))
      << "roughness 0 is a delta lobe: no highlight from a light off the mirror direction";
}

TEST(PhysicalLighting, PointLightFallsOffAsTheInverseSquareTimesX3dAttenuation) {
  MaterialParams m = physical(glm::vec3(1), 0, 1);
  LightInstance near{.type = LightType::Point, .intensity = 8, .location = {0, 0, 2}};
  LightInstance far = near;
  far.location = {0, 0, 4};
  float headOn = (0.96f + 0.04f * 0.25f) / kPi;
  auto window = [](float d) { return 1 - std::pow(d / 100, 4.0f); };  // radius 100
  EXPECT_NEAR(shadeP(m, near).x, headOn * 8 / 4 * window(2), 1e-5f);
  EXPECT_NEAR(shadeP(m, far).x, headOn * 8 / 16 * window(4), 1e-5f);
  far.attenuation = {0, 1, 0};  // X3D's 1 / max(a1 + a2 d + a3 d^2, 1) on top
  EXPECT_NEAR(shadeP(m, far).x, headOn * 8 / 16 / 4 * window(4), 1e-5f);
  far.radius = 3;
  EXPECT_EQ(shadeP(m, far), glm::vec3(0.0f)) << "beyond radius";
}

TEST(PhysicalLighting, SpotConeIsSmoothAndAmbientIntensityIsUnused) {
  MaterialParams m = physical(glm::vec3(1), 0, 1);
  // The spot at (0, 0, 2) aims at an angle to the point at the origin.
  LightInstance spot{.type = LightType::Spot, .intensity = 4, .ambientIntensity = 1,
                     .location = {0, 0, 2}, .beamWidth = 0.2f, .cutOffAngle = 0.6f};
  float angle = 0.4f;
  spot.direction = glm::normalize(glm::vec3(std::sin(angle), 0, -std::cos(angle)));
  float s = (std::cos(angle) - std::cos(0.6f)) / (std::cos(0.2f) - std::cos(0.6f));
  float headOn = (0.96f + 0.04f * 0.25f) / kPi;
  EXPECT_NEAR(shadeP(m, spot).x, headOn * 4 / 4 * (1 - std::pow(0.02f, 4.0f)) * s * s, 1e-5f);
  spot.direction = {0, 0, -1};
  EXPECT_NEAR(shadeP(m, spot).x, headOn * 4 / 4 * (1 - std::pow(0.02f, 4.0f)), 1e-5f);
  LightInstance behind = directional({0, 0, 1});
  behind.ambientIntensity = 1;
  EXPECT_EQ(shadeP(m, behind), glm::vec3(0.0f)) << "no ambient term in the physical model";
}

TEST(PhysicalLighting, EmissiveIsAddedAndTheOutputIsGamma22) {
  MaterialParams m = physical(glm::vec3(0), 0, 1);
  m.emissiveColor = {0.5f, 0.25f, 0.0f};
  LightInstance off = directional({0, 0, 1});
  expectNear(shadeP(m, off), m.emissiveColor);
  expectNear(encodeGamma({0.5f, 0.25f, 2.0f}),
             {std::pow(0.5f, 1 / 2.2f), std::pow(0.25f, 1 / 2.2f), 1.0f});
}
