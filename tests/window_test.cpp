// The preview window under Xvfb, through the real binary: scripted runs against the offscreen
// render, resize and reload without validation messages, idle CPU time, navigation.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "gpu/script.h"
#include "gpu/window_input.h"
#include "image/compare.h"
#include "image/png.h"
#include "conformance_limits.h"
#include "test_support.h"

using namespace testing_support;

namespace {

// stdout and stderr
CommandResult run(const std::string& command) { return runCommand(command + " 2>&1"); }

// The window under a fresh X server, on lavapipe, with validation (any message: exit 3).
CommandResult window(const std::string& args) {
  return run("xvfb-run -a " + std::string(VKX3D_BINARY) + " --validation --device llvmpipe " + args);
}

std::filesystem::path tempDir() { return testTempDir("vkx3d_window_test"); }

std::string writeFile(const std::string& name, const std::string& text) {
  auto path = (tempDir() / name).string();
  std::ofstream(path) << text;
  return path;
}

// Lit, smooth and faceted surfaces, an edge against the background: what MSAA and the
// lighting both show.
const std::string kScene = R"(<X3D><Scene>
<Viewpoint position='0 1 8' orientation='1 0 0 -0.12'/>
<Viewpoint position='8 0 0' orientation='0 1 0 1.5708'/>
<Background skyColor='0.2 0.3 0.4'/>
<Transform translation='-1.3 0 0' rotation='1 1 0 0.6'>
  <Shape><Appearance><Material diffuseColor='0.9 0.3 0.2' specularColor='1 1 1'/></Appearance><Box/></Shape>
</Transform>
<Transform translation='1.3 0 0'>
  <Shape><Appearance><Material diffuseColor='0.2 0.6 0.9' specularColor='0.5 0.5 0.5'/></Appearance><Sphere/></Shape>
</Transform>
</Scene></X3D>)";

std::vector<double> cpuTimes(const std::string& output) {
  std::regex cpu("vkx3d: cpu ([0-9.]+) s");
  std::vector<double> times;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), cpu); it != std::sregex_iterator(); ++it)
    times.push_back(std::stod((*it)[1]));
  return times;
}

// The box's touchTime starts a 0.2-second clock that turns it from red to green.
const char* kTouchScene = R"(<X3D><Scene><Viewpoint position='0 0 8'/>
<Group><TouchSensor DEF='touch'/>
  <Shape><Appearance><Material DEF='m' emissiveColor='1 0 0' diffuseColor='0 0 0'/></Appearance><Box size='3 3 3'/></Shape>
</Group>
<TimeSensor DEF='clock' cycleInterval='0.2' startTime='-10'/>
<ColorInterpolator DEF='turn' key='0 1' keyValue='1 0 0  0 1 0'/>
<ROUTE fromNode='touch' fromField='touchTime' toNode='clock' toField='startTime'/>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='turn' toField='set_fraction'/>
<ROUTE fromNode='turn' fromField='value_changed' toNode='m' toField='emissiveColor'/>
</Scene></X3D>)";

#define REQUIRE_XVFB()                                                  \
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)         \
  SKIP_OR_FAIL("xvfb-run not installed (Debian: xvfb)")

}  // namespace

TEST(Window, ScriptedScreenshotMatchesTheOffscreenRender) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("scene.x3d", kScene);
  auto shot = tempDir() / "window.png", offscreen = tempDir() / "offscreen.png";
  CommandResult w = window("--width 160 --height 120 --frames 3 --screenshot " + shot.string() + " " + scene);
  ASSERT_EQ(w.exitCode, 0) << w.output;
  EXPECT_EQ(w.output.find("vulkan"), std::string::npos) << "no validation messages: " << w.output;
  // lavapipe's X11 swapchain allows TRANSFER_SRC: the picture is read from the swapchain image,
  // after the blit that flips the rows and swizzles to BGRA.
  EXPECT_NE(w.output.find("(the presented image)"), std::string::npos) << w.output;
  CommandResult o = run(std::string(VKX3D_BINARY) + " --offscreen --device llvmpipe --width 160 --height 120 " +
                        scene + " " + offscreen.string());
  ASSERT_EQ(o.exitCode, 0) << o.output;
  auto a = image::readPng(shot.string()), b = image::readPng(offscreen.string());
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->width, 160u);
  ASSERT_EQ(a->height, 120u);
  image::Difference d = image::compare(*a, *b);
  std::printf("window vs offscreen: MAE %.4f, share over 16 %.4f%%, bias %.4f\n", d.meanAbsoluteError,
              d.shareOver * 100, d.maxAbsBias());
  EXPECT_LE(d.meanAbsoluteError, 1.0);
  EXPECT_LE(d.shareOver, 0.01);
  EXPECT_LE(d.maxAbsBias(), 0.5);
}

