// The examine camera's math, without a display: what each drag, wheel step and pan does.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/camera.h"
#include "scene/flatten.h"
#include "scene/navigation.h"
#include "x3d/parser.h"
#include "test_support.h"

namespace {

constexpr float kPi = 3.14159265f;

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

glm::vec3 forwardOf(const scene::Camera& c) { return -glm::normalize(glm::vec3(c.worldFromView[2])); }

}  // namespace

TEST(Navigation, WorldBoundsTransformEveryDraw) {
  scene::DrawList list;
  scene::Mesh& mesh = list.meshes.emplace_back();
  mesh.bounds.add({-1, -1, -1});
  mesh.bounds.add({1, 1, 1});
  list.draws.push_back({.mesh = 0, .worldFromLocal = glm::translate(glm::mat4(1.0f), {4, 0, 0})});
  list.draws.push_back({.mesh = 0, .worldFromLocal = glm::scale(glm::mat4(1.0f), {2, 2, 2})});
  scene::Bounds b = scene::worldBounds(list);
  expectNear(b.min, {-2, -2, -2});
  expectNear(b.max, {5, 2, 2});
  scene::ExamineTarget t = scene::examineTarget(list);
  expectNear(t.center, {1.5f, 0, 0});
  EXPECT_NEAR(t.size, glm::length(glm::vec3(7, 4, 4)), 1e-4f);
}

TEST(Navigation, AnEmptySceneTurnsAboutTheOrigin) {
  scene::ExamineTarget t = scene::examineTarget({});
  expectNear(t.center, {0, 0, 0});
  EXPECT_EQ(t.size, 1.0f);
}

TEST(Navigation, YawSwingsTheCameraRightAboutTheCentreAndKeepsItAimed) {
  scene::Camera c;  // at (0, 0, 10) looking down -Z
  scene::ExamineTarget t{.center = {0, 0, 0}, .size = 2};
  scene::examineRotate(c, t, kPi / 2, 0);
  expectNear(c.position(), {10, 0, 0});
  expectNear(forwardOf(c), {-1, 0, 0});
  scene::examineRotate(c, t, kPi / 2, 0);
  scene::examineRotate(c, t, kPi, 0);  // a full turn in all
  expectNear(c.position(), {0, 0, 10});
}

TEST(Navigation, PitchSwingsTheCameraUp) {
  scene::Camera c;
  scene::ExamineTarget t{.center = {0, 0, 0}, .size = 2};
  scene::examineRotate(c, t, 0, kPi / 2);
  expectNear(c.position(), {0, 10, 0});
  expectNear(forwardOf(c), {0, -1, 0});
}

TEST(Navigation, RotationKeepsTheDistanceToAnOffCentreTarget) {
  scene::Camera c;
  scene::ExamineTarget t{.center = {1, 2, 3}, .size = 2};
  float before = glm::length(c.position() - t.center);
  scene::examineRotate(c, t, 0.7f, -0.3f);
  EXPECT_NEAR(glm::length(c.position() - t.center), before, 1e-4f);
}

TEST(Navigation, ZoomGoesATenthOfTheDistanceAndBack) {
  scene::Camera c;
  scene::ExamineTarget t{.center = {0, 0, 0}, .size = 2};
  scene::examineZoom(c, t, 1);
  expectNear(c.position(), {0, 0, 9});
  scene::examineZoom(c, t, -1);  // 10% of 9 back
  expectNear(c.position(), {0, 0, 9.9f});
}

TEST(Navigation, ZoomPassesThroughTheCentre) {
  scene::Camera c;
  c.worldFromView[3] = glm::vec4(0, 0, 0.001f, 1);
  scene::ExamineTarget t{.center = {0, 0, 0}, .size = 10};
  scene::examineZoom(c, t, 1);
  EXPECT_LT(c.position().z, 0.0f) << "a step is at least 1% of the scene";
}

TEST(Navigation, PanMovesTheCentreWithTheCursor) {
  scene::Camera c;
  scene::ExamineTarget t{.center = {0, 0, 0}, .size = 2};
  const uint32_t w = 200, h = 100;
  float vfov = scene::verticalFieldOfView(c.fieldOfView, w, h);
  scene::examinePan(c, t, 30, 20, vfov, float(h));
  // Project the centre: it should sit 30 px right and 20 px down of the middle.
  glm::mat4 clip = scene::clipFromView(c, w, h) * glm::inverse(c.worldFromView);
  glm::vec4 p = clip * glm::vec4(t.center, 1.0f);
  float x = (p.x / p.w * 0.5f + 0.5f) * w, y = (p.y / p.w * 0.5f + 0.5f) * h;  // Vulkan: y down
  EXPECT_NEAR(x, w / 2 + 30, 1e-2f);
  EXPECT_NEAR(y, h / 2 + 20, 1e-2f);
}

