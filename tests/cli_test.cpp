// The command line as a user meets it: exit codes and messages of the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image/png.h"
#include "test_support.h"

using namespace testing_support;

namespace {

// `prefix` goes before the binary (an `env` command, say).
CommandResult cli(const std::string& args, const std::string& prefix = "") {
  return runCommand(prefix + " " + std::string(VKX3D_BINARY) + " " + args + " 2>&1");
}

// One folder per test: ctest runs tests in parallel processes.
std::filesystem::path tempDir() { return testTempDir("vkx3d_cli_test"); }

std::string writeFile(const std::string& name, const std::string& text) {
  auto path = (tempDir() / name).string();
  std::ofstream(path) << text;
  return path;
}

const std::string kScene =
    "<X3D><Scene><Shape><Appearance><Material/></Appearance><Box/></Shape></Scene></X3D>";

}  // namespace

TEST(Cli, HelpListsTheExitCodes) {
  CommandResult r = cli("--help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("--offscreen"), std::string::npos);
  EXPECT_NE(r.output.find("4  the output file could not be written"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWith1) {
  EXPECT_EQ(cli("").exitCode, 1);
  EXPECT_EQ(cli("--offscreen only-one-argument.x3d").exitCode, 1);
  CommandResult bad = cli("--offscreen --shading toon a.x3d b.png");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("--shading must be flat, gouraud, phong or all, got 'toon'"), std::string::npos)
      << bad.output;
  EXPECT_EQ(cli("--offscreen -w 0 a.x3d b.png").exitCode, 1);
  EXPECT_EQ(cli("--offscreen --msaa 3 a.x3d b.png").exitCode, 1);
  EXPECT_EQ(cli("--bogus").exitCode, 1);
}

TEST(Cli, MissingFileExitsWith2AndSaysWhere) {
  CommandResult r = cli("--offscreen /nonexistent/scene.x3d out.png");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.x3d:0: error: cannot open file"), std::string::npos)
      << r.output;
}

TEST(Cli, BrokenXmlExitsWith2AndSaysWhere) {
  std::string path = writeFile("broken.x3d", "<X3D>\n<Scene>\n<Shape>\n  <Box/>\n</Scene>\n</X3D>\n");
  CommandResult r = cli("--offscreen " + path + " " + (tempDir() / "broken.png").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find(path + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": error: malformed XML"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(tempDir() / "broken.png"));
}

// Nothing to draw is a picture of the background, clean under the validation layer (a scene
// with no draws once made a descriptor pool size of 0).
TEST(Cli, AnEmptySceneRendersCleanly) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("empty.x3d", "<X3D><Scene></Scene></X3D>");
  auto out = tempDir() / "empty.png";
  CommandResult r = cli("--offscreen --device llvmpipe --validation -w 40 -h 30 " + path + " " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, "") << r.output;
}

TEST(Cli, RendersAPngWithWarningsAllowed) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("warn.x3d", "<X3D><Scene>\n<Unknown/>\n" + kScene.substr(12));
  auto out = tempDir() / "warn.png";
  std::filesystem::remove(out);
  CommandResult r = cli("--offscreen --device llvmpipe --validation -w 40 -h 30 " + path + " " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(path + ":2: warning: unknown node <Unknown>"), std::string::npos) << r.output;
  auto img = image::readPng(out.string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 40u);
  EXPECT_EQ(img->height, 30u);
  CommandResult quiet = cli("--offscreen --quiet --device llvmpipe -w 40 -h 30 " + path + " " + out.string());
  EXPECT_EQ(quiet.exitCode, 0);
  EXPECT_EQ(quiet.output, "") << "--quiet prints no warnings";
}

TEST(Cli, UnwritableOutputExitsWith4) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = cli("--offscreen --device llvmpipe -w 8 -h 8 " + path + " /nonexistent-dir/out.png");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("cannot write '/nonexistent-dir/out.png'"), std::string::npos) << r.output;
}