TEST(Window, ResizeAndReloadGiveNoValidationMessage) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("scene.x3d", kScene);
  auto shot = tempDir() / "resized.png";
  CommandResult w = window("--width 160 --height 120 --frames 8 --script 'resize 200 150; key 1; reload; "
                           "rotate 20 10; key m; key pagedown; key home' --screenshot " +
                           shot.string() + " " + scene);
  ASSERT_EQ(w.exitCode, 0) << w.output;
  EXPECT_EQ(w.output.find("vulkan"), std::string::npos) << "no validation messages: " << w.output;
  EXPECT_NE(w.output.find("reloaded"), std::string::npos) << w.output;
  auto a = image::readPng(shot.string());
  ASSERT_TRUE(a);
  EXPECT_EQ(a->width, 200u) << "the swapchain and target follow the window";
  EXPECT_EQ(a->height, 150u);
}

TEST(Window, AFailedReloadKeepsTheLastGoodScene) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("scene.x3d", kScene);
  auto before = tempDir() / "before.png", after = tempDir() / "after.png";
  CommandResult good = window("--width 80 --height 60 --frames 2 --screenshot " + before.string() + " " + scene);
  ASSERT_EQ(good.exitCode, 0) << good.output;
  // Break the file 1.5 s into the run (well after it was read): the watch (or the scripted reload) reads it.
  std::string command = "(sleep 1.5; echo '<X3D><Scene><Shape>' > " + scene + ") & xvfb-run -a " +
                        std::string(VKX3D_BINARY) + " --validation --device llvmpipe --width 80 --height 60 " +
                        "--frames 2 --script 'wait 3; reload' --screenshot " + after.string() + " " + scene;
  CommandResult w = run(command);
  ASSERT_EQ(w.exitCode, 0) << w.output;
  EXPECT_NE(w.output.find("the last good scene stays"), std::string::npos) << w.output;
  auto a = image::readPng(before.string()), b = image::readPng(after.string());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->rgb, b->rgb);
}

// A reload loads the file with the command line's limits: a scene grown past --max-triangles
// is refused and the last good one stays.
TEST(Window, AReloadKeepsMaxTriangles) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("limited.x3d", "<X3D><Scene><Shape><Box/></Shape></Scene></X3D>");
  std::string command = "(sleep 1.5; echo '<X3D><Scene><Shape><Sphere/></Shape></Scene></X3D>' > " + scene +
                        ") & xvfb-run -a " + std::string(VKX3D_BINARY) +
                        " --validation --device llvmpipe --width 80 --height 60 --max-triangles 100 "
                        "--frames 2 --script 'wait 3; reload' " + scene;
  CommandResult w = run(command);
  ASSERT_EQ(w.exitCode, 0) << w.output;
  EXPECT_NE(w.output.find("--max-triangles"), std::string::npos) << w.output;
  EXPECT_NE(w.output.find("the last good scene stays"), std::string::npos) << w.output;
}

TEST(Window, AFileSavedByRenamingIsReloadedKeepingTheCamera) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("scene.x3d", kScene);
  std::string edited = writeFile("edited.x3d", std::regex_replace(kScene, std::regex("0.9 0.3 0.2"), "0.2 0.9 0.2"));
  auto expected = tempDir() / "expected.png", after = tempDir() / "after.png";
  CommandResult e = window("-w 80 -h 60 --frames 1 --script 'rotate 30 0' --screenshot " + expected.string() +
                           " " + edited);
  ASSERT_EQ(e.exitCode, 0) << e.output;
  // No scripted reload: only the file watch can see the rename, 1.5 s into the run.
  std::string command = "(sleep 1.5; mv " + edited + " " + scene + ") & xvfb-run -a " +
                        std::string(VKX3D_BINARY) + " --validation --device llvmpipe -w 80 -h 60 " +
                        "--frames 1 --script 'rotate 30 0; wait 3' --screenshot " + after.string() + " " + scene;
  CommandResult w = run(command);
  ASSERT_EQ(w.exitCode, 0) << w.output;
  EXPECT_NE(w.output.find("reloaded"), std::string::npos) << w.output;
  auto a = image::readPng(expected.string()), b = image::readPng(after.string());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->rgb, b->rgb) << "the edited scene, seen from the rotated camera";
}

