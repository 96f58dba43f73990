// The event runtime: each event utility (ISO/IEC 19775-1, 30) on its inputs, the followers
// (39) against their closed forms, which scenes are
// stepped and why, the stepped runtime (TimeSensor events by 8.4.1, determinism whatever the
// times asked before) and its agreement with the closed form on every animated scene that
// holds no state. No device needed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "scene/animation.h"
#include "test_support.h"
#include "x3d/nodes_grouping.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

std::string wrap(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<X3D version='4.0'>\n<Scene>\n" + body + "\n</Scene>\n</X3D>\n";
}

std::string all(const x3d::Diagnostics& d) { return testing_support::allDiagnostics(d); }

template <class T>
T& def(x3d::Scene& scene, const std::string& name) {
  auto it = scene.defs.find(name);
  EXPECT_NE(it, scene.defs.end()) << name;
  return dynamic_cast<T&>(*it->second);
}

struct Loaded {
  x3d::ParseResult parsed;
  Animation animation;
};

std::unique_ptr<Loaded> load(const std::string& body) {
  auto l = std::make_unique<Loaded>();
  l->parsed = x3d::parseString(wrap(body), "events.x3d");
  EXPECT_TRUE(l->parsed.diagnostics.items.empty()) << all(l->parsed.diagnostics);
  x3d::Diagnostics d;
  l->animation = prepareAnimation(l->parsed.scene, d);
  EXPECT_TRUE(d.items.empty()) << all(d);
  return l;
}

std::unique_ptr<Loaded> loadFile(const std::filesystem::path& path) {
  auto l = std::make_unique<Loaded>();
  l->parsed = x3d::parseFile(path.string());
  x3d::Diagnostics d;
  l->animation = prepareAnimation(l->parsed.scene, d);
  return l;
}

// Every value the runtime may set, in the reset list's order: what two runs are compared by.
std::vector<x3d::FieldValue> state(const Animation& a) {
  std::vector<x3d::FieldValue> out;
  for (const Animation::Saved& s : a.initial) out.push_back(s.field->get(*s.node));
  return out;
}

const char* kClock = "<TimeSensor DEF='clock' cycleInterval='4' loop='true'/>";

}  // namespace

// --- Each utility ---------------------------------------------------------------------------

TEST(EventUtilities, SequencersStepThroughTheirKeysAsAStepFunction) {
  auto l = load(std::string(kClock) +
                "<IntegerSequencer DEF='s' key='0 0.25 0.5 0.75' keyValue='10 11 12 13'/>"
                "<BooleanSequencer DEF='b' key='0 0.5' keyValue='true false'/>"
                "<Switch DEF='sw'/><DirectionalLight DEF='light'/>"
                "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='s' toField='set_fraction'/>"
                "<ROUTE fromNode='s' fromField='value_changed' toNode='sw' toField='whichChoice'/>"
                "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='b' toField='set_fraction'/>"
                "<ROUTE fromNode='b' fromField='value_changed' toNode='light' toField='on'/>");
  EXPECT_FALSE(l->animation.stepped) << l->animation.steppedBecause;
  auto& sw = def<x3d::Switch>(l->parsed.scene, "sw");
  auto& light = def<x3d::DirectionalLight>(l->parsed.scene, "light");
  for (auto [t, choice, on] : {std::tuple{0.0, 10, true}, {0.99, 10, true}, {1.0, 11, true}, {2.5, 12, false},
                               {3.5, 13, false}, {4.5, 10, true}}) {
    SCOPED_TRACE(t);
    animate(l->animation, t);
    EXPECT_EQ(sw.whichChoice, choice);
    EXPECT_EQ(light.on, on);
  }
}

