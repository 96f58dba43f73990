// PlaneSensor, CylinderSensor and SphereSensor (ISO/IEC 19775-1, 20.4.1-3) driven through
// World::pointer, as the window drives them: the translation or rotation a drag gives against
// where the pixels' rays meet the tracking plane, computed here from the camera's geometry
// alone; clamping, autoOffset, axisRotation and the disk mode. No device needed.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "scene/world.h"
#include "test_support.h"

using namespace scene;

namespace {

constexpr uint32_t kWidth = 80, kHeight = 60;
constexpr float kPi = 3.14159265f;

std::string wrap(const std::string& body) {
  return "<X3D version='4.0'><Scene><Viewpoint position='0 0 10'/>" + body + "</Scene></X3D>";
}

// Where the ray through pixel (px, py) meets the plane z = zPlane, for the camera at 0 0 10
// looking down -z with fieldOfView pi/4 on the picture's smaller side (the height).
glm::vec2 onPlane(float px, float py, float zPlane) {
  const float half = std::tan(kPi / 8) * (10.0f - zPlane);
  return {((px + 0.5f) / kWidth * 2 - 1) * half * kWidth / kHeight, -((py + 0.5f) / kHeight * 2 - 1) * half};
}

using testing_support::named;

struct Dragging {
  std::unique_ptr<World> world;
  double time = 0;
  explicit Dragging(const std::string& body) {
    WorldSettings settings;
    settings.viewport = {kWidth, kHeight};
    world = World::loadString(wrap(body), "drag.x3d", settings);
    EXPECT_TRUE(world->ok()) << testing_support::allDiagnostics(world->diagnostics());
  }
  // The pointer at a pixel, then a step so that the runtime delivers it.
  bool at(uint32_t x, uint32_t y, bool pressed) {
    bool over = world->pointer(x, y, kWidth, kHeight, pressed, std::nullopt);
    world->goTo(time += 0.05);
    return over;
  }
};

// A box in front moved by a plane sensor: x within [0, 2], y free.
const char* kPlane = R"(
<Group><PlaneSensor DEF='plane' minPosition='0 0' maxPosition='2 -1'/>
  <Transform DEF='moved'><Shape><Box/></Shape></Transform></Group>
<ROUTE fromNode='plane' fromField='translation_changed' toNode='moved' toField='translation'/>)";

}  // namespace

TEST(PlaneSensor, TheTranslationFollowsThePointerOnThePlaneThroughTheHitAndIsClamped) {
  Dragging d(kPlane);
  auto& plane = named<x3d::PlaneSensor>(*d.world, "plane");
  EXPECT_TRUE(d.at(40, 30, true)) << "the box's front face";
  EXPECT_TRUE(plane.isActive);
  EXPECT_TRUE(plane.isOver);
  const glm::vec2 start = onPlane(40, 30, 1);
  d.at(50, 30, true);
  EXPECT_NEAR(plane.translation_changed.x, onPlane(50, 30, 1).x - start.x, 1e-4f);
  EXPECT_NEAR(plane.translation_changed.y, 0.0f, 1e-5f);
  EXPECT_NEAR(plane.translation_changed.z, 0.0f, 1e-5f);
  EXPECT_NEAR(plane.trackPoint_changed.x, onPlane(50, 30, 1).x, 1e-4f);
  EXPECT_NEAR(plane.trackPoint_changed.z, 1.0f, 1e-5f) << "on the plane through the hit";
  EXPECT_EQ(named<x3d::Transform>(*d.world, "moved").translation, plane.translation_changed);
  // Off the box, far right and up: x stops at maxPosition 2, y (min > max) goes on.
  d.at(79, 5, true);
  EXPECT_FLOAT_EQ(plane.translation_changed.x, 2.0f);
  EXPECT_NEAR(plane.translation_changed.y, onPlane(79, 5, 1).y - start.y, 1e-4f);
  EXPECT_GT(plane.trackPoint_changed.x, 2.5f) << "the track point is not clamped";
  const glm::vec3 last = plane.translation_changed;
  d.at(79, 5, false);
  EXPECT_FALSE(plane.isActive);
  EXPECT_EQ(plane.offset, last) << "autoOffset: the offset is the last translation";
  // A second drag starts from there: moving left by 10 pixels takes x below 2 from the offset.
  const glm::vec2 onBox = onPlane(60, 8, 1);
  ASSERT_TRUE(d.at(60, 8, true)) << "the moved box is under (60, 8)";
  d.at(50, 8, true);
  EXPECT_NEAR(plane.translation_changed.x, 2.0f + onPlane(50, 8, 1).x - onBox.x, 1e-4f);
  EXPECT_NEAR(plane.translation_changed.y, last.y, 1e-4f) << "the offset's y, moved along x only";
}