TEST(Window, AStillSceneIdlesWithoutCpu) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("scene.x3d", kScene);
  // The first frame (and its pipeline compilation) is drawn before the first `cpu`; the file
  // watch stays on, as in a user's window.
  CommandResult w = window("--width 160 --height 120 --frames 1 --script 'wait 0.5; cpu; wait 3; cpu' " + scene);
  ASSERT_EQ(w.exitCode, 0) << w.output;
  std::vector<double> times = cpuTimes(w.output);
  ASSERT_EQ(times.size(), 2u) << w.output;
  double idle = times[1] - times[0];
  std::printf("CPU time over 3 s open and still: %.3f s\n", idle);
  EXPECT_LT(idle, 0.3);
}

// A box that moves from x = -2 to x = 2 over 2 seconds, then back (loop).
const std::string kMovingScene = R"(<X3D><Scene>
<TimeSensor DEF='clock' cycleInterval='2' loop='true'/>
<PositionInterpolator DEF='move' key='0 0.5 1' keyValue='-2 0 0  2 0 0  -2 0 0'/>
<Transform DEF='box'><Shape><Appearance><Material/></Appearance><Box/></Shape></Transform>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>
<ROUTE fromNode='move' fromField='value_changed' toNode='box' toField='translation'/>
</Scene></X3D>)";

TEST(Window, AnAnimationPlaysAndAPausedOneIdles) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("moving.x3d", kMovingScene);
  auto a = tempDir() / "a.png", b = tempDir() / "b.png";
  // Playing: half a second later the box is elsewhere.
  CommandResult first = window("-w 80 -h 60 --frames 1 --script 'key space' --screenshot " + a.string() + " " + scene);
  CommandResult later = window("-w 80 -h 60 --frames 1 --script 'wait 0.5; key space' --screenshot " + b.string() + " " + scene);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  ASSERT_EQ(later.exitCode, 0) << later.output;
  auto x = image::readPng(a.string()), y = image::readPng(b.string());
  ASSERT_TRUE(x && y);
  EXPECT_GT(image::compare(*x, *y).meanAbsoluteError, 1.0) << "the animation moved the box";
  // Paused (Space): the window sleeps like a still one.
  CommandResult paused = window("-w 80 -h 60 --frames 1 --script 'key space; wait 0.5; cpu; wait 2; cpu' " + scene);
  ASSERT_EQ(paused.exitCode, 0) << paused.output;
  std::vector<double> times = cpuTimes(paused.output);
  ASSERT_EQ(times.size(), 2u) << paused.output;
  EXPECT_LT(times[1] - times[0], 0.2);
}

TEST(Window, ARotationChangesThePicture) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("scene.x3d", kScene);
  auto still = tempDir() / "still.png", turned = tempDir() / "turned.png";
  CommandResult a = window("-w 120 -h 90 --frames 2 --screenshot " + still.string() + " " + scene);
  CommandResult b = window("-w 120 -h 90 --frames 2 --script 'rotate 40 0' --screenshot " + turned.string() + " " + scene);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  auto x = image::readPng(still.string()), y = image::readPng(turned.string());
  ASSERT_TRUE(x && y);
  EXPECT_GT(image::compare(*x, *y).meanAbsoluteError, 2.0);
}