TEST(EventUtilities, BooleanFilterTriggersAndTimeTriggerDoWhatTheirNamesSay) {
  auto l = load(std::string(kClock) +
                "<BooleanFilter DEF='f'/><IntegerTrigger DEF='it' integerKey='7'/><BooleanTrigger DEF='bt'/>"
                "<Switch DEF='sw'/><DirectionalLight DEF='negated' on='true'/><DirectionalLight DEF='triggered' on='false'/>"
                "<ROUTE fromNode='clock' fromField='isActive' toNode='f' toField='set_boolean'/>"
                "<ROUTE fromNode='f' fromField='inputNegate' toNode='negated' toField='on'/>"
                "<ROUTE fromNode='clock' fromField='isActive' toNode='it' toField='set_boolean'/>"
                "<ROUTE fromNode='it' fromField='triggerValue' toNode='sw' toField='whichChoice'/>"
                "<ROUTE fromNode='clock' fromField='cycleTime' toNode='bt' toField='set_triggerTime'/>"
                "<ROUTE fromNode='bt' fromField='triggerTrue' toNode='triggered' toField='on'/>");
  EXPECT_FALSE(l->animation.stepped) << l->animation.steppedBecause;
  animate(l->animation, 1.0);
  EXPECT_FALSE(def<x3d::DirectionalLight>(l->parsed.scene, "negated").on);
  EXPECT_TRUE(def<x3d::DirectionalLight>(l->parsed.scene, "triggered").on);
  EXPECT_EQ(def<x3d::Switch>(l->parsed.scene, "sw").whichChoice, 7);
  auto& f = def<x3d::BooleanFilter>(l->parsed.scene, "f");
  EXPECT_TRUE(f.inputTrue);
  EXPECT_FALSE(f.inputNegate);
}

// A looping 1 s clock's cycleTime flips a toggle and steps a sequencer by next: their values
// count the cycles begun, which only stepping from 0 can know.
TEST(EventUtilities, AToggleAndASequencerCountTheCyclesBegun) {
  auto l = load("<TimeSensor DEF='clock' cycleInterval='1' loop='true'/><BooleanTrigger DEF='bt'/>"
                "<BooleanToggle DEF='toggle'/><IntegerSequencer DEF='counter' key='0 0.5 1' keyValue='0 1 2'/>"
                "<ROUTE fromNode='clock' fromField='cycleTime' toNode='bt' toField='set_triggerTime'/>"
                "<ROUTE fromNode='bt' fromField='triggerTrue' toNode='toggle' toField='set_boolean'/>"
                "<ROUTE fromNode='bt' fromField='triggerTrue' toNode='counter' toField='next'/>");
  ASSERT_TRUE(l->animation.stepped);
  EXPECT_NE(l->animation.steppedBecause.find("a ROUTE into BooleanToggle (events.x3d:"), std::string::npos)
      << l->animation.steppedBecause;
  auto& toggle = def<x3d::BooleanToggle>(l->parsed.scene, "toggle");
  auto& counter = def<x3d::IntegerSequencer>(l->parsed.scene, "counter");
  // Cycles begin at 0, 1, 2...; at exactly 4 the fourth cycle ends (fraction 1) and the fifth
  // has not begun.
  for (auto [t, cycles] : {std::pair{0.0, 1}, {0.5, 1}, {1.01, 2}, {2.5, 3}, {4.0, 4}, {7.3, 8}}) {
    SCOPED_TRACE(t);
    animate(l->animation, t);
    EXPECT_EQ(toggle.toggle, cycles % 2 == 1);
    EXPECT_EQ(counter.value_changed, (cycles - 1) % 3);
  }
  animate(l->animation, 0.5);  // back in time: from the start again
  EXPECT_TRUE(toggle.toggle);
  EXPECT_EQ(counter.value_changed, 0);
}

