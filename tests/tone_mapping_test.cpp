// Tone mapping and exposure (--tone-mapping, --exposure): the CPU twin against the operators'
// published curves (no device), and the renderer against X_ITE's ToneMapping option on
// scenes/tone_mapping.x3d (tests/refs/xite/make_tone_mapping_refs.sh), held to the conformance
// limits.
#include <gtest/gtest.h>

#include <filesystem>

#include "conformance_limits.h"
#include "image/compare.h"
#include "image/png.h"
#include "scene/tone_mapping.h"
#include "test_support.h"

using namespace testing_support;
using vkx3d::ToneMapping;

namespace {

CommandResult cli(const std::string& args) { return runCommand(std::string(VKX3D_BINARY) + " " + args + " 2>&1"); }

std::filesystem::path tempDir() { return testTempDir("vkx3d_tone_mapping_test"); }

}  // namespace

TEST(ToneMapping, TheCpuTwinFollowsEachOperatorsCurve) {
  const glm::vec3 grey(0.5f), bright(4.0f);
  EXPECT_EQ(scene::toneMapped(grey, ToneMapping::None, 1.0f), grey);
  EXPECT_EQ(scene::toneMapped(grey, ToneMapping::None, 1.5f), glm::vec3(0.75f)) << "exposure multiplies";
  // Narkowicz: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14); at 1: 2.54 / 3.16.
  EXPECT_NEAR(scene::toneMapped(glm::vec3(1.0f), ToneMapping::AcesNarkowicz, 1.0f).g, 2.54f / 3.16f, 1e-6f);
  EXPECT_FLOAT_EQ(scene::toneMapped(glm::vec3(100.0f), ToneMapping::AcesNarkowicz, 1.0f).r, 1.0f) << "clamped";
  // Hill: a grey stays grey (the matrices' rows sum to 1) and rolls off below 1.
  glm::vec3 hill = scene::toneMapped(bright, ToneMapping::AcesHill, 1.0f);
  EXPECT_NEAR(hill.r, hill.g, 2e-3f);
  EXPECT_GT(hill.r, 0.9f);
  EXPECT_LT(hill.r, 1.0f);
  EXPECT_EQ(scene::toneMapped(grey, ToneMapping::AcesHillExposureBoost, 1.0f),
            scene::toneMapped(grey / 0.6f, ToneMapping::AcesHill, 1.0f));
  // KHR PBR Neutral: below the compression start only the offset is taken off (0.04 above
  // 0.08), so mid-tones stay as they were.
  EXPECT_NEAR(scene::toneMapped(grey, ToneMapping::KhrPbrNeutral, 1.0f).b, 0.46f, 1e-6f);
  glm::vec3 neutral = scene::toneMapped(bright, ToneMapping::KhrPbrNeutral, 1.0f);
  EXPECT_GT(neutral.r, 0.9f);
  EXPECT_LE(neutral.r, 1.0f);
}

TEST(ToneMapping, EachOperatorMatchesXiteOnTheToneMappingScene) {
  REQUIRE_DEVICE(device);
  struct Case {
    const char* op;
    double mae, sharePercent, bias;  // measured on lavapipe when the line was last edited
  };
  const Case cases[] = {
      {"none", 0.020, 0.030, 0.007},
      {"aces_narkowicz", 0.020, 0.033, 0.007},
      {"aces_hill", 0.017, 0.028, 0.007},
      {"aces_hill_exposure_boost", 0.020, 0.028, 0.006},
      {"khr_pbr_neutral", 0.019, 0.030, 0.007},
  };
  const Limits global{kMaxMae, kMaxShareRound, kMaxBias};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.op);
    auto out = tempDir() / (std::string(c.op) + ".png");
    CommandResult r = cli("--offscreen --device llvmpipe -w 300 -h 200 --tone-mapping " + std::string(c.op) +
                          " --exposure 1.5 " VKX3D_SOURCE_DIR "/scenes/tone_mapping.x3d " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto actual = image::readPng(out.string());
    auto expected = image::readPng(VKX3D_SOURCE_DIR "/tests/refs/xite/tone_mapping-" + std::string(c.op) + ".png");
    ASSERT_TRUE(actual && expected);
    EXPECT_EQ(imageOverLimits(*actual, *expected, caseLimits(global, c.mae, c.sharePercent, c.bias),
                              std::string("tone_mapping-") + c.op),
              "");
  }
}

// A tone mapping operator changes the picture where it is lit past the top, and the exposure
// alone (with no operator) scales it.
TEST(ToneMapping, TheOperatorsAndTheExposureChangeThePicture) {
  REQUIRE_DEVICE(device);
  auto render = [](const std::string& args, const std::string& name) {
    auto out = tempDir() / name;
    CommandResult r = cli("--offscreen --device llvmpipe -w 300 -h 200 " + args + " " VKX3D_SOURCE_DIR
                          "/scenes/tone_mapping.x3d " + out.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return image::readPng(out.string());
  };
  auto plain = render("", "plain.png"), exposed = render("--exposure 0.5", "half.png"),
       aces = render("--tone-mapping ACES_NARKOWICZ", "aces.png");
  ASSERT_TRUE(plain && exposed && aces);
  EXPECT_GT(image::compare(*plain, *exposed).meanAbsoluteError, 10.0);
  EXPECT_GT(image::compare(*plain, *aces).meanAbsoluteError, 1.0) << "names are taken in any case";
}

TEST(ToneMapping, AnUnknownOperatorOrABadExposureIsAUsageError) {
  CommandResult a = cli("--offscreen --tone-mapping filmic a.x3d a.png");
  EXPECT_EQ(a.exitCode, 1);
  EXPECT_NE(a.output.find("--tone-mapping"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("khr_pbr_neutral"), std::string::npos) << a.output;
  CommandResult b = cli("--offscreen --exposure -1 a.x3d a.png");
  EXPECT_EQ(b.exitCode, 1);
  EXPECT_NE(b.output.find("--exposure must be a number from 0 to 1000, got '-1'"), std::string::npos) << b.output;
  CommandResult c = cli("--offscreen --probe 1,1 --exposure 2 a.x3d a.png");
  EXPECT_EQ(c.exitCode, 1);
  EXPECT_NE(c.output.find("--probe explains pictures without tone mapping"), std::string::npos) << c.output;
}