TEST(PlaneSensor, WithoutAutoOffsetEachDragStartsFromTheOffsetAndADisabledOneIgnoresThePress) {
  Dragging d(R"(<Group><PlaneSensor DEF='plane' autoOffset='false' offset='1 0 0'/><Shape><Box/></Shape></Group>
<Transform DEF='moved'/><ROUTE fromNode='plane' fromField='translation_changed' toNode='moved' toField='translation'/>)");
  auto& plane = named<x3d::PlaneSensor>(*d.world, "plane");
  d.at(40, 30, true);
  d.at(45, 30, true);
  const float dx = onPlane(45, 30, 1).x - onPlane(40, 30, 1).x;
  EXPECT_NEAR(plane.translation_changed.x, 1.0f + dx, 1e-4f);
  d.at(45, 30, false);
  EXPECT_EQ(plane.offset, glm::vec3(1, 0, 0));
  plane.enabled = false;
  EXPECT_FALSE(d.at(40, 30, true));
  d.at(30, 30, true);
  EXPECT_FALSE(plane.isActive);
  EXPECT_NEAR(plane.translation_changed.x, 1.0f + dx, 1e-4f) << "unchanged";
}

TEST(PlaneSensor, AxisRotationTurnsTheTrackingPlane) {
  // Turned a quarter about Y, the tracking plane's normal is the sensor's +x: the plane is
  // x = (the hit's x). From 0 0 10 a ray further right meets it nearer the eye (larger z), a ray
  // further up higher at the same z.
  Dragging d(R"(<Group><PlaneSensor DEF='plane' axisRotation='0 1 0 1.5707963'/>
  <Transform translation='1.5 0 0'><Shape><Box size='1 4 1'/></Shape></Transform></Group>
<Transform DEF='moved'/><ROUTE fromNode='plane' fromField='translation_changed' toNode='moved' toField='translation'/>)");
  auto& plane = named<x3d::PlaneSensor>(*d.world, "plane");
  ASSERT_TRUE(d.at(50, 30, true));
  EXPECT_EQ(plane.trackPoint_changed, glm::vec3(0.0f)) << "the press itself tracks nothing";
  d.at(50, 20, true);
  EXPECT_GT(plane.translation_changed.y, 0.1f) << "up";
  EXPECT_NEAR(plane.translation_changed.x, 0.0f, 1e-4f) << "the plane x = const";
  EXPECT_NEAR(plane.translation_changed.z, 0.0f, 1e-4f) << "the same column: the same depth";
  const float x1 = plane.trackPoint_changed.x;
  EXPECT_NEAR(x1, onPlane(50, 30, 0.5f).x, 1e-3f) << "the plane through the hit on the front face";
  d.at(53, 20, true);
  EXPECT_NEAR(plane.trackPoint_changed.x, x1, 1e-4f) << "still on the plane x = const";
  EXPECT_GT(plane.translation_changed.z, 0.3f) << "further right meets the plane nearer the eye";
}

TEST(SphereSensor, TheRotationTakesThePressedPointToTheTrackPoint) {
  Dragging d(R"(<Group><SphereSensor DEF='ball'/><TouchSensor DEF='touch'/><Shape><Sphere radius='2'/></Shape></Group>
<Transform DEF='turned'/><ROUTE fromNode='ball' fromField='rotation_changed' toNode='turned' toField='rotation'/>)");
  auto& ball = named<x3d::SphereSensor>(*d.world, "ball");
  ASSERT_TRUE(d.at(42, 32, true));
  const glm::vec3 start = named<x3d::TouchSensor>(*d.world, "touch").hitPoint_changed;
  EXPECT_NEAR(glm::length(start), 2.0f, 0.02f) << "on the tessellated sphere";
  d.at(50, 26, true);
  const glm::vec4 r = ball.rotation_changed;
  const glm::vec3 turned = glm::angleAxis(r.w, glm::vec3(r)) * start;
  EXPECT_NEAR(glm::distance(turned, ball.trackPoint_changed), 0.0f, 1e-3f);
  EXPECT_NEAR(glm::length(ball.trackPoint_changed), glm::length(start), 1e-4f);
  EXPECT_GT(r.y * r.w, 0.0f) << "right is a turn about +Y";
  EXPECT_LT(r.x * r.w, 0.0f) << "up tilts the front towards +y: a turn about -X";
}