// When the first clock stops, BooleanFilter's inputFalse fires a TimeTrigger, whose time starts
// the second clock (8.4.1: startTime set while inactive, in the present).
TEST(EventUtilities, ATimeTriggerStartsAClockWhenAnotherStops) {
  auto m = load("<TimeSensor DEF='first' cycleInterval='1.5'/><BooleanFilter DEF='f'/><TimeTrigger DEF='stamp'/>"
                "<TimeSensor DEF='second' cycleInterval='2' startTime='-10'/>"
                "<Transform DEF='moved'/><PositionInterpolator DEF='p' key='0 1' keyValue='0 0 0  2 0 0'/>"
                "<ROUTE fromNode='first' fromField='isActive' toNode='f' toField='set_boolean'/>"
                "<ROUTE fromNode='f' fromField='inputFalse' toNode='stamp' toField='set_boolean'/>"
                "<ROUTE fromNode='stamp' fromField='triggerTime' toNode='second' toField='startTime'/>"
                "<ROUTE fromNode='second' fromField='fraction_changed' toNode='p' toField='set_fraction'/>"
                "<ROUTE fromNode='p' fromField='value_changed' toNode='moved' toField='translation'/>");
  ASSERT_TRUE(m->animation.stepped);
  auto& stamp = def<x3d::TimeTrigger>(m->parsed.scene, "stamp");
  auto& second = def<x3d::TimeSensor>(m->parsed.scene, "second");
  auto& moved = def<x3d::Transform>(m->parsed.scene, "moved");
  animate(m->animation, 1.0);
  EXPECT_EQ(second.startTime, -10.0);
  // The second clock's run ended before the world began: it sent nothing.
  EXPECT_FLOAT_EQ(moved.translation.x, 0.0f);
  EXPECT_FALSE(second.isActive);
  animate(m->animation, 2.5);
  EXPECT_NEAR(stamp.triggerTime, 1.5, 1e-9);
  EXPECT_NEAR(second.startTime, 1.5, 1e-9);
  EXPECT_NEAR(moved.translation.x, 1.0f, 1e-5f);  // half way: (2.5 - 1.5) / 2
  EXPECT_TRUE(second.isActive);
  animate(m->animation, 4.0);
  EXPECT_FALSE(second.isActive);
  EXPECT_FLOAT_EQ(moved.translation.x, 2.0f);
}

// A clock started by an event of a timestamp's cascade starts at that timestamp, wherever it
// stands in the file: here the started clock comes first, as an Inline's glTF timers come
// before the wrapper's clock that sets their loop TRUE at time 0.
TEST(EventUtilities, AClockStartedInACascadeStartsAtThatTimestampWhereverItStands) {
  auto l = load("<TimeSensor DEF='timer' cycleInterval='2' startTime='-2' stopTime='-2'/>"
                "<Transform DEF='moved'/><PositionInterpolator DEF='p' key='0 1' keyValue='5 0 0  7 0 0'/>"
                "<TimeSensor DEF='driver' loop='true'/><BooleanTrigger DEF='start'/>"
                "<ROUTE fromNode='driver' fromField='time' toNode='start' toField='set_triggerTime'/>"
                "<ROUTE fromNode='start' fromField='triggerTrue' toNode='timer' toField='set_loop'/>"
                "<ROUTE fromNode='timer' fromField='fraction_changed' toNode='p' toField='set_fraction'/>"
                "<ROUTE fromNode='p' fromField='value_changed' toNode='moved' toField='translation'/>");
  ASSERT_TRUE(l->animation.stepped);
  auto& timer = def<x3d::TimeSensor>(l->parsed.scene, "timer");
  auto& moved = def<x3d::Transform>(l->parsed.scene, "moved");
  animate(l->animation, 0.0);
  EXPECT_TRUE(timer.loop);
  EXPECT_TRUE(timer.isActive);
  EXPECT_FLOAT_EQ(moved.translation.x, 5.0f);  // the first key, not the Transform's own 0
  animate(l->animation, 1.0);
  EXPECT_NEAR(moved.translation.x, 6.0f, 1e-4f);
}

// 8.4.1 while active: a new startTime waits, enabled FALSE stops the run where it is.
TEST(EventUtilities, AnActiveClockIgnoresANewStartTimeAndStopsWhenDisabled) {
  auto l = load("<TimeSensor DEF='driver' cycleInterval='1' loop='true'/><TimeTrigger DEF='stamp'/>"
                "<TimeSensor DEF='clock' cycleInterval='10'/>"
                "<Transform DEF='moved'/><PositionInterpolator DEF='p' key='0 1' keyValue='0 0 0  10 0 0'/>"
                "<BooleanTrigger DEF='bt'/>"
                "<ROUTE fromNode='driver' fromField='cycleTime' toNode='bt' toField='set_triggerTime'/>"
                "<ROUTE fromNode='bt' fromField='triggerTrue' toNode='stamp' toField='set_boolean'/>"
                "<ROUTE fromNode='stamp' fromField='triggerTime' toNode='clock' toField='startTime'/>"
                "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='p' toField='set_fraction'/>"
                "<ROUTE fromNode='p' fromField='value_changed' toNode='moved' toField='translation'/>");
  ASSERT_TRUE(l->animation.stepped);
  auto& moved = def<x3d::Transform>(l->parsed.scene, "moved");
  auto& clock = def<x3d::TimeSensor>(l->parsed.scene, "clock");
  // cycleTime events at 1, 2, 3... set startTime again and again: the run from 0 goes on.
  animate(l->animation, 3.5);
  EXPECT_TRUE(clock.isActive);
  EXPECT_NEAR(moved.translation.x, 3.5f, 1e-4f);
  clock.enabled = false;
  animate(l->animation, 3.6);
  EXPECT_FALSE(clock.isActive);
  EXPECT_NEAR(moved.translation.x, 3.5f, 1e-4f);
}