TEST(Cli, UnknownDeviceExitsWith3) {
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = cli("--offscreen --device no-such-gpu " + path + " " + (tempDir() / "x.png").string());
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("no-such-gpu"), std::string::npos) << r.output;
}

TEST(Cli, OffscreenNeverNeedsADisplay) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = cli("--offscreen --device llvmpipe -w 8 -h 8 " + path + " " +
                    (tempDir() / "nodisplay.png").string(),
                "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(Cli, WindowWithoutADisplayExitsWith3) {
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = cli("--frames 1 " + path, "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("--offscreen"), std::string::npos) << "says what to do instead";
}

TEST(Cli, WindowShowsTheSceneUnderXvfb) {
  REQUIRE_DEVICE(device);
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    SKIP_OR_FAIL("xvfb-run not installed (Debian: xvfb)");
  std::string path = writeFile("window.x3d", kScene);
  CommandResult r = cli("--frames 3 --validation --device llvmpipe -w 64 -h 48 " + path, "xvfb-run -a");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("vulkan"), std::string::npos) << "no validation messages: " << r.output;
}

namespace {

// A box that moves from x = -2 to x = 2 over 2 seconds, then back (loop).
const std::string kMovingScene = R"(<X3D><Scene>
<TimeSensor DEF='clock' cycleInterval='2' loop='true'/>
<PositionInterpolator DEF='move' key='0 0.5 1' keyValue='-2 0 0  2 0 0  -2 0 0'/>
<Transform DEF='box'><Shape><Appearance><Material/></Appearance><Box/></Shape></Transform>
<ROUTE fromNode='clock' fromField='fraction_changed' toNode='move' toField='set_fraction'/>
<ROUTE fromNode='move' fromField='value_changed' toNode='box' toField='translation'/>
</Scene></X3D>)";

std::vector<uint8_t> pixelsOf(const std::filesystem::path& png) {
  auto img = image::readPng(png.string());
  return img ? img->rgb : std::vector<uint8_t>{};
}

}  // namespace

TEST(Cli, TimeRendersTheSceneAtThatTime) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("moving.x3d", kMovingScene);
  auto at0 = tempDir() / "t0.png", at05 = tempDir() / "t05.png", at2 = tempDir() / "t2.png";
  const std::string common = "--offscreen --quiet --device llvmpipe -w 40 -h 30 ";
  EXPECT_EQ(cli(common + path + " " + at0.string()).exitCode, 0);
  EXPECT_EQ(cli(common + "--time 0.5 " + path + " " + at05.string()).exitCode, 0);
  EXPECT_EQ(cli(common + "--time=2 " + path + " " + at2.string()).exitCode, 0);
  ASSERT_FALSE(pixelsOf(at0).empty());
  EXPECT_NE(pixelsOf(at0), pixelsOf(at05)) << "the box moved";
  EXPECT_EQ(pixelsOf(at0), pixelsOf(at2)) << "one whole cycle later it is back";
  CommandResult bad = cli("--offscreen --time soon " + path + " x.png");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("--time must be a number of seconds"), std::string::npos) << bad.output;
}

// An LOD whose near level (a Sphere) comes into range as its Transform moves to the viewer:
// far (a Box, 12 triangles) at t = 0, near from t = 0.87 on.
const std::string kApproachingScene = R"(<X3D><Scene>
<Transform DEF='Mover' translation='0 0 -20'><LOD range='5'>
  <Shape><Appearance><Material/></Appearance><Sphere/></Shape>
  <Shape><Appearance><Material/></Appearance><Box/></Shape>
</LOD></Transform>
<TimeSensor DEF='Clock' cycleInterval='1' loop='true'/>
<PositionInterpolator DEF='Path' key='0 1' keyValue='0 0 -20 0 0 9'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Path' toField='set_fraction'/>
<ROUTE fromNode='Path' fromField='value_changed' toNode='Mover' toField='set_translation'/>
</Scene></X3D>)";