TEST(Window, AnLodFollowsTheNavigatedCamera) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  // A red box within 10 units of the LOD's centre, a green sphere beyond; the camera starts at 8.
  std::string scene = writeFile("lod.x3d", R"(<X3D><Scene><Viewpoint position='0 0 8'/>
<LOD range='10'>
  <Shape><Appearance><Material emissiveColor='1 0 0' diffuseColor='0 0 0'/></Appearance><Box size='4 4 4'/></Shape>
  <Shape><Appearance><Material emissiveColor='0 1 0' diffuseColor='0 0 0'/></Appearance><Sphere radius='2'/></Shape>
</LOD></Scene></X3D>)");
  auto near = tempDir() / "near.png", far = tempDir() / "far.png";
  CommandResult a = window("-w 80 -h 60 --frames 2 --screenshot " + near.string() + " " + scene);
  CommandResult b = window("-w 80 -h 60 --frames 2 --script 'zoom -10' --screenshot " + far.string() + " " + scene);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  auto x = image::readPng(near.string()), y = image::readPng(far.string());
  ASSERT_TRUE(x && y);
  EXPECT_EQ(pixelAt(*x, 40, 30), glm::ivec3(255, 0, 0));
  EXPECT_EQ(pixelAt(*y, 40, 30), glm::ivec3(0, 255, 0)) << "16 units away: the far level";
}

TEST(Window, AProximitySensorSeesTheNavigatedCamera) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  // The viewer starts in the sensor's box, so the cylinder shows its green side; zoomed out of
  // the box, the sensor's isActive FALSE hides the side (its caps are edge-on).
  std::string scene = writeFile("proximity.x3d", R"(<X3D><Scene><Viewpoint position='0 0 8'/>
<ProximitySensor DEF='near' center='0 0 8' size='4 4 4'/>
<Shape><Appearance><Material emissiveColor='0 1 0' diffuseColor='0 0 0'/></Appearance>
  <Cylinder DEF='c' radius='2' height='4' side='false'/></Shape>
<ROUTE fromNode='near' fromField='isActive' toNode='c' toField='side'/>
</Scene></X3D>)");
  auto inside = tempDir() / "inside.png", outside = tempDir() / "outside.png";
  CommandResult a = window("-w 80 -h 60 --frames 4 --screenshot " + inside.string() + " " + scene);
  CommandResult b = window("-w 80 -h 60 --frames 4 --script 'zoom -10' --screenshot " + outside.string() + " " + scene);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  auto x = image::readPng(inside.string()), y = image::readPng(outside.string());
  ASSERT_TRUE(x && y);
  EXPECT_EQ(pixelAt(*x, 40, 30), glm::ivec3(0, 255, 0));
  EXPECT_EQ(pixelAt(*y, 40, 30), glm::ivec3(0, 0, 0)) << "out of the box: isActive FALSE";
}

TEST(Window, AScriptedClickTouchesATouchSensor) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("touch.x3d", kTouchScene);
  auto clicked = tempDir() / "clicked.png", missed = tempDir() / "missed.png";
  CommandResult a = window("-w 80 -h 60 --frames 2 --script 'click 40 30; wait 1' --screenshot " + clicked.string() + " " + scene);
  CommandResult b = window("-w 80 -h 60 --frames 2 --script 'click 2 2; wait 1' --screenshot " + missed.string() + " " + scene);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  auto x = image::readPng(clicked.string()), y = image::readPng(missed.string());
  ASSERT_TRUE(x && y);
  EXPECT_EQ(pixelAt(*x, 40, 30), glm::ivec3(0, 255, 0)) << "clicked: the clock ran";
  EXPECT_EQ(pixelAt(*y, 40, 30), glm::ivec3(255, 0, 0)) << "a click beside the box touches nothing";
}

