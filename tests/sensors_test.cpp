// The environmental sensors (ISO/IEC 19775-1, 22.4) in the stepped event runtime: when they
// enter and exit, what position and orientation they give in their own coordinate system, USEd
// and degenerate boxes, the window's camera over the bound Viewpoint, the picture's size for
// VisibilitySensor, and a TransformSensor's moving target. No device needed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "scene/animation.h"
#include "scene/world.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

std::string wrap(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<X3D version='4.0'>\n<Scene>\n" + body + "\n</Scene>\n</X3D>\n";
}

struct Loaded {
  x3d::ParseResult parsed;
  Animation animation;
  template <class T>
  T& def(const std::string& name) {
    auto it = parsed.scene.defs.find(name);
    EXPECT_NE(it, parsed.scene.defs.end()) << name;
    return static_cast<T&>(*it->second);
  }
};

std::unique_ptr<Loaded> load(const std::string& body) {
  auto l = std::make_unique<Loaded>();
  l->parsed = x3d::parseString(wrap(body), "sensors.x3d");
  EXPECT_TRUE(l->parsed.diagnostics.items.empty()) << testing_support::allDiagnostics(l->parsed.diagnostics);
  x3d::Diagnostics d;
  l->animation = prepareAnimation(l->parsed.scene, d);
  EXPECT_TRUE(d.items.empty()) << testing_support::allDiagnostics(d);
  return l;
}

// A viewer walking along x from -5 to 5 in 10 s at y 0, z 0, looking down -z; `route` joins the
// sensor to a Transform DEF'd 'out' (a ROUTE from a sensor makes the scene stepped).
const char* kWalk =
    "<Viewpoint DEF='eye' position='-5 0 0'/>"
    "<TimeSensor DEF='clock' cycleInterval='10' loop='true'/>"
    "<PositionInterpolator DEF='path' key='0 1' keyValue='-5 0 0  5 0 0'/>"
    "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='path' toField='set_fraction'/>"
    "<ROUTE fromNode='path' fromField='value_changed' toNode='eye' toField='set_position'/>"
    "<Transform DEF='out'/>";

std::string routeTo(const std::string& sensor, const std::string& field = "position_changed") {
  return "<ROUTE fromNode='" + sensor + "' fromField='" + field + "' toNode='out' toField='translation'/>";
}

}  // namespace

TEST(ProximitySensor, EntersAndExitsWithTheViewerAndGivesItsPlaceInTheSensorsCoordinates) {
  // The box spans x from -1 to 1 in a system moved by 10 in y and scaled by 2: world x -2 to 2.
  auto l = load(std::string(kWalk) +
                "<Transform translation='0 10 0' scale='2 2 2' rotation='0 1 0 1.5707963'>"
                "<ProximitySensor DEF='p' size='2 20 2'/></Transform>" + routeTo("p"));
  ASSERT_TRUE(l->animation.stepped);
  EXPECT_NE(l->animation.steppedBecause.find("a ROUTE from ProximitySensor"), std::string::npos);
  auto& p = l->def<x3d::ProximitySensor>("p");
  animate(l->animation, 1.0);  // viewer at x -4
  EXPECT_FALSE(p.isActive);
  animate(l->animation, 5.0);  // x 0: entered at x -2, t 3 (the viewer is moved after the sensors look)
  EXPECT_TRUE(p.isActive);
  EXPECT_NEAR(p.enterTime, 3.0 + 1.0 / 60.0, 1e-9);
  // The viewer at world (0 0 0), seen from the sensor: y -5 (10 below, halved).
  EXPECT_NEAR(p.position_changed.y, -5.0f, 1e-3f);
  EXPECT_NEAR(glm::length(p.position_changed - glm::vec3(0, -5, 0)), 0.0f, 0.02f);
  // The viewer looks down world -z; the sensor's system is turned by +90 degrees about y, so the
  // viewer is turned by -90 degrees in it.
  glm::vec4 o = p.orientation_changed;
  EXPECT_NEAR(std::abs(o.y), 1.0f, 1e-4f);
  EXPECT_NEAR(o.y * o.w, -1.5707963f, 1e-4f);
  EXPECT_EQ(l->def<x3d::Transform>("out").translation, p.position_changed);
  animate(l->animation, 8.0);  // x 3: left after x 2 (t 7), which is still inside
  EXPECT_FALSE(p.isActive);
  EXPECT_NEAR(p.exitTime, 7.0 + 2.0 / 60.0, 1e-9);
  EXPECT_NEAR(l->def<x3d::Transform>("out").translation.x, 0.0f, 1e-6f) << "the sensor's x; the viewer is along its z";
  EXPECT_NEAR(l->def<x3d::Transform>("out").translation.z, 1.0f, 0.01f) << "the last place inside stays";
}