TEST(SphereSensor, PastTheSilhouetteTheTurnGoesOnAndTheOffsetComposes) {
  Dragging d(R"(<Group><SphereSensor DEF='ball' offset='0 1 0 0.5'/><Shape><Sphere/></Shape></Group>
<Transform DEF='turned'/><ROUTE fromNode='ball' fromField='rotation_changed' toNode='turned' toField='rotation'/>)");
  auto& ball = named<x3d::SphereSensor>(*d.world, "ball");
  ASSERT_TRUE(d.at(40, 30, true));
  d.at(46, 30, true);
  const float near = ball.rotation_changed.w;
  d.at(79, 30, true);  // far off the unit sphere to the right
  EXPECT_NEAR(glm::length(glm::vec3(ball.rotation_changed) - glm::vec3(0, 1, 0)), 0.0f, 0.05f);
  EXPECT_GT(ball.rotation_changed.w, near);
  EXPECT_LT(ball.rotation_changed.w, 0.5f + kPi / 2 + 0.05f) << "at most a quarter turn past the offset";
  d.at(79, 30, false);
  EXPECT_EQ(ball.offset, ball.rotation_changed);
}

TEST(CylinderSensor, SeenSideOnItTurnsAboutYAndClampsToItsAngles) {
  Dragging d(R"(<Group><CylinderSensor DEF='knob' minAngle='0' maxAngle='0.7'/><Shape><Cylinder height='3'/></Shape></Group>
<Transform DEF='turned'/><ROUTE fromNode='knob' fromField='rotation_changed' toNode='turned' toField='rotation'/>)");
  auto& knob = named<x3d::CylinderSensor>(*d.world, "knob");
  ASSERT_TRUE(d.at(40, 30, true));
  d.at(44, 30, true);
  EXPECT_EQ(glm::vec3(knob.rotation_changed), glm::vec3(0, 1, 0));
  // The track point is on the cylinder through the hit (radius 1 less the tessellation's
  // chord: the press hit a facet): the turn is the change of its angle.
  const glm::vec3 p = knob.trackPoint_changed;
  EXPECT_NEAR(std::hypot(p.x, p.z), 1.0f, 0.01f);
  const glm::vec2 s = onPlane(40, 30, 1);  // the press hit the front at z about 1
  EXPECT_NEAR(knob.rotation_changed.w, std::atan2(p.x, p.z) - std::atan2(s.x, 1.0f), 0.01f);
  d.at(79, 30, true);
  EXPECT_FLOAT_EQ(knob.rotation_changed.w, 0.7f) << "maxAngle";
  d.at(5, 30, true);
  EXPECT_FLOAT_EQ(knob.rotation_changed.w, 0.0f) << "minAngle";
}

TEST(CylinderSensor, LookingAlongItsAxisItIsADisk) {
  // axisRotation turns Y onto Z: the view looks down the axis, within diskAngle.
  Dragging d(R"(<Group><CylinderSensor DEF='dial' axisRotation='1 0 0 1.5707963'/><Shape><Box size='6 6 0.1'/></Shape></Group>
<Transform DEF='turned'/><ROUTE fromNode='dial' fromField='rotation_changed' toNode='turned' toField='rotation'/>)");
  auto& dial = named<x3d::CylinderSensor>(*d.world, "dial");
  ASSERT_TRUE(d.at(50, 30, true));
  d.at(40, 20, true);
  const glm::vec2 a = onPlane(50, 30, 0.05f), b = onPlane(40, 20, 0.05f);
  EXPECT_NEAR(glm::length(glm::vec3(dial.rotation_changed) - glm::vec3(0, 0, 1)), 0.0f, 1e-5f) << "about the turned axis";
  EXPECT_NEAR(dial.rotation_changed.w, std::atan2(b.y, b.x) - std::atan2(a.y, a.x), 1e-3f)
      << "from right of the centre to above it: a quarter turn, counter-clockwise";
  // On round, past the half turn, the angle keeps growing instead of jumping back by 2 pi.
  d.at(30, 30, true);
  d.at(40, 40, true);
  EXPECT_GT(dial.rotation_changed.w, kPi);
  d.at(40, 40, false);
  EXPECT_FLOAT_EQ(dial.offset, dial.rotation_changed.w);
}