TEST(EventUtilities, MfBoolIsReadAndABadValueIsAWarning) {
  auto r = x3d::parseString(wrap("<BooleanSequencer DEF='b' key='0 0.5 1' keyValue='true FALSE TRUE'/>"
                                 "<BooleanSequencer DEF='bad' keyValue='true maybe'/>"),
                            "b.x3d");
  EXPECT_EQ(def<x3d::BooleanSequencer>(r.scene, "b").keyValue, (std::vector<int32_t>{1, 0, 1}));
  EXPECT_TRUE(def<x3d::BooleanSequencer>(r.scene, "bad").keyValue.empty());
  EXPECT_NE(all(r.diagnostics).find("field 'keyValue' of <BooleanSequencer>: expected TRUE or FALSE, got 'maybe'"),
            std::string::npos)
      << all(r.diagnostics);
}

// --- Followers ------------------------------------------------------------------------------

// One filter (order 1) from 0 towards 1: exactly 1 - exp(-t / tau) at every time, steps or not.
TEST(Followers, AFirstOrderDamperIsTheExponentialOfItsTau) {
  auto l = load("<ScalarDamper DEF='d' order='1' tau='0.5' initialValue='0' initialDestination='1'/>"
                "<Transform DEF='t'/><ScalarInterpolator DEF='unused' key='0 1' keyValue='0 1'/>"
                "<TimeSensor DEF='clock' loop='true'/>"
                "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='unused' toField='set_fraction'/>");
  ASSERT_TRUE(l->animation.stepped);
  EXPECT_NE(l->animation.steppedBecause.find("a follower <ScalarDamper>"), std::string::npos);
  auto& d = def<x3d::ScalarDamper>(l->parsed.scene, "d");
  for (double t : {0.0, 0.25, 0.51, 1.0, 2.0}) {
    SCOPED_TRACE(t);
    animate(l->animation, t);
    EXPECT_NEAR(d.value_changed, 1.0 - std::exp(-t / 0.5), 1e-5);
    EXPECT_EQ(d.isActive, t < 5.0);
  }
  animate(l->animation, 8.0);  // within the tolerance (1e-4): it rests there
  EXPECT_FALSE(d.isActive);
  EXPECT_NEAR(d.value_changed, 1.0f, 1e-4f);
}

// A chaser eases in by half a cosine over its duration and arrives exactly; a colour damper
// goes the short way round the hue circle (red to blue through magenta, never green).
TEST(Followers, AChaserArrivesAfterItsDurationAndColoursTurnTheShortWay) {
  auto l = load("<ScalarChaser DEF='c' duration='1' initialValue='0' initialDestination='1'/>"
                "<ColorDamper DEF='tint' order='2' tau='0.5' initialValue='1 0 0' initialDestination='0 0 1'/>"
                "<Shape><Appearance><Material DEF='m'/></Appearance><Box/></Shape><TimeSensor DEF='clock' loop='true'/>"
                "<ROUTE fromNode='tint' fromField='value_changed' toNode='m' toField='diffuseColor'/>");
  auto& c = def<x3d::ScalarChaser>(l->parsed.scene, "c");
  auto& m = def<x3d::Material>(l->parsed.scene, "m");
  animate(l->animation, 0.25);
  EXPECT_NEAR(c.value_changed, 0.5 - 0.5 * std::cos(0.25 * M_PI), 0.02);
  animate(l->animation, 0.5);
  EXPECT_NEAR(c.value_changed, 0.5f, 0.02f);
  EXPECT_TRUE(c.isActive);
  EXPECT_GT(m.diffuseColor.r, 0.2f);
  EXPECT_GT(m.diffuseColor.b, 0.2f);
  EXPECT_LT(m.diffuseColor.g, 0.01f);
  animate(l->animation, 1.1);
  EXPECT_FLOAT_EQ(c.value_changed, 1.0f);
  EXPECT_FALSE(c.isActive);
}