// --- WALK, FLY, LOOKAT (NavigationInfo type) ------------------------------------------------

namespace {

scene::Camera standingAt(const glm::vec3& p) {
  scene::Camera c;
  c.worldFromView[3] = glm::vec4(p, 1.0f);
  return c;
}

}  // namespace

TEST(Navigation, TheFirstKnownTypeOfTheListIsTaken) {
  using N = scene::NavigationType;
  EXPECT_EQ(scene::navigationType({"HELICOPTER", "WALK", "FLY"}), N::Walk);
  EXPECT_EQ(scene::navigationType({"FLY"}), N::Fly);
  EXPECT_EQ(scene::navigationType({"LOOKAT", "EXAMINE"}), N::LookAt);
  EXPECT_EQ(scene::navigationType({"ANY"}), N::Examine);
  EXPECT_EQ(scene::navigationType({"NONE"}), N::None);
  EXPECT_EQ(scene::navigationType({}), N::Examine);
}

TEST(Navigation, WalkTurnsRightWhereItStandsAndGoesForwardLevel) {
  scene::Camera c = standingAt({0, 1.6f, 10});
  scene::walk(c, false, kPi / 2, 0, 0);
  expectNear(c.position(), {0, 1.6f, 10});
  expectNear(forwardOf(c), {1, 0, 0});
  // Looking up, a step forward stays on the ground's level.
  scene::walk(c, false, 0, 0.3f, 2);
  expectNear(c.position(), {2, 1.6f, 10});
  EXPECT_NEAR(forwardOf(c).y, std::sin(0.3f), 1e-4f);
  EXPECT_NEAR(glm::vec3(c.worldFromView[0]).y, 0.0f, 1e-5f) << "no roll";
  // The head stays upright: the pitch stops at 85 degrees.
  scene::walk(c, false, 0, 3, 0);
  EXPECT_NEAR(forwardOf(c).y, std::sin(85 * kPi / 180), 1e-4f);
}

TEST(Navigation, FlyGoesWhereItLooks) {
  scene::Camera c = standingAt({0, 0, 10});
  scene::walk(c, true, 0, 0.3f, 2);
  expectNear(c.position(), {0, 2 * std::sin(0.3f), 10 - 2 * std::cos(0.3f)});
  scene::walk(c, true, 0, -0.3f, -2);
  expectNear(c.position(), {0, 2 * std::sin(0.3f), 10 - 2 * std::cos(0.3f) + 2});
}

TEST(Navigation, LookAtFramesTheBoxFromWhereTheCameraSawIt) {
  scene::Camera c = standingAt({0, 0, 10});
  scene::Bounds box;
  box.add({4, -1, -1});
  box.add({6, 1, 1});
  const float fov = kPi / 4;
  scene::lookAt(c, box, fov);
  const glm::vec3 towards = glm::normalize(glm::vec3(5, 0, -10));
  expectNear(forwardOf(c), towards);
  const float distance = std::sqrt(3.0f) / std::sin(fov / 2);
  expectNear(c.position(), glm::vec3(5, 0, 0) - towards * distance, 1e-3f);
  EXPECT_NEAR(glm::dot(glm::vec3(c.worldFromView[1]), glm::vec3(0, 1, 0)), 1.0f, 1e-5f) << "still upright";
}

TEST(Navigation, TheBoundNavigationInfoGivesTheTypeAndSpeed) {
  auto r = x3d::parseString("<X3D><Scene><NavigationInfo type='\"FLY\" \"ANY\"' speed='2.5'/><NavigationInfo type='\"WALK\"'/></Scene></X3D>");
  scene::DrawList list = scene::flatten(r.scene, scene::FlattenOptions{}, r.diagnostics);
  EXPECT_EQ(list.navigation, scene::NavigationType::Fly) << "the first NavigationInfo";
  EXPECT_EQ(list.navigationSpeed, 2.5f);
}