TEST(ProximitySensor, AUsedSensorSensesInEachPlaceAndDegenerateBoxesAsTheSpecSays) {
  auto l = load(std::string(kWalk) +
                "<Transform translation='-3 0 0'><ProximitySensor DEF='twice' size='1 1 1'/></Transform>"
                "<Transform translation='3 0 0'><ProximitySensor USE='twice'/></Transform>"
                "<ProximitySensor DEF='flat' size='100 100 0'/>"
                "<ProximitySensor DEF='everywhere' size='-1 -1 -1'/>" +
                routeTo("twice") + routeTo("flat") + routeTo("everywhere"));
  auto& twice = l->def<x3d::ProximitySensor>("twice");
  auto& flat = l->def<x3d::ProximitySensor>("flat");
  auto& everywhere = l->def<x3d::ProximitySensor>("everywhere");
  animate(l->animation, 2.0);  // x -3: in the first box
  EXPECT_TRUE(twice.isActive);
  EXPECT_NEAR(twice.position_changed.x, 0.0f, 0.02f);
  animate(l->animation, 5.0);
  EXPECT_FALSE(twice.isActive);
  animate(l->animation, 8.0);  // x 3: in the second, entered again
  EXPECT_TRUE(twice.isActive);
  EXPECT_GT(twice.enterTime, 7.0);
  EXPECT_FALSE(flat.isActive) << "a box of no volume senses nothing";
  EXPECT_EQ(flat.enterTime, 0.0);
  EXPECT_TRUE(everywhere.isActive);
  EXPECT_EQ(everywhere.enterTime, 0.0) << "in it when the world begins";
}

TEST(ProximitySensor, DisabledWhileActiveItExits) {
  auto l = load(std::string(kWalk) +
                "<ProximitySensor DEF='p' size='-1 -1 -1'/><BooleanFilter DEF='not'/>"
                "<TimeSensor DEF='later' startTime='2' cycleInterval='1'/>"
                "<ROUTE fromNode='later' fromField='isActive' toNode='not' toField='set_boolean'/>"
                "<ROUTE fromNode='not' fromField='inputNegate' toNode='p' toField='enabled'/>" + routeTo("p"));
  auto& p = l->def<x3d::ProximitySensor>("p");
  animate(l->animation, 1.0);
  EXPECT_TRUE(p.isActive);
  animate(l->animation, 2.5);
  EXPECT_FALSE(p.isActive);
  EXPECT_NEAR(p.exitTime, 2.0 + 1.0 / 60.0, 1e-9);
}

TEST(ProximitySensor, TheWindowsCameraComesBeforeTheBoundViewpoint) {
  auto l = load("<Viewpoint position='0 0 10'/><Transform DEF='out'/>"
                "<ProximitySensor DEF='p' center='50 0 0' size='2 2 2'/>" +
                routeTo("p"));
  auto& p = l->def<x3d::ProximitySensor>("p");
  animate(l->animation, 0.5);
  EXPECT_FALSE(p.isActive);
  Camera moved;
  moved.worldFromView[3] = glm::vec4(50.5f, 0, 0, 1);
  l->animation.viewer = moved;
  animate(l->animation, 1.0);
  EXPECT_TRUE(p.isActive);
  EXPECT_NEAR(p.position_changed.x, 50.5f, 1e-4f);
}

