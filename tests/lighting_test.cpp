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