// scenes/drag_sensors.x3d at 320x240: the red box's PlaneSensor and the green box's
// SphereSensor take a drag that starts on them; a drag that starts on nothing turns the camera.
TEST(Window, ScriptedDragsMoveTheDragSensorsShapesAndElsewhereTurnTheCamera) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  const std::string scene = VKX3D_SOURCE_DIR "/scenes/drag_sensors.x3d";
  auto still = tempDir() / "drag_still.png", dragged = tempDir() / "dragged.png", turned = tempDir() / "drag_turned.png";
  CommandResult a = window("-w 320 -h 240 --frames 2 --screenshot " + still.string() + " " + scene);
  CommandResult b = window("-w 320 -h 240 --frames 2 --script 'drag 87 48 150 48; drag 116 149 146 149; wait 1' "
                           "--screenshot " + dragged.string() + " " + scene);
  CommandResult c = window("-w 320 -h 240 --frames 2 --script 'drag 20 220 60 220; wait 0.2' --screenshot " +
                           turned.string() + " " + scene);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  ASSERT_EQ(c.exitCode, 0) << c.output;
  auto x = image::readPng(still.string()), y = image::readPng(dragged.string()), z = image::readPng(turned.string());
  ASSERT_TRUE(x && y && z);
  const glm::ivec3 red(255, 0, 0), yellow(255, 255, 0), green(0, 255, 0), black(0, 0, 0);
  EXPECT_EQ(pixelAt(*x, 87, 48), red);
  EXPECT_EQ(pixelAt(*x, 147, 48), black);
  EXPECT_EQ(pixelAt(*x, 116, 149), yellow) << "the green box's nose faces the viewer";
  EXPECT_EQ(pixelAt(*y, 87, 48), black) << "the red box slid away...";
  EXPECT_EQ(pixelAt(*y, 147, 48), red) << "...63 pixels to the right";
  EXPECT_EQ(pixelAt(*y, 116, 149), green) << "the nose turned to the right";
  EXPECT_EQ(pixelAt(*y, 230, 150), pixelAt(*x, 230, 150)) << "the camera stayed: the dial is where it was";
  EXPECT_NE(pixelAt(*z, 230, 150), pixelAt(*x, 230, 150)) << "a drag from nothing turned the camera";
}

// The scenes that only input changes, against X_ITE given the same input
// (tests/refs/xite/make_event_refs.sh): the window's screenshot after the script, held to the
// conformance limits (conformance_limits.h: 3x what each case measured, below the global ones).
TEST(Window, DraggedTypedAndClickedScenesMatchXiteAfterTheSameInput) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  struct InputCase {
    const char* scene;
    const char* reference;  // under tests/refs/xite
    const char* shading;
    int width, height;
    const char* script;
    double mae, sharePercent, bias;  // measured on lavapipe when the line was last edited
  };
  const char* drags = "drag 87 48 150 48; drag 116 149 146 149; drag 200 147 250 147; wait 0.5";
  const char* typing = "type hello; key enter; type ok; wait 0.5";
  const InputCase cases[] = {
      {"drag_sensors", "drag_sensors-input.png", "phong", 320, 240, drags, 0.100, 0.358, 0.054},
      {"drag_sensors", "drag_sensors-input-flat.png", "flat", 320, 240, drags, 0.111, 0.358, 0.056},
      {"key_sensors", "key_sensors-input.png", "phong", 400, 300, typing, 0.061, 0.112, 0.002},
      {"key_sensors", "key_sensors-input-flat.png", "flat", 400, 300, typing, 0.061, 0.112, 0.002},
      {"anchor", "anchor_side-input.png", "phong", 320, 240, "click 225 120; wait 0.5", 0.073, 0.216, 0.000},
      {"anchor", "anchor_side-input-flat.png", "flat", 320, 240, "click 225 120; wait 0.5", 0.073, 0.216, 0.000},
      {"anchor", "anchor_linked-input.png", "phong", 320, 240, "click 100 130; wait 0.5", 0.034, 0.111, 0.242},
      {"anchor", "anchor_linked-input-flat.png", "flat", 320, 240, "click 100 130; wait 0.5", 0.034, 0.111, 0.242},
  };
  const Limits global{kMaxMae, kMaxShareRound, kMaxBias};  // round: the dial; text: the same DejaVu
  for (const InputCase& c : cases) {
    SCOPED_TRACE(c.reference);
    auto shot = tempDir() / (std::string("input-") + c.reference);
    CommandResult r = window("--shading " + std::string(c.shading) + " -w " + std::to_string(c.width) + " -h " +
                             std::to_string(c.height) + " --frames 2 --script '" + c.script + "' --screenshot " +
                             shot.string() + " " VKX3D_SOURCE_DIR "/scenes/" + c.scene + ".x3d");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto actual = image::readPng(shot.string());
    auto expected = image::readPng(VKX3D_SOURCE_DIR "/tests/refs/xite/" + std::string(c.reference));
    ASSERT_TRUE(actual && expected);
    EXPECT_EQ(imageOverLimits(*actual, *expected, caseLimits(global, c.mae, c.sharePercent, c.bias),
                              std::string("input-") + c.reference),
              "");
  }
}

