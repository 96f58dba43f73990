// The command line as a user meets it: exit codes and messages of the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "image/png.h"
#include "test_support.h"

namespace {

struct CommandResult {
  int exitCode;
  std::string output;  // stdout and stderr
};

// `prefix` goes before the binary (an `env` command, say).
CommandResult vkx3d(const std::string& args, const std::string& prefix = "") {
  std::string command = prefix + " " + std::string(VKX3D_BINARY) + " " + args + " 2>&1";
  CommandResult run{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// One folder per test: ctest runs tests in parallel processes.
std::filesystem::path tempDir() {
  auto dir = std::filesystem::temp_directory_path() / "vkx3d_cli_test" /
             ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir;
}

std::string writeFile(const std::string& name, const std::string& text) {
  auto path = (tempDir() / name).string();
  std::ofstream(path) << text;
  return path;
}

const std::string kScene =
    "<X3D><Scene><Shape><Appearance><Material/></Appearance><Box/></Shape></Scene></X3D>";

}  // namespace

TEST(Cli, HelpListsTheExitCodes) {
  CommandResult r = vkx3d("--help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("--offscreen"), std::string::npos);
  EXPECT_NE(r.output.find("4  the output file could not be written"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWith1) {
  EXPECT_EQ(vkx3d("").exitCode, 1);
  EXPECT_EQ(vkx3d("--offscreen only-one-argument.x3d").exitCode, 1);
  CommandResult bad = vkx3d("--offscreen --shading toon a.x3d b.png");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("--shading must be flat, gouraud or phong, got 'toon'"), std::string::npos)
      << bad.output;
  EXPECT_EQ(vkx3d("--offscreen -w 0 a.x3d b.png").exitCode, 1);
  EXPECT_EQ(vkx3d("--offscreen --msaa 8 a.x3d b.png").exitCode, 1);
  EXPECT_EQ(vkx3d("--bogus").exitCode, 1);
}

TEST(Cli, MissingFileExitsWith2AndSaysWhere) {
  CommandResult r = vkx3d("--offscreen /nonexistent/scene.x3d out.png");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.x3d:0: error: cannot open file"), std::string::npos)
      << r.output;
}

TEST(Cli, BrokenXmlExitsWith2AndSaysWhere) {
  std::string path = writeFile("broken.x3d", "<X3D>\n<Scene>\n<Shape>\n  <Box/>\n</Scene>\n</X3D>\n");
  CommandResult r = vkx3d("--offscreen " + path + " " + (tempDir() / "broken.png").string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find(path + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": error: malformed XML"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(tempDir() / "broken.png"));
}

TEST(Cli, RendersAPngWithWarningsAllowed) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("warn.x3d", "<X3D><Scene>\n<Unknown/>\n" + kScene.substr(12));
  auto out = tempDir() / "warn.png";
  std::filesystem::remove(out);
  CommandResult r = vkx3d("--offscreen --device llvmpipe --validation -w 40 -h 30 " + path + " " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(path + ":2: warning: unknown node <Unknown>"), std::string::npos) << r.output;
  auto img = image::readPng(out.string());
  ASSERT_TRUE(img);
  EXPECT_EQ(img->width, 40u);
  EXPECT_EQ(img->height, 30u);
  CommandResult quiet = vkx3d("--offscreen --quiet --device llvmpipe -w 40 -h 30 " + path + " " + out.string());
  EXPECT_EQ(quiet.exitCode, 0);
  EXPECT_EQ(quiet.output, "") << "--quiet prints no warnings";
}

TEST(Cli, UnwritableOutputExitsWith4) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = vkx3d("--offscreen --device llvmpipe -w 8 -h 8 " + path + " /nonexistent-dir/out.png");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_NE(r.output.find("cannot write '/nonexistent-dir/out.png'"), std::string::npos) << r.output;
}

TEST(Cli, UnknownDeviceExitsWith3) {
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = vkx3d("--offscreen --device no-such-gpu " + path + " " + (tempDir() / "x.png").string());
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("no-such-gpu"), std::string::npos) << r.output;
}

TEST(Cli, OffscreenNeverNeedsADisplay) {
  REQUIRE_DEVICE(device);
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = vkx3d("--offscreen --device llvmpipe -w 8 -h 8 " + path + " " +
                    (tempDir() / "nodisplay.png").string(),
                "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(Cli, WindowWithoutADisplayExitsWith3) {
  std::string path = writeFile("ok.x3d", kScene);
  CommandResult r = vkx3d("--frames 1 " + path, "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("--offscreen"), std::string::npos) << "says what to do instead";
}

TEST(Cli, WindowShowsTheSceneUnderXvfb) {
  REQUIRE_DEVICE(device);
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
    SKIP_OR_FAIL("xvfb-run not installed (Debian: xvfb)");
  std::string path = writeFile("window.x3d", kScene);
  CommandResult r = vkx3d("--frames 3 --validation --device llvmpipe -w 64 -h 48 " + path, "xvfb-run -a");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("vulkan"), std::string::npos) << "no validation messages: " << r.output;
}
