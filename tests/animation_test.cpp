// Animation: interpolators against closed forms, TimeSensor at a time, and the ROUTE cascade
// on inline scenes (no device needed), and one device test of frames updated in place.
#include <gtest/gtest.h>

#include <filesystem>
#include <glm/gtc/quaternion.hpp>

#include "gpu/offscreen.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "scene/interpolators.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

constexpr float kPi = 3.14159265f;

std::string wrap(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<X3D>\n<Scene>\n" + body + "\n</Scene>\n</X3D>\n";
}

template <class T>
T& def(x3d::Scene& scene, const std::string& name) {
  auto it = scene.defs.find(name);
  EXPECT_NE(it, scene.defs.end()) << name;
  return dynamic_cast<T&>(*it->second);
}

std::string all(const x3d::Diagnostics& d) {
  std::string s;
  for (const auto& item : d.items) s += item.format() + "\n";
  return s;
}

glm::vec3 rotate(const glm::vec4& r, const glm::vec3& v) {
  return glm::angleAxis(r.w, glm::normalize(glm::vec3(r))) * v;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

x3d::SplineScalarInterpolator scalarSpline(std::vector<float> key, std::vector<float> values,
                                           bool closed = false) {
  x3d::SplineScalarInterpolator s;
  s.key = std::move(key);
  s.keyValue = std::move(values);
  s.closed = closed;
  return s;
}

}  // namespace

// --- Interpolators --------------------------------------------------------------------------

TEST(Interpolators, LinearAndClampedOutsideTheKeys) {
  x3d::ScalarInterpolator s;
  s.typeName = "ScalarInterpolator";
  s.key = {0.0f, 0.5f, 1.0f};
  s.keyValue = {0.0f, 10.0f, 30.0f};
  for (auto [f, v] : {std::pair{-1.0f, 0.0f}, {0.25f, 5.0f}, {0.75f, 20.0f}, {2.0f, 30.0f}}) {
    s.set_fraction = f;
    ASSERT_TRUE(interpolate(s));
    EXPECT_FLOAT_EQ(s.value_changed, v) << "f " << f;
  }
  x3d::PositionInterpolator2D p;
  p.typeName = "PositionInterpolator2D";
  p.key = {0, 1};
  p.keyValue = {{0, 0}, {2, 4}};
  p.set_fraction = 0.25f;
  ASSERT_TRUE(interpolate(p));
  EXPECT_EQ(p.value_changed, glm::vec2(0.5f, 1.0f));
}

TEST(Interpolators, OrientationTakesTheShorterArc) {
  // 0 to 270 degrees about Z: the shorter way is -90, so halfway is -45.
  glm::vec4 half = slerpRotation({0, 0, 1, 0}, {0, 0, 1, 3 * kPi / 2}, 0.5f);
  expectNear(rotate(half, {1, 0, 0}), {std::cos(-kPi / 4), std::sin(-kPi / 4), 0});
  // Across the 180-degree ambiguity: 170 to 190 degrees about Z is 20 degrees through 180,
  // not 340 back through 0.
  glm::vec4 mid = slerpRotation({0, 0, 1, 170 * kPi / 180}, {0, 0, 1, 190 * kPi / 180}, 0.5f);
  expectNear(rotate(mid, {1, 0, 0}), {-1, 0, 0});
  // q and -q: an axis flipped with a negated angle is the same rotation, no spin in between.
  glm::vec4 same = slerpRotation({0, 1, 0, 1.0f}, {0, -1, 0, -1.0f}, 0.5f);
  expectNear(rotate(same, {1, 0, 0}), rotate({0, 1, 0, 1.0f}, {1, 0, 0}));
}