// Typing for a StringSensor: its isActive shows the green cylinder's side from the first
// character to Enter. A scene with a key sensor has the character keys, so the 'h' typed does
// not turn the headlight off (the grey box stays lit).
TEST(Window, TypedKeysReachAStringSensorAndNotTheShortcuts) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  std::string scene = writeFile("typing.x3d", R"(<X3D><Scene><Viewpoint position='0 0 8'/>
<StringSensor DEF='text'/>
<Transform translation='-1.5 0 0'><Shape><Appearance><Material emissiveColor='0 1 0' diffuseColor='0 0 0'/></Appearance>
  <Cylinder DEF='c' side='false' bottom='false' top='false'/></Shape></Transform>
<Transform translation='1.5 0 0'><Shape><Appearance><Material diffuseColor='0.5 0.5 0.5'/></Appearance><Box/></Shape></Transform>
<ROUTE fromNode='text' fromField='isActive' toNode='c' toField='side'/>
</Scene></X3D>)");
  auto typing = tempDir() / "typing.png", entered = tempDir() / "entered.png";
  CommandResult a = window("-w 80 -h 60 --frames 2 --script 'type h i; wait 0.5' --screenshot " + typing.string() + " " + scene);
  CommandResult b = window("-w 80 -h 60 --frames 2 --script 'type hi; key enter; wait 0.5' --screenshot " + entered.string() + " " + scene);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  auto x = image::readPng(typing.string()), y = image::readPng(entered.string());
  ASSERT_TRUE(x && y);
  EXPECT_EQ(pixelAt(*x, 25, 30), glm::ivec3(0, 255, 0)) << "typing: isActive TRUE";
  EXPECT_EQ(pixelAt(*y, 25, 30), glm::ivec3(0, 0, 0)) << "Enter: isActive FALSE";
  EXPECT_GT(pixelAt(*x, 55, 30).r, 60) << "the headlight is still on";
}

// An Anchor: a click on its red box opens the first of its urls that is a local file (the
// missing one is passed over) and binds the Viewpoint its '#' names there; one whose urls are
// all web urls says so and the scene stays.
TEST(Window, AClickOnAnAnchorOpensItsFileAtItsViewpoint) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  writeFile("linked.x3d", R"(<X3D><Scene><Viewpoint DEF='near' position='0 0 1.2'/><Viewpoint DEF='far' position='0 0 40'/>
<Shape><Appearance><Material emissiveColor='0 1 0' diffuseColor='0 0 0'/></Appearance><Box/></Shape></Scene></X3D>)");
  const std::string box = "<Shape><Appearance><Material emissiveColor='1 0 0' diffuseColor='0 0 0'/></Appearance><Box/></Shape>";
  std::string local = writeFile("anchor.x3d", "<X3D><Scene><Viewpoint position='0 0 10'/><Anchor url='\"missing.x3d\" "
                                              "\"linked.x3d#far\"' description='on'>" + box + "</Anchor></Scene></X3D>");
  std::string web = writeFile("anchor_web.x3d", "<X3D><Scene><Viewpoint position='0 0 10'/>"
                                                "<Anchor url='\"https://example.org/a.x3d\"'>" + box + "</Anchor></Scene></X3D>");
  auto followed = tempDir() / "anchor_followed.png", stayed = tempDir() / "anchor_stayed.png";
  CommandResult a = window("-w 80 -h 60 --frames 2 --script 'click 40 30; wait 0.2' --screenshot " + followed.string() + " " + local);
  CommandResult b = window("-w 80 -h 60 --frames 2 --script 'click 40 30; wait 0.2' --screenshot " + stayed.string() + " " + web);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  auto x = image::readPng(followed.string()), y = image::readPng(stayed.string());
  ASSERT_TRUE(x && y);
  EXPECT_EQ(pixelAt(*x, 40, 30), glm::ivec3(0, 255, 0)) << "linked.x3d\n" << a.output;
  EXPECT_EQ(pixelAt(*x, 5, 5), glm::ivec3(0, 0, 0)) << "from 'far' (from 'near' the box fills the picture)";
  EXPECT_NE(a.output.find("Anchor: opened"), std::string::npos) << a.output;
  EXPECT_EQ(pixelAt(*y, 40, 30), glm::ivec3(255, 0, 0)) << "the scene stays";
  EXPECT_NE(b.output.find("anchor_web.x3d:1: warning: Anchor: no url to open (https://example.org/a.x3d: not a local file)"),
            std::string::npos) << b.output;
}