// Every frame of a sequence is flattened with the command line's limits, not only the first.
TEST(Cli, ASequenceKeepsMaxTrianglesInLaterFrames) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("approaching.x3d", kApproachingScene);
  const std::string pattern = (tempDir() / "near_%d.png").string();
  CommandResult r = cli("--offscreen --device llvmpipe -w 40 -h 30 --frames 3 --fps 2.5 --time 0.1 --max-triangles 100 " +
                          path + " " + pattern);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--max-triangles"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(frame 2)"), std::string::npos) << "t = 0.9 is the first near frame: " << r.output;
  CommandResult unlimited = cli("--offscreen --device llvmpipe -w 40 -h 30 --frames 3 --fps 2.5 --time 0.1 " + path +
                                  " " + pattern);
  EXPECT_EQ(unlimited.exitCode, 0) << unlimited.output;
}

TEST(Cli, SequenceWritesNumberedFramesThatDiffer) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("moving.x3d", kMovingScene);
  for (int k = 0; k < 4; ++k) std::filesystem::remove(tempDir() / ("f_0" + std::to_string(k) + ".png"));
  CommandResult r = cli("--offscreen --validation --device llvmpipe -w 40 -h 30 --frames 3 --fps 4 "
                          "--time 0.25 " + path + " " + (tempDir() / "f_%02d.png").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, "") << "no progress when stderr is not a terminal";
  std::vector<std::vector<uint8_t>> frames;
  for (int k = 0; k < 3; ++k) {
    auto file = tempDir() / ("f_0" + std::to_string(k) + ".png");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    frames.push_back(pixelsOf(file));
  }
  EXPECT_FALSE(std::filesystem::exists(tempDir() / "f_03.png"));
  EXPECT_NE(frames[0], frames[1]);
  EXPECT_NE(frames[1], frames[2]);
  // Frame 2 is at 0.25 + 2/4 = 0.75 s: the same picture as a single render at that time.
  auto single = tempDir() / "single.png";
  EXPECT_EQ(cli("--offscreen --quiet --device llvmpipe -w 40 -h 30 --time 0.75 " + path + " " +
                  single.string()).exitCode, 0);
  EXPECT_EQ(pixelsOf(single), frames[2]);
}

TEST(Cli, SequenceNeedsAPatternOrAVideo) {
  CommandResult r = cli("--offscreen --frames 3 a.x3d out.png");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("needs an output pattern with %d"), std::string::npos) << r.output;
}

TEST(Cli, VideoWithoutFfmpegIsAClearError) {
  std::string path = writeFile("moving.x3d", kMovingScene);
  auto video = tempDir() / "out.mp4";
  // An empty PATH hides ffmpeg whether or not it is installed.
  CommandResult r = cli("--offscreen --frames 3 " + path + " " + video.string(),
                          "env PATH=/nonexistent");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("needs ffmpeg, which is not on PATH"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(video));
}

TEST(Cli, WindowPlaysTheAnimationUnderXvfb) {
  REQUIRE_DEVICE(device);
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    SKIP_OR_FAIL("xvfb-run not installed (Debian: xvfb)");
  std::string path = writeFile("moving.x3d", kMovingScene);
  CommandResult r = cli("--frames 10 --time 0.5 --validation --device llvmpipe -w 64 -h 48 " + path,
                          "xvfb-run -a");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("vulkan"), std::string::npos) << "no validation messages: " << r.output;
}

TEST(Cli, VideoFramesArePipedToFfmpeg) {
  REQUIRE_DEVICE(device);
  // A stand-in ffmpeg first on PATH: it stores what arrives on stdin in its last argument, so
  // the test sees the raw frames vkx3d pipes, with or without a real ffmpeg installed.
  auto bin = tempDir() / "bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nfor a; do last=$a; done\ncat > \"$last\"\n";
  std::filesystem::permissions(bin / "ffmpeg", std::filesystem::perms::owner_all);
  std::string path = writeFile("moving.x3d", kMovingScene);
  auto video = tempDir() / "out.webm";
  std::filesystem::remove(video);
  CommandResult r = cli("--offscreen --device llvmpipe -w 40 -h 30 --frames 3 " + path + " " +
                              video.string(),
                          "env PATH=" + bin.string() + ":/usr/bin:/bin");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(video));
  EXPECT_EQ(std::filesystem::file_size(video), 3u * 40 * 30 * 3) << "three rgb24 frames";
}