TEST(Interpolators, ColorInHsvAcrossTheHueWrap) {
  // Red (hue 0) to blue (240): the shorter way round is through magenta (300), where RGB
  // would give dark purple and HSV without the wrap green (120).
  expectNear(lerpColorHsv({1, 0, 0}, {0, 0, 1}, 0.5f), {1, 0, 1});
  expectNear(lerpColorHsv({1, 0, 0}, {0, 0, 1}, 0.25f), rgbFromHsv({330.0f / 360, 1, 1}));
  // White has no hue: it takes red's, and only the saturation moves.
  expectNear(lerpColorHsv({1, 1, 1}, {1, 0, 0}, 0.5f), {1, 0.5f, 0.5f});
  expectNear(rgbFromHsv(hsvFromRgb({0.2f, 0.6f, 0.4f})), {0.2f, 0.6f, 0.4f});
}

TEST(Interpolators, NormalsAlongTheGreatCircle) {
  x3d::NormalInterpolator n;
  n.typeName = "NormalInterpolator";
  n.key = {0, 1};
  n.keyValue = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 0, 1}};  // two normals per key
  n.set_fraction = 0.5f;
  ASSERT_TRUE(interpolate(n));
  ASSERT_EQ(n.value_changed.size(), 2u);
  expectNear(n.value_changed[0], {std::sqrt(0.5f), std::sqrt(0.5f), 0});
  expectNear(n.value_changed[1], {0, 0, 1});
}

TEST(Interpolators, CoordinateInterpolatorMixesEachPoint) {
  x3d::CoordinateInterpolator c;
  c.typeName = "CoordinateInterpolator";
  c.key = {0, 1};
  c.keyValue = {{0, 0, 0}, {1, 1, 1}, {2, 0, 0}, {1, 3, 1}};
  c.set_fraction = 0.5f;
  ASSERT_TRUE(interpolate(c));
  ASSERT_EQ(c.value_changed.size(), 2u);
  EXPECT_EQ(c.value_changed[0], glm::vec3(1, 0, 0));
  EXPECT_EQ(c.value_changed[1], glm::vec3(1, 2, 1));
}

TEST(Splines, PassThroughTheirKeys) {
  x3d::SplinePositionInterpolator open;
  open.key = {0, 0.3f, 0.5f, 1};
  open.keyValue = {{-4, -3, 0}, {-2, 3, 0}, {0, -3, 1}, {4, 2, 0}};
  for (size_t i = 0; i < open.key.size(); ++i) {
    expectNear(splineValue(open, open.key[i]), open.keyValue[i]);
    open.closed = true;  // ignored: the ends differ
    expectNear(splineValue(open, open.key[i]), open.keyValue[i]);
    open.closed = false;
  }
  auto closed = scalarSpline({0, 0.25f, 0.5f, 0.75f, 1}, {0, 1, 0, -1, 0}, true);
  for (size_t i = 0; i < closed.key.size(); ++i)
    EXPECT_NEAR(splineValue(closed, closed.key[i]), closed.keyValue[i], 1e-6f);
}

TEST(Splines, CatmullRomTangentsInClosedForm) {
  // Uniform keys 0, 0.5, 1 and values 0, 1, 3: tangents 0 (open end), (3-0)/2, 0. Halfway
  // through the first span (s = 0.5) the Hermite basis is 1/2, 1/2, 1/8, -1/8.
  auto s = scalarSpline({0, 0.5f, 1}, {0, 1, 3});
  EXPECT_NEAR(splineValue(s, 0.25f), 0.5f - 1.5f / 8, 1e-6f);
  // The open ends have zero velocity.
  EXPECT_NEAR((splineValue(s, 1e-3f) - splineValue(s, 0)) / 1e-3f, 0.0f, 0.01f);
}

TEST(Splines, ClosedSplineIsSmoothAtTheSeam) {
  auto s = scalarSpline({0, 0.25f, 0.5f, 0.75f, 1}, {0, 1, 0, -1, 0}, true);
  const float h = 1e-3f;
  EXPECT_NEAR(splineValue(s, 1.0f), splineValue(s, 0.0f), 1e-6f);
  float before = (splineValue(s, 1.0f) - splineValue(s, 1.0f - h)) / h;
  float after = (splineValue(s, h) - splineValue(s, 0.0f)) / h;
  EXPECT_GT(after, 1.0f) << "a closed curve moves through the seam";
  EXPECT_NEAR(before, after, 0.02f * after);
  // Open, the same curve starts at rest (the difference quotient is O(h)).
  s.closed = false;
  EXPECT_NEAR((splineValue(s, h) - splineValue(s, 0.0f)) / h, 0.0f, 0.1f);
}