// NavigationInfo WALK at speed 5: a left drag 20 pixels up walks 20 * 0.05 * 5 = 5 m towards
// the box, which grows; LOOKAT: a click on the small box off to the upper right frames it.
TEST(Window, WalkGoesForwardOnADragAndLookAtFramesWhatIsClicked) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  const std::string red = "<Shape><Appearance><Material emissiveColor='1 0 0' diffuseColor='0 0 0'/></Appearance><Box/></Shape>";
  std::string walking = writeFile("walk.x3d", "<X3D><Scene><NavigationInfo type='\"WALK\"' speed='5'/>"
                                              "<Viewpoint position='0 0 10'/>" + red + "</Scene></X3D>");
  std::string looking = writeFile("lookat.x3d", "<X3D><Scene><NavigationInfo type='\"LOOKAT\" \"ANY\"'/>"
                                                "<Viewpoint position='0 0 10'/><Transform translation='3 2 0'><Shape>"
                                                "<Appearance><Material emissiveColor='0 1 0' diffuseColor='0 0 0'/></Appearance>"
                                                "<Box size='1 1 1'/></Shape></Transform></Scene></X3D>");
  auto still = tempDir() / "walk_still.png", walked = tempDir() / "walked.png", looked = tempDir() / "looked.png";
  CommandResult a = window("-w 80 -h 60 --frames 2 --screenshot " + still.string() + " " + walking);
  CommandResult b = window("-w 80 -h 60 --frames 2 --script 'drag 40 50 40 30' --screenshot " + walked.string() + " " + walking);
  CommandResult c = window("-w 80 -h 60 --frames 2 --script 'click 61 15' --screenshot " + looked.string() + " " + looking);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  ASSERT_EQ(c.exitCode, 0) << c.output;
  auto x = image::readPng(still.string()), y = image::readPng(walked.string()), z = image::readPng(looked.string());
  ASSERT_TRUE(x && y && z);
  EXPECT_EQ(pixelAt(*x, 40, 30), glm::ivec3(255, 0, 0));
  EXPECT_EQ(pixelAt(*x, 52, 30), glm::ivec3(0, 0, 0)) << "8 pixels each side of the middle from 10 m";
  EXPECT_EQ(pixelAt(*y, 52, 30), glm::ivec3(255, 0, 0)) << "18 pixels each side from 5 m";
  EXPECT_EQ(pixelAt(*y, 60, 30), glm::ivec3(0, 0, 0)) << "not nearer";
  EXPECT_EQ(pixelAt(*z, 40, 30), glm::ivec3(0, 255, 0)) << "the clicked box in the middle";
  EXPECT_EQ(pixelAt(*z, 55, 20), glm::ivec3(0, 255, 0)) << "and filling much of the view";
}

// Real X input: xdotool (Debian) clicks the box in the window while it waits, as a user's
// mouse would.
TEST(Window, ARealClickTouchesATouchSensor) {
  REQUIRE_DEVICE(device);
  REQUIRE_XVFB();
  if (std::system("command -v xdotool > /dev/null 2>&1") != 0) SKIP_OR_FAIL("xdotool not installed (Debian: xdotool)");
  const std::string scene = writeFile("touch.x3d", kTouchScene);
  auto clicked = tempDir() / "really_clicked.png";
  // The window waits 4 s for the click; xdotool waits for the window to map, moves the pointer
  // to the box's middle and clicks (Xvfb has no window manager to activate the window with).
  const std::string vkx3d = std::string(VKX3D_BINARY) + " --validation --device llvmpipe -w 80 -h 60 --frames 2 "
                            "--script 'wait 4' --screenshot " + clicked.string() + " " + scene;
  // (\\$: the inner shell's variables, not the outer one's.)
  CommandResult r = run("xvfb-run -a sh -c \"" + vkx3d + " & pid=\\$!; "
                        "xdotool search --sync --onlyvisible --all --pid \\$pid --name vkx3d mousemove --window %1 40 30 "
                        "sleep 0.3 click 1 getmouselocation; wait \\$pid\"");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto x = image::readPng(clicked.string());
  ASSERT_TRUE(x);
  EXPECT_EQ(pixelAt(*x, 40, 30), glm::ivec3(0, 255, 0)) << "the real click started the clock\n" << r.output;
}