// set_destination starts a follower again; set_value jumps it there at once.
TEST(Followers, SetDestinationAndSetValueComeThroughRoutes) {
  auto l = load("<TimeSensor DEF='clock' cycleInterval='2' loop='true'/>"
                "<PositionInterpolator DEF='places' key='0 0.5 0.5 1' keyValue='0 0 0  0 0 0  4 0 0  4 0 0'/>"
                "<PositionDamper DEF='d' order='1' tau='0.1'/><PositionChaser DEF='c' duration='0.5'/>"
                "<ROUTE fromNode='clock' fromField='fraction_changed' toNode='places' toField='set_fraction'/>"
                "<ROUTE fromNode='places' fromField='value_changed' toNode='d' toField='set_destination'/>"
                "<ROUTE fromNode='places' fromField='value_changed' toNode='c' toField='set_value'/>");
  auto& d = def<x3d::PositionDamper>(l->parsed.scene, "d");
  auto& c = def<x3d::PositionChaser>(l->parsed.scene, "c");
  animate(l->animation, 0.9);
  EXPECT_FLOAT_EQ(d.value_changed.x, 0.0f);
  EXPECT_FLOAT_EQ(c.value_changed.x, 0.0f);
  animate(l->animation, 1.5);  // the destination jumped to 4 at 1 s
  EXPECT_NEAR(d.value_changed.x, 4.0f * (1.0f - std::exp(-0.5f / 0.1f)), 1e-3f);
  EXPECT_FLOAT_EQ(c.value_changed.x, 4.0f);
}

// --- The stepped runtime --------------------------------------------------------------------

// The same scene, time and step give the same state, whichever times were asked for before
// (the steps are the multiples of the step, plus one timestamp at the time asked).
TEST(TimeSensor, ARunThatEndedByItselfEndsAtFractionOneWhateverTheRounding) {
  x3d::TimeSensor s;
  s.cycleInterval = 0.2;
  s.startTime = 44.0 / 60.0;  // (0.9333... - 0.7333...) / 0.2 is 1 + 2e-16
  std::optional<TimeSensorState> state = timeSensorAt(s, 1.0);
  ASSERT_TRUE(state);
  EXPECT_FALSE(state->isActive);
  EXPECT_EQ(state->fraction, 1.0f);
  EXPECT_DOUBLE_EQ(state->cycleTime, s.startTime);
}

TEST(Stepping, TheStateAtATimeDoesNotDependOnTheTimesAskedBefore) {
  for (const char* scene : {"event_latch.x3d", "followers.x3d"})
  for (double t : {0.0, 1.0 / 60.0, 0.5, 1.5, 2.51, 3.3333, 9.87}) {
    SCOPED_TRACE(std::string(scene) + " at " + std::to_string(t));
    const std::filesystem::path latch = std::filesystem::path(VKX3D_SOURCE_DIR "/scenes") / scene;
    auto fresh = loadFile(latch);
    ASSERT_TRUE(fresh->animation.stepped);
    animate(fresh->animation, t);
    auto visited = loadFile(latch);
    for (double before : {0.123, 3.0, 2.0 + 1.0 / 120.0, 12.5, 0.4}) animate(visited->animation, before);
    animate(visited->animation, t);
    EXPECT_TRUE(state(fresh->animation) == state(visited->animation));
  }
}

