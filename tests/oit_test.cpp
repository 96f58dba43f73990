// --oit (gpu/oit.h): weighted blended order-independent transparency against X_ITE's
// OrderIndependentTransparency option on scenes/oit.x3d (tests/refs/xite/make_oit_refs.sh),
// held to the conformance limits; the picture independent of the transparent shapes' order;
// the window and every sample count without validation messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "conformance_limits.h"
#include "image/compare.h"
#include "image/png.h"
#include "test_support.h"

using namespace testing_support;

namespace {

// With the validation layer: any message is exit 3.
CommandResult cli(const std::string& args) {
  return runCommand(std::string(VKX3D_BINARY) + " --validation --device llvmpipe " + args + " 2>&1");
}

std::filesystem::path tempDir() { return testTempDir("vkx3d_oit_test"); }

const std::string kScene = VKX3D_SOURCE_DIR "/scenes/oit.x3d";

std::optional<image::Image> render(const std::string& args, const std::string& scene, const std::string& name) {
  auto out = tempDir() / name;
  CommandResult r = cli("--offscreen -w 300 -h 200 --texture-filter reference " + args + " " + scene + " " + out.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return image::readPng(out.string());
}

}  // namespace

TEST(Oit, MatchesXitesOrderIndependentTransparency) {
  REQUIRE_DEVICE(device);
  struct Case {
    const char* shading;
    const char* reference;
    double mae, sharePercent, bias;  // measured on lavapipe when the line was last edited
  };
  // Sorted instead (no --oit) the PHONG case measured MAE 2.80, 12.0% over 16, bias 7.8.
  const Case cases[] = {{"phong", "oit.png", 0.069, 0.093, 0.071},
                        {"flat", "oit-flat.png", 0.071, 0.093, 0.067}};
  const Limits global{kMaxMae, kMaxShareRound, kMaxBias};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.reference);
    auto actual = render("--oit --shading " + std::string(c.shading), kScene, std::string("oit-") + c.shading + ".png");
    auto expected = image::readPng(VKX3D_SOURCE_DIR "/tests/refs/xite/" + std::string(c.reference));
    ASSERT_TRUE(actual && expected);
    EXPECT_EQ(imageOverLimits(*actual, *expected, caseLimits(global, c.mae, c.sharePercent, c.bias),
                              std::string("oit-") + c.shading),
              "");
  }
  // Sorted blending is the other picture: the test above tells the two apart.
  auto sorted = render("", kScene, "sorted.png");
  auto expected = image::readPng(VKX3D_SOURCE_DIR "/tests/refs/xite/oit.png");
  ASSERT_TRUE(sorted && expected);
  EXPECT_GT(image::compare(*sorted, *expected).meanAbsoluteError, 1.5);
}

// The two crossing quads have one centre, so sorting keeps them in file order: swapping them
// in the file changes the sorted picture, and not the order-independent one.
TEST(Oit, TheTransparentShapesOrderDoesNotChangeThePicture) {
  REQUIRE_DEVICE(device);
  std::ifstream in(kScene);
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  // The two quads' Transforms, one after the other in the file: the second goes first.
  const std::string end = "      </Transform>\n";
  const size_t first = scene.find("      <Transform rotation=\"0 1 0 0.6\">");
  const size_t second = scene.find("      <Transform rotation=\"0 1 0 -0.6\">");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  ASSERT_EQ(scene.find(end, first) + end.size(), second);
  const size_t secondEnd = scene.find(end, second) + end.size();
  std::string swapped = scene.substr(0, first) + scene.substr(second, secondEnd - second) +
                        scene.substr(first, second - first) + scene.substr(secondEnd);
  ASSERT_EQ(swapped.size(), scene.size());
  std::filesystem::create_directories(tempDir() / "textures");
  std::filesystem::copy_file(VKX3D_SOURCE_DIR "/scenes/textures/checker.png", tempDir() / "textures/checker.png",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string swappedPath = (tempDir() / "swapped.x3d").string();
  std::ofstream(swappedPath) << swapped;
  auto oit = render("--oit", kScene, "as_is.png"), oitSwapped = render("--oit", swappedPath, "swapped_oit.png");
  auto sorted = render("", kScene, "as_is_sorted.png"), sortedSwapped = render("", swappedPath, "swapped_sorted.png");
  ASSERT_TRUE(oit && oitSwapped && sorted && sortedSwapped);
  const image::Difference order = image::compare(*oit, *oitSwapped);
  const image::Difference sortedOrder = image::compare(*sorted, *sortedSwapped);
  std::printf("swapped quads: --oit MAE %.4f (largest %d), sorted MAE %.4f\n", order.meanAbsoluteError,
              order.maxDifference, sortedOrder.meanAbsoluteError);
  EXPECT_LE(order.maxDifference, 1) << "sums in another order round alike, to a level";
  EXPECT_GT(sortedOrder.meanAbsoluteError, 0.3);
}

// No validation message at one sample or eight, with a transparent background (alpha: the
// coverage the compose pass blends), in a sequence, and in the window.
TEST(Oit, EveryPathRunsWithoutValidationMessages) {
  REQUIRE_DEVICE(device);
  for (const char* args : {"--msaa 1", "--msaa 8", "--background transparent", "--shading gouraud"}) {
    SCOPED_TRACE(args);
    auto picture = render("--oit " + std::string(args), kScene, "paths.png");
    ASSERT_TRUE(picture);
  }
  ASSERT_TRUE(render("--oit --background transparent", kScene, "alpha.png"));
  std::string why;
  auto alpha = image::readTexels((tempDir() / "alpha.png").string(), &why);
  ASSERT_TRUE(alpha) << why;
  ASSERT_EQ(alpha->channels, 4u);
  EXPECT_EQ(alpha->rgba[3], 0) << "no surface in the corner";
  EXPECT_EQ(alpha->rgba[(size_t(100) * alpha->width + 60) * 4 + 3], 255) << "the opaque wall behind the quads";
  CommandResult frames = cli("--offscreen -w 80 -h 60 --oit --frames 3 " + kScene + " " +
                             (tempDir() / "frame_%d.png").string());
  EXPECT_EQ(frames.exitCode, 0) << frames.output;
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) SKIP_OR_FAIL("xvfb-run not installed (Debian: xvfb)");
  auto shot = tempDir() / "window.png";
  CommandResult w = runCommand("xvfb-run -a " + std::string(VKX3D_BINARY) +
                               " --validation --device llvmpipe -w 300 -h 200 --oit --texture-filter reference "
                               "--frames 3 --script 'key m; key m' --screenshot " + shot.string() + " " + kScene + " 2>&1");
  ASSERT_EQ(w.exitCode, 0) << w.output;
  auto windowPicture = image::readPng(shot.string());
  auto offscreen = render("--oit", kScene, "offscreen.png");
  ASSERT_TRUE(windowPicture && offscreen);
  EXPECT_LT(image::compare(*windowPicture, *offscreen).meanAbsoluteError, 0.5);
}