TEST(VisibilitySensor, SeesItsBoxInTheViewFrustumOfThePicturesSize) {
  // From 0 0 10 with pi/4 on the smaller side, a box at x 6.3 in the plane z 0 is outside a 4:3
  // view (half-width 10 tan(pi/8) 4/3 = 5.5) and inside a 2:1 one (8.3); one behind the viewer
  // is never seen.
  for (auto [width, seen] : {std::pair{800u, false}, std::pair{1200u, true}}) {
    SCOPED_TRACE(width);
    auto l = load("<Viewpoint position='0 0 10'/><Shape><Cone DEF='a'/></Shape><Shape><Cone DEF='b'/></Shape>"
                  "<VisibilitySensor DEF='v' center='6.3 0 0' size='0.5 0.5 0.5'/>"
                  "<VisibilitySensor DEF='behind' center='0 0 20' size='1 1 1'/>"
                  "<ROUTE fromNode='v' fromField='isActive' toNode='a' toField='side'/>"
                  "<ROUTE fromNode='behind' fromField='isActive' toNode='b' toField='side'/>");
    l->animation.viewport = {width, 600};
    animate(l->animation, 0.1);
    EXPECT_EQ(l->def<x3d::VisibilitySensor>("v").isActive, seen);
    EXPECT_FALSE(l->def<x3d::VisibilitySensor>("behind").isActive);
  }
}

TEST(TransformSensor, SensesWhereItsTargetsOriginIs) {
  auto l = load(std::string(kWalk) +
                "<Transform DEF='moving' translation='-5 0 0'/>"
                "<ROUTE fromNode='path' fromField='value_changed' toNode='moving' toField='translation'/>"
                "<Transform translation='0 0 -3'><TransformSensor DEF='t' size='2 2 8'>"
                "<Transform USE='moving' containerField='targetObject'/></TransformSensor></Transform>" +
                routeTo("t"));
  auto& t = l->def<x3d::TransformSensor>("t");
  animate(l->animation, 2.0);
  EXPECT_FALSE(t.isActive);
  animate(l->animation, 5.0);
  EXPECT_TRUE(t.isActive);
  EXPECT_NEAR(t.enterTime, 4.0 + 1.0 / 60.0, 1e-9);
  EXPECT_NEAR(t.position_changed.z, 3.0f, 1e-5f);
  EXPECT_NEAR(t.position_changed.x, 0.0f, 0.02f);
  animate(l->animation, 7.0);
  EXPECT_FALSE(t.isActive);
}

TEST(EnvironmentSensors, TheSceneOfScenesIsDeterministicWhateverWasAskedBefore) {
  const std::string path = VKX3D_SOURCE_DIR "/scenes/environment_sensors.x3d";
  for (double t : {1.0, 3.0, 5.0}) {
    SCOPED_TRACE(t);
    x3d::ParseResult a = x3d::parseFile(path), b = x3d::parseFile(path);
    x3d::Diagnostics d;
    Animation fresh = prepareAnimation(a.scene, d), visited = prepareAnimation(b.scene, d);
    ASSERT_TRUE(fresh.stepped);
    animate(fresh, t);
    for (double before : {4.4, 0.3, 5.9}) animate(visited, before);
    animate(visited, t);
    for (size_t i = 0; i < fresh.initial.size(); ++i)
      EXPECT_TRUE(fresh.initial[i].field->get(*fresh.initial[i].node) == visited.initial[i].field->get(*visited.initial[i].node))
          << fresh.initial[i].field->name;
  }
}

// --- TouchSensor ---------------------------------------------------------------------------