TEST(Splines, KeyVelocityAndNormalizeVelocity) {
  // One span, keys 0 and 1, values 0 and 2, velocities 1 and 0: at s = 0.5 the value is
  // 1 + 1/8 * T0. normalizeVelocity scales each velocity to the polyline length (2).
  auto s = scalarSpline({0, 1}, {0, 2});
  s.keyVelocity = {1, 0};
  EXPECT_NEAR(splineValue(s, 0.5f), 1.0f + 0.125f, 1e-6f);
  s.normalizeVelocity = true;
  EXPECT_NEAR(splineValue(s, 0.5f), 1.0f + 0.25f, 1e-6f);
  x3d::SplinePositionInterpolator2D p;
  p.key = {0, 1};
  p.keyValue = {{0, 0}, {2, 0}};
  p.keyVelocity = {{0, 1}, {0, 1}};
  glm::vec2 mid = splineValue(p, 0.5f);
  EXPECT_NEAR(mid.x, 1.0f, 1e-6f);
  EXPECT_NEAR(mid.y, 0.125f - 0.125f, 1e-6f);
  EXPECT_NEAR(splineValue(p, 0.25f).y, 0.25f * 0.5625f - 0.0625f * 0.75f, 1e-6f);
}

// --- TimeSensor ----------------------------------------------------------------------------

TEST(TimeSensor, FractionAtATime) {
  x3d::TimeSensor s;
  s.cycleInterval = 4;
  s.loop = true;
  auto at = [&](double t) { return timeSensorAt(s, t); };
  ASSERT_TRUE(at(5));
  EXPECT_FLOAT_EQ(at(5)->fraction, 0.25f);
  EXPECT_TRUE(at(5)->isActive);
  EXPECT_DOUBLE_EQ(at(5)->cycleTime, 4.0);
  EXPECT_FLOAT_EQ(at(0)->fraction, 0.0f);
  EXPECT_FLOAT_EQ(at(8)->fraction, 1.0f) << "8.4.1: the end of a cycle is 1, not 0";
  EXPECT_FLOAT_EQ(at(8.5)->fraction, 0.125f);

  s.loop = false;  // one cycle, then it stops and holds its last event
  EXPECT_FLOAT_EQ(at(2)->fraction, 0.5f);
  EXPECT_FALSE(at(5)->isActive);
  EXPECT_FLOAT_EQ(at(5)->fraction, 1.0f);
  EXPECT_DOUBLE_EQ(at(5)->time, 4.0);

  s.startTime = 10;  // before startTime it sends nothing
  EXPECT_FALSE(at(5));
  EXPECT_FLOAT_EQ(at(11)->fraction, 0.25f);

  s.startTime = 0;
  s.loop = true;
  s.stopTime = 6;  // after stopTime: what it sent when it stopped
  EXPECT_TRUE(at(5.5)->isActive);
  EXPECT_FALSE(at(7)->isActive);
  EXPECT_FLOAT_EQ(at(7)->fraction, 0.5f);
  EXPECT_DOUBLE_EQ(at(7)->time, 6.0);
  s.stopTime = -1;  // at or before startTime: ignored
  EXPECT_TRUE(at(100)->isActive);

  s.enabled = false;
  EXPECT_FALSE(at(1));
}

// --- ROUTE ----------------------------------------------------------------------------------