TEST(Window, ABadScriptIsAUsageError) {
  CommandResult r = run(std::string(VKX3D_BINARY) + " --script 'spin 3' a.x3d");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("unknown command"), std::string::npos) << r.output;
}

TEST(Script, ParsesEveryCommand) {
  std::string error;
  auto script = gpu::parseScript("rotate 30 -10; pan 5 6 ;zoom -2; key PageUp; resize 400 300; reload; wait 0.5; cpu;"
                                 "click 12 34; drag 1 2 3 4", &error);
  ASSERT_TRUE(script) << error;
  ASSERT_EQ(script->size(), 10u);
  using K = gpu::ScriptCommand::Kind;
  EXPECT_EQ((*script)[0].kind, K::Rotate);
  EXPECT_EQ((*script)[0].a, 30.0f);
  EXPECT_EQ((*script)[0].b, -10.0f);
  EXPECT_EQ((*script)[1].kind, K::Pan);
  EXPECT_EQ((*script)[2].a, -2.0f);
  EXPECT_EQ((*script)[3].key, "pageup");
  EXPECT_EQ((*script)[4].kind, K::Resize);
  EXPECT_EQ((*script)[5].kind, K::Reload);
  EXPECT_EQ((*script)[6].a, 0.5f);
  EXPECT_EQ((*script)[7].kind, K::Cpu);
  EXPECT_EQ((*script)[8].kind, K::Click);
  EXPECT_EQ((*script)[8].b, 34.0f);
  EXPECT_EQ((*script)[9].kind, K::Drag);
  EXPECT_EQ((*script)[9].d, 4.0f);
  auto typed = gpu::parseScript("type  h\xC3\xA9 ;key enter", &error);
  ASSERT_TRUE(typed) << error;
  EXPECT_EQ((*typed)[0].kind, K::Type);
  EXPECT_EQ((*typed)[0].text, " h\xC3\xA9 ") << "all after the one space that follows 'type'";
  EXPECT_EQ((*typed)[1].key, "enter");
  auto keys = gpu::sensorKeysTyping("h\xC3\xA9");
  ASSERT_EQ(keys.size(), 4u) << "each character down and up";
  EXPECT_EQ(keys[2].text, "\xC3\xA9");
  EXPECT_TRUE(keys[2].pressed);
  EXPECT_FALSE(keys[3].pressed);
  EXPECT_EQ(gpu::sensorKeysOf("enter").at(0).text, "\n");
  EXPECT_EQ(gpu::sensorKeysOf("pagedown").at(0).actionKey, scene::kPageDown);
}

TEST(Script, RejectsWhatItCannotDo) {
  std::string error;
  EXPECT_FALSE(gpu::parseScript("rotate 30", &error));
  EXPECT_NE(error.find("needs 2 number(s)"), std::string::npos) << error;
  EXPECT_FALSE(gpu::parseScript("key x", &error));
  EXPECT_FALSE(gpu::parseScript("resize 0 10", &error));
  EXPECT_FALSE(gpu::parseScript("wait -1", &error));
  EXPECT_FALSE(gpu::parseScript("click -1 5", &error));
  EXPECT_FALSE(gpu::parseScript("drag 1 2 3", &error));
  EXPECT_NE(error.find("needs 4 number(s)"), std::string::npos) << error;
  EXPECT_FALSE(gpu::parseScript("drag 1 2 3 -4", &error));
  EXPECT_FALSE(gpu::parseScript("type", &error));
  EXPECT_NE(error.find("needs the text"), std::string::npos) << error;
  EXPECT_FALSE(gpu::parseScript("reload now", &error));
  EXPECT_NE(error.find("unexpected 'now'"), std::string::npos) << error;
}