namespace {

// A 2x2x2 box sensed by 'touch' at the middle of an 80x60 view from 0 0 10, a sphere on the
// right sensed by 'inner' only (the lowest group's sensor wins), and a click's touchTime
// starting a one-second slide.
const char* kTouchScene = R"(<X3D version='4.0'><Scene><Viewpoint position='0 0 10'/>
<Group><TouchSensor DEF='touch'/><Shape><Box/></Shape>
  <Transform translation='3 0 0'><TouchSensor DEF='inner'/><Shape><Sphere/></Shape></Transform></Group>
<TimeSensor DEF='clock' cycleInterval='1' startTime='-10'/>
<PositionInterpolator DEF='path' key='0 1' keyValue='0 0 0  0 5 0'/>
<Transform DEF='moved'/>
<ROUTE fromNode='touch' fromField='touchTime' toNode='clock' toField='startTime'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='path' toField='set_fraction'/>
<ROUTE fromNode='path' fromField='value_changed' toNode='moved' toField='translation'/>
</Scene></X3D>)";

using testing_support::named;

}  // namespace

TEST(TouchSensor, AClickOverItsGeometrySendsIsActiveThenTouchTimeAndTheHitInItsCoordinates) {
  WorldSettings settings;
  settings.viewport = {80, 60};
  auto world = World::loadString(kTouchScene, "touch.x3d", settings);
  ASSERT_TRUE(world->ok()) << testing_support::allDiagnostics(world->diagnostics());
  auto& touch = named<x3d::TouchSensor>(*world, "touch");
  auto& inner = named<x3d::TouchSensor>(*world, "inner");
  EXPECT_FALSE(world->pointer(2, 2, 80, 60, true, std::nullopt)) << "the background: nothing";
  EXPECT_FALSE(world->pointer(2, 2, 80, 60, false, std::nullopt));
  EXPECT_TRUE(world->pointer(40, 30, 80, 60, true, std::nullopt));
  world->goTo(0.1);
  EXPECT_TRUE(touch.isOver);
  EXPECT_TRUE(touch.isActive);
  EXPECT_NEAR(touch.hitPoint_changed.z, 1.0f, 1e-4f);
  EXPECT_NEAR(touch.hitNormal_changed.z, 1.0f, 1e-4f);
  EXPECT_EQ(touch.touchTime, 0.0);
  world->pointer(40, 30, 80, 60, false, std::nullopt);
  world->goTo(0.2);
  EXPECT_FALSE(touch.isActive);
  EXPECT_NEAR(touch.touchTime, 7.0 / 60.0, 1e-9) << "the first step after the release, at 0.1";
  world->goTo(0.7);
  const float slid = named<x3d::Transform>(*world, "moved").translation.y;
  EXPECT_NEAR(slid, 5.0f * float(0.7 - 7.0 / 60.0), 1e-3f);
  // Back in time and forward again: the inputs are replayed at the same timestamps.
  world->goTo(0.05);
  EXPECT_TRUE(touch.isActive) << "the press came at 0+, the release after 0.1";
  world->goTo(0.7);
  EXPECT_EQ(named<x3d::Transform>(*world, "moved").translation.y, slid);
  // The sphere on the right (x 3 at 10: pixel 40 + 3 / (10 tan(pi/8)) * 30 = 61.7) is the inner
  // group's: only its sensor is over it.
  world->pointer(61, 30, 80, 60, false, std::nullopt);
  world->goTo(0.8);
  EXPECT_TRUE(inner.isOver);
  EXPECT_FALSE(touch.isOver);
  EXPECT_NEAR(glm::length(inner.hitPoint_changed), 1.0f, 0.05f) << "on the unit sphere, in its own coordinates";
}

TEST(TouchSensor, ADisabledSensorSendsNothingAndTheWindowsCameraPicks) {
  WorldSettings settings;
  auto world = World::loadString(kTouchScene, "touch.x3d", settings);
  auto& touch = named<x3d::TouchSensor>(*world, "touch");
  touch.enabled = false;
  EXPECT_FALSE(world->pointer(400, 300, 800, 600, true, std::nullopt));
  world->goTo(0.1);
  EXPECT_FALSE(touch.isOver);
  touch.enabled = true;
  Camera aside;  // looking down -z from x 30: the box is out of view
  aside.worldFromView[3] = glm::vec4(30, 0, 10, 1);
  EXPECT_FALSE(world->pointer(400, 300, 800, 600, true, aside));
  EXPECT_TRUE(world->pointer(400, 300, 800, 600, true, std::nullopt));
}