TEST(Routes, DriveTransformsThroughSetAndChangedNames) {
  auto r = x3d::parseString(wrap(R"(
<TimeSensor DEF='clock' cycleInterval='10' loop='true'/>
<PositionInterpolator DEF='move' key='0 1' keyValue='0 0 0  8 4 0'/>
<Transform DEF='a'/>
<Transform DEF='b'>
  <ROUTE fromNode='a' fromField='translation_changed' toNode='b' toField='set_translation'/>
</Transform>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>
<ROUTE fromNode='move' fromField='value_changed' toNode='a' toField='translation'/>)"));
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  Animation a = prepareAnimation(r.scene, r.diagnostics);
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  EXPECT_EQ(a.routes.size(), 3u) << "the ROUTE inside a Transform counts too";
  animate(a, 2.5);
  EXPECT_EQ(def<x3d::Transform>(r.scene, "a").translation, glm::vec3(2, 1, 0));
  EXPECT_EQ(def<x3d::Transform>(r.scene, "b").translation, glm::vec3(2, 1, 0));
}

TEST(Routes, CascadeIsBreadthFirstSoTheLongerChainArrivesLast) {
  // Two events reach m.transparency in one cascade: from A (two hops from the clock) and from
  // C (three hops). Whatever the ROUTE order, C's arrives later and stays.
  auto r = x3d::parseString(wrap(R"(
<TimeSensor DEF='clock' loop='true'/>
<ScalarInterpolator DEF='A' key='0 1' keyValue='0.25 0.25'/>
<ScalarInterpolator DEF='B' key='0 1' keyValue='0.5 0.5'/>
<ScalarInterpolator DEF='C' key='0 1' keyValue='0.75 0.75'/>
<Shape><Appearance><Material DEF='m'/></Appearance></Shape>
<ROUTE fromNode='B' fromField='value_changed' toNode='C' toField='set_fraction'/>
<ROUTE fromNode='C' fromField='value_changed' toNode='m' toField='transparency'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='B' toField='set_fraction'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='A' toField='set_fraction'/>
<ROUTE fromNode='A' fromField='value_changed' toNode='m' toField='transparency'/>)"));
  ASSERT_TRUE(r.ok());
  Animation a = prepareAnimation(r.scene, r.diagnostics);
  EXPECT_TRUE(r.diagnostics.items.empty()) << all(r.diagnostics);
  AnimateResult result = animate(a, 0.5);
  EXPECT_FLOAT_EQ(def<x3d::Material>(r.scene, "m").transparency, 0.75f);
  EXPECT_EQ(result.dropped, 1u) << "m.transparency sends one transparency_changed, not two";
}

TEST(Routes, LoopsSendOneEventPerFieldPerTimestamp) {
  auto r = x3d::parseString(wrap(R"(
<TimeSensor DEF='clock' loop='true' cycleInterval='2'/>
<PositionInterpolator DEF='move' key='0 1' keyValue='0 0 0  2 0 0'/>
<Transform DEF='a'/><Transform DEF='b'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>
<ROUTE fromNode='move' fromField='value_changed' toNode='a' toField='set_translation'/>
<ROUTE fromNode='a' fromField='translation_changed' toNode='b' toField='set_translation'/>
<ROUTE fromNode='b' fromField='translation_changed' toNode='a' toField='set_translation'/>)"));
  ASSERT_TRUE(r.ok());
  Animation a = prepareAnimation(r.scene, r.diagnostics);
  AnimateResult result = animate(a, 0.5);  // returns: the loop a -> b -> a is broken
  EXPECT_EQ(def<x3d::Transform>(r.scene, "a").translation, glm::vec3(0.5f, 0, 0));
  EXPECT_EQ(def<x3d::Transform>(r.scene, "b").translation, glm::vec3(0.5f, 0, 0));
  EXPECT_EQ(result.dropped, 1u);
  EXPECT_EQ(result.changed.size(), 3u) << "a, b and move (its set_fraction)";
}

TEST(Routes, BadRoutesWarnOnceWithTheirLineAndTheRestAnimates) {
  auto r = x3d::parseString(wrap(R"(<TimeSensor DEF='clock' loop='true' cycleInterval='2'/>
<ColorInterpolator DEF='paint' key='0 1' keyValue='1 0 0  0 0 1'/>
<Transform DEF='t'><Shape><Appearance><Material DEF='m'/></Appearance></Shape></Transform>
<ROUTE fromNode='paint' fromField='value_changed' toNode='t' toField='translation'/>
<ROUTE fromNode='nobody' fromField='fraction_changed' toNode='paint' toField='set_fraction'/>
<ROUTE fromNode='clock' fromField='fraction' toNode='paint' toField='set_fraction'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='paint' toField='value_changed'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='paint' toField='set_fraction'/>
<ROUTE fromNode='paint' fromField='value_changed' toNode='m' toField='set_diffuseColor'/>)"));
  ASSERT_TRUE(r.ok());
  Animation a = prepareAnimation(r.scene, r.diagnostics);
  ASSERT_EQ(r.diagnostics.items.size(), 4u) << all(r.diagnostics);
  const auto& d = r.diagnostics.items;
  EXPECT_EQ(d[0].loc.line, 7);
  EXPECT_NE(d[0].message.find("SFColor"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].message.find("SFVec3f"), std::string::npos) << d[0].message;
  EXPECT_EQ(d[1].loc.line, 8);
  EXPECT_NE(d[1].message.find("'nobody'"), std::string::npos) << d[1].message;
  EXPECT_EQ(d[2].loc.line, 9);
  EXPECT_NE(d[2].message.find("no field 'fraction'"), std::string::npos) << d[2].message;
  EXPECT_EQ(d[3].loc.line, 10);
  EXPECT_NE(d[3].message.find("outputOnly"), std::string::npos) << d[3].message;
  EXPECT_EQ(d[0].format().find("<string>:7: warning: ROUTE"), 0u) << d[0].format();
  animate(a, 1.0);  // fraction 0.5: halfway from red to blue in HSV is magenta
  expectNear(def<x3d::Material>(r.scene, "m").diffuseColor, {1, 0, 1});
  EXPECT_EQ(def<x3d::Transform>(r.scene, "t").translation, glm::vec3(0));
}

TEST(Routes, TheStateAtATimeDoesNotDependOnEarlierCalls) {
  auto xml = wrap(R"(
<TimeSensor DEF='clock' startTime='1' cycleInterval='2'/>
<ScalarInterpolator DEF='s' key='0 1' keyValue='0.2 0.6'/>
<Shape><Appearance><Material DEF='m' transparency='0.9'/></Appearance></Shape>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='s' toField='set_fraction'/>
<ROUTE fromNode='s' fromField='value_changed' toNode='m' toField='transparency'/>)");
  auto r = x3d::parseString(xml);
  Animation a = prepareAnimation(r.scene, r.diagnostics);
  auto& m = def<x3d::Material>(r.scene, "m");
  animate(a, 2.0);
  EXPECT_FLOAT_EQ(m.transparency, 0.4f);
  animate(a, 0.5);  // before startTime: the file's value, not what 2.0 left
  EXPECT_FLOAT_EQ(m.transparency, 0.9f);
  animate(a, 10.0);  // stopped at 3: its last event (fraction 1) holds
  EXPECT_FLOAT_EQ(m.transparency, 0.6f);
  EXPECT_TRUE(animate(a, 20.0).changed.empty()) << "nothing moves after the end";
}

TEST(Routes, OnlyMeshesWhoseCoordinatesChangeAreRebuilt) {
  auto r = x3d::parseString(wrap(R"(
<TimeSensor DEF='clock' loop='true'/>
<CoordinateInterpolator DEF='wave' key='0 1' keyValue='0 0 0 1 0 0 0 1 0  0 0 1 1 0 1 0 1 1'/>
<PositionInterpolator DEF='move' key='0 1' keyValue='0 0 0  1 0 0'/>
<Transform DEF='t'><Shape><TriangleSet><Coordinate DEF='c' point='0 0 0 1 0 0 0 1 0'/></TriangleSet></Shape>
<Shape><TriangleSet><Coordinate point='0 0 0 1 0 0 0 1 0'/></TriangleSet></Shape></Transform>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='wave' toField='set_fraction'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>
<ROUTE fromNode='move' fromField='value_changed' toNode='t' toField='translation'/>)"));
  ASSERT_TRUE(r.ok());
  Animation a = prepareAnimation(r.scene, r.diagnostics);
  FlattenCache cache;
  animate(a, 0.0);
  DrawList first = flatten(r.scene, {.cache = &cache}, r.diagnostics);
  EXPECT_EQ(cache.rebuilt.size(), 2u);
  AnimateResult moved = animate(a, 0.5);
  DrawList second = flatten(r.scene, {.cache = &cache, .changed = &moved.changed}, r.diagnostics);
  EXPECT_TRUE(cache.rebuilt.empty()) << "a Transform moved; no mesh changes";
  EXPECT_EQ(second.draws[0].worldFromLocal[3], glm::vec4(0.5f, 0, 0, 1));

  // Now the Coordinate moves too: only its mesh is rebuilt.
  a.routes.clear();
  a.routesFrom.clear();
  x3d::Diagnostics d;
  r.scene.routes.push_back({"wave", "value_changed", "c", "point", {}});
  a = prepareAnimation(r.scene, d);
  animate(a, 0.25);
  AnimateResult wave = animate(a, 0.5);
  DrawList third = flatten(r.scene, {.cache = &cache, .changed = &wave.changed}, d);
  ASSERT_EQ(cache.rebuilt.size(), 1u);
  EXPECT_EQ(cache.rebuilt[0], 0u);
  EXPECT_FLOAT_EQ(third.meshes[0].vertices[0].position.z, 0.5f);
}

TEST(Routes, BundledScenesAnimateWithoutWarnings) {
  REQUIRE_SCENE("onda.x3d");
  int animated = 0;
  std::vector<std::filesystem::path> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(VKX3D_SOURCE_DIR "/scenes"))
    scenes.push_back(entry.path());
  for (const char* course : {"onda.x3d", "piramide.x3d", "avatar_animado.x3d"})
    scenes.push_back(testing_support::sceneFile(course));
  for (const std::filesystem::path& path : scenes) {
    if (path.extension() != ".x3d") continue;
    SCOPED_TRACE(path.string());
    auto r = x3d::parseFile(path.string());
    x3d::Diagnostics d;  // the parser's warnings about course scenes are another test's
    Animation a = prepareAnimation(r.scene, d);
    EXPECT_TRUE(d.items.empty()) << all(d);
    if (!a.animates()) continue;
    // Moved by the user's pointer or keys alone: nothing moves on its own.
    if ((!a.pointingSensors.empty() || !a.keySensors.empty()) && a.sensors.empty() && a.followers.empty() &&
        a.environmentSensors.empty()) {
      EXPECT_TRUE(animate(a, 1.25).changed.empty()) << "nothing without input";
      continue;
    }
    ++animated;
    // Something moves between two moments a quarter of a second apart.
    animate(a, 1.0);
    EXPECT_FALSE(animate(a, 1.25).changed.empty());
  }
  EXPECT_GE(animated, 6) << "onda, piramide, avatar_animado (the course's), interpolators, "
                           "animated_view, lighting_showcase";
}

TEST(Frames, AGpuSceneUpdatedInPlaceDrawsWhatAFreshOneDraws) {
  REQUIRE_DEVICE(device);
  const std::string path = VKX3D_SOURCE_DIR "/scenes/interpolators.x3d";
  auto sequence = x3d::parseFile(path);
  ASSERT_TRUE(sequence.ok());
  Animation a = prepareAnimation(sequence.scene, sequence.diagnostics);
  FlattenCache cache;
  animate(a, 0.0);
  DrawList list = flatten(sequence.scene, {.cache = &cache}, sequence.diagnostics);
  gpu::OffscreenContext context(*device);
  gpu::GpuScene gpuScene = gpu::createGpuScene(*device, context.pipelines(), list);
  const gpu::RenderSettings settings{.width = 120, .height = 80, .samples = VK_SAMPLE_COUNT_4_BIT};
  uint32_t before = device->validationMessages();
  for (double t : {0.3, 1.1, 2.5}) {
    SCOPED_TRACE(t);
    AnimateResult changes = animate(a, t);
    list = flatten(sequence.scene, {.cache = &cache, .changed = &changes.changed}, sequence.diagnostics);
    // The waving quad, the swinging normals, two rectangles and the polyline change shape.
    EXPECT_EQ(cache.rebuilt.size(), 5u);
    gpu::GpuUpdate update = gpu::updateGpuScene(*device, context.pipelines(), gpuScene, list, cache.rebuilt);
    EXPECT_FALSE(update.recreated);
    EXPECT_EQ(update.meshes, 5u);
    EXPECT_TRUE(update.draws) << "transforms and materials moved";
    image::Image updated = context.render(gpuScene, {.camera = list.camera, .headlight = list.headlight}, settings);

    auto fresh = x3d::parseFile(path);
    animate(fresh.scene, t, fresh.diagnostics);
    image::Image expected = context.render(flatten(fresh.scene, {}, fresh.diagnostics), settings);
    EXPECT_EQ(updated.rgb, expected.rgb);
  }
  gpu::destroyGpuScene(*device, gpuScene);
  EXPECT_EQ(device->validationMessages(), before);
}

TEST(Routes, InterpolatorsAndSensorsThatCannotRunSaySo) {
  auto r = x3d::parseString(wrap(R"(<ScalarInterpolator key='0 0.5 1' keyValue='0 1'/>
<CoordinateInterpolator key='0 1' keyValue='0 0 0  1 1 1  2 2 2'/>
<TimeSensor cycleInterval='0'/>
<PositionInterpolator key='0 1' keyValue='0 0 0  1 1 1'/>)"));
  ASSERT_TRUE(r.ok());
  prepareAnimation(r.scene, r.diagnostics);
  ASSERT_EQ(r.diagnostics.items.size(), 3u) << all(r.diagnostics);
  EXPECT_EQ(r.diagnostics.items[0].loc.line, 4);
  EXPECT_NE(r.diagnostics.items[0].message.find("3 keys and 2 keyValues"), std::string::npos);
  EXPECT_EQ(r.diagnostics.items[1].loc.line, 5);
  EXPECT_NE(r.diagnostics.items[1].message.find("not a multiple"), std::string::npos);
  EXPECT_EQ(r.diagnostics.items[2].loc.line, 6);
  EXPECT_NE(r.diagnostics.items[2].message.find("cycleInterval"), std::string::npos);
  // With too few values the interpolator uses the keys that have one.
  x3d::ScalarInterpolator s;
  s.typeName = "ScalarInterpolator";
  s.key = {0, 0.5f, 1};
  s.keyValue = {0, 1};
  s.set_fraction = 0.75f;
  ASSERT_TRUE(interpolate(s));
  EXPECT_FLOAT_EQ(s.value_changed, 1.0f);
}

// isBound, bindTime and set_bind are valid X3D events of every bindable node; vkx3d binds the
// first of each and never rebinds, so such ROUTEs go nowhere, without a warning. A field the
// node does not have is still a warning.
TEST(Routes, BindingEventsAreValidAndGoNowhere) {
  auto r = x3d::parseString(wrap(R"(<Viewpoint DEF='v1'/><Viewpoint DEF='v2'/>
<Background DEF='bg'/><TimeSensor DEF='clock'/>
<ROUTE fromNode='v1' fromField='isBound' toNode='v2' toField='set_bind'/>
<ROUTE fromNode='bg' fromField='bindTime' toNode='clock' toField='startTime'/>
<ROUTE fromNode='v2' fromField='noSuchField' toNode='v1' toField='set_bind'/>)"));
  ASSERT_TRUE(r.ok());
  x3d::Diagnostics d;
  Animation a = prepareAnimation(r.scene, d);
  EXPECT_TRUE(a.routes.empty());
  ASSERT_EQ(d.items.size(), 1u) << all(d);
  EXPECT_NE(d.items[0].message.find("'v2' has no field 'noSuchField'"), std::string::npos)
      << d.items[0].message;
}