// --background transparent: no Background, and RGBA PNGs whose alpha is 0 where no surface is
// and a translucent surface's own where one is, with colours not mixed with any background.
TEST(Cli, ATransparentBackgroundWritesAlphaAndUnmixedColours) {
  REQUIRE_DEVICE(device);
  std::string scene = writeFile("transparent.x3d", R"(<X3D version='4.0'><Scene>
<Background skyColor='0 0 1'/><Viewpoint position='0 0 10'/>
<Transform translation='-2 0 0'><Shape><Appearance><Material diffuseColor='1 0 0'/></Appearance><Box/></Shape></Transform>
<Transform translation='2 0 0'><Shape><Appearance>
  <Material diffuseColor='0 0 0' emissiveColor='0 1 0' transparency='0.5'/></Appearance><Box/></Shape></Transform>
</Scene></X3D>)");
  auto clear = tempDir() / "clear.png", plain = tempDir() / "plain.png";
  CommandResult a = cli("--offscreen --device llvmpipe -w 80 -h 60 --background transparent " + scene + " " + clear.string());
  CommandResult b = cli("--offscreen --device llvmpipe -w 80 -h 60 " + scene + " " + plain.string());
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  std::string why;
  auto rgba = image::readTexels(clear.string(), &why);
  auto opaque = image::readTexels(plain.string(), &why);
  ASSERT_TRUE(rgba && opaque) << why;
  EXPECT_EQ(rgba->channels, 4u);
  EXPECT_EQ(opaque->channels, 3u) << "without the option: RGB, as before";
  auto at = [](const image::Texels& t, uint32_t x, uint32_t y) {
    const uint8_t* p = &t.rgba[(size_t(y) * t.width + x) * 4];
    return std::array<int, 4>{p[0], p[1], p[2], p[3]};
  };
  EXPECT_EQ(at(*rgba, 2, 2), (std::array<int, 4>{0, 0, 0, 0})) << "no surface, no sky";
  EXPECT_EQ(at(*opaque, 2, 2), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(at(*rgba, 20, 30), at(*opaque, 20, 30)) << "an opaque surface is the same, alpha 255";
  std::array<int, 4> glass = at(*rgba, 60, 30);
  EXPECT_EQ(glass[0], 0);
  EXPECT_EQ(glass[1], 255) << "the translucent green is not mixed with the sky";
  EXPECT_EQ(glass[2], 0);
  EXPECT_NEAR(glass[3], 128, 1) << "its alpha is 1 - transparency";
  EXPECT_NEAR(at(*opaque, 60, 30)[2], 128, 1) << "(over the sky the plain picture mixes in its blue)";
  CommandResult jpeg = cli("--offscreen --background transparent " + scene + " " + (tempDir() / "a.jpg").string());
  EXPECT_EQ(jpeg.exitCode, 1);
  EXPECT_NE(jpeg.output.find("--background transparent writes PNGs"), std::string::npos) << jpeg.output;
  // A sequence's frames carry alpha too.
  CommandResult seq = cli("--offscreen --device llvmpipe -w 80 -h 60 --frames 2 --background transparent " + scene + " " +
                          (tempDir() / "clear_%d.png").string());
  ASSERT_EQ(seq.exitCode, 0) << seq.output;
  auto frame = image::readTexels((tempDir() / "clear_1.png").string(), &why);
  ASSERT_TRUE(frame) << why;
  EXPECT_EQ(frame->channels, 4u);
}