TEST(Stepping, AShorterStepRunsMoreTimestampsAndAHugeTimeIsCappedWithAWarning) {
  auto l = loadFile(VKX3D_SOURCE_DIR "/scenes/event_latch.x3d");
  EXPECT_EQ(animate(l->animation, 2.0).steps, 121u);  // 0, 1/60, ... 2
  l->animation.step = 0.5;
  EXPECT_EQ(animate(l->animation, 2.2).steps, 6u);  // 0, 0.5, ... 2, then 2.2
  AnimateResult huge = animate(l->animation, 1e9);
  EXPECT_EQ(huge.steps, size_t(kMaxSteps) + 1);
  EXPECT_NE(huge.warning.find("stepped in 2000000 steps of 500.000000 s instead"), std::string::npos) << huge.warning;
  EXPECT_FALSE(animate(l->animation, std::nan("")).warning.empty());
}

// Without state, stepping from 0 and the closed form give the same values at every time, on
// every animated scene of scenes/ and the course's.
TEST(Stepping, AgreesWithTheClosedFormOnEveryStatelessScene) {
  std::vector<std::filesystem::path> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(VKX3D_SOURCE_DIR "/scenes"))
    if (entry.path().extension() == ".x3d") scenes.push_back(entry.path());
  for (const char* course : {"onda.x3d", "piramide.x3d", "avatar_animado.x3d", "girando.x3d", "danca.x3d", "voltas.x3d"})
    scenes.push_back(testing_support::sceneFile(course));
  int compared = 0;
  for (const std::filesystem::path& path : scenes) {
    SCOPED_TRACE(path.string());
    auto closed = loadFile(path);
    if (!closed->animation.animates()) continue;
    if (closed->animation.stepped) {
      EXPECT_TRUE(path.filename() == "event_latch.x3d" || path.filename() == "followers.x3d" ||
                  path.filename() == "script_basics.x3d" || path.filename() == "environment_sensors.x3d" ||
                  path.filename() == "drag_sensors.x3d" || path.filename() == "key_sensors.x3d")
          << closed->animation.steppedBecause;
      continue;
    }
    auto stepped = loadFile(path);
    stepped->animation.stepped = true;
    for (double t : {0.0, 0.37, 1.0, 2.75, 4.0, 6.1, 13.02}) {
      SCOPED_TRACE(t);
      animate(closed->animation, t);
      animate(stepped->animation, t);
      EXPECT_TRUE(state(closed->animation) == state(stepped->animation));
    }
    ++compared;
  }
  EXPECT_GE(compared, 8) << "interpolators, animated_view, lighting_showcase, event_utilities and the course's";
}

// A follower moves with no TimeSensor in the scene: the world's time is enough.
TEST(Followers, MoveWithoutATimeSensor) {
  auto l = load("<PositionChaser DEF='c' duration='1' initialDestination='2 0 0'/><Transform DEF='t'/>"
                "<ROUTE fromNode='c' fromField='value_changed' toNode='t' toField='translation'/>");
  EXPECT_TRUE(l->animation.animates());
  auto& t = def<x3d::Transform>(l->parsed.scene, "t");
  EXPECT_FALSE(animate(l->animation, 0.5).changed.empty());
  EXPECT_NEAR(t.translation.x, 1.0f, 0.05f);
  animate(l->animation, 1.5);
  EXPECT_FLOAT_EQ(t.translation.x, 2.0f);
}

// A follower too big to step at every timestamp jumps to its destination, and says so.
TEST(Followers, OneTooBigToFollowJumpsWithAWarning) {
  std::string points;
  for (int i = 0; i < 6000; ++i) points += "0 0 0 ";
  std::string there;
  for (int i = 0; i < 6000; ++i) there += "1 2 3 ";
  auto r = x3d::parseString(wrap("<CoordinateChaser DEF='c' initialValue='" + points + "' initialDestination='" +
                                 there + "'/>"),
                            "big.x3d");
  x3d::Diagnostics d;
  Animation a = prepareAnimation(r.scene, d);
  EXPECT_NE(all(d).find("<CoordinateChaser> follows 18000 numbers in 60 buffers, more than 1000000 in all: "
                        "it jumps to each destination at once"),
            std::string::npos)
      << all(d);
  animate(a, 0.1);
  auto& c = def<x3d::CoordinateChaser>(r.scene, "c");
  ASSERT_EQ(c.value_changed.size(), 6000u);
  EXPECT_EQ(c.value_changed[5999], glm::vec3(1, 2, 3));
  EXPECT_FALSE(c.isActive);
}
