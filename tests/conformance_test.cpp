// Conformance with the reference images of ../shared/refs (see its README): each scene
// rendered at the reference's size and compared with X_ITE (flat, Phong) or Castle (Gouraud).
#include <gtest/gtest.h>

#include <filesystem>
#include <iomanip>

#include "image/compare.h"
#include "image/png.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace testing_support;

namespace {

struct Case {
  std::string scene;      // folder and file name under refs/scenes
  std::string reference;  // image under refs/
  gpu::Shading shading;
  double maxMeanError;    // levels of 255
  double maxShareOver16;  // fraction of pixels off by more than 16 levels
};

// The image limits: MAE <= 1.0 and <= 1% of pixels off by > 16; 2% where a Sphere's
// tessellation moves the silhouette; Gouraud on spheres against Castle (its own tessellation
// decides the highlights): MAE <= 2.0 and 4%.
std::vector<Case> cases() {
  std::vector<Case> all;
  const std::vector<std::string> scenes = {"difusos", "mineiro", "senoide_difusa",
                                           "senoide_especular", "esferas", "cubo",
                                           "cubo2", "teapot", "coelho"};
  for (const std::string& s : scenes) {
    double share = s == "esferas" ? 0.02 : 0.01;
    all.push_back({s, "xite/" + s + ".png", gpu::Shading::Phong, 1.0, share});
    all.push_back({s, "xite/" + s + "-flat.png", gpu::Shading::Flat, 1.0, share});
  }
  all.push_back({"esferas", "castle/esferas-gouraud.png", gpu::Shading::Gouraud, 2.0, 0.04});
  all.push_back({"senoide_difusa", "castle/senoide_difusa-gouraud.png", gpu::Shading::Gouraud, 1.0, 0.01});
  all.push_back({"senoide_especular", "castle/senoide_especular-gouraud.png", gpu::Shading::Gouraud, 1.0, 0.01});
  return all;
}

const char* modeName(gpu::Shading s) {
  return s == gpu::Shading::Flat ? "flat" : s == gpu::Shading::Gouraud ? "gouraud" : "phong";
}

class Conformance : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Conformance, MatchesReference) {
  const Case& c = GetParam();
  const std::filesystem::path refs = VKX3D_REFS_DIR;
  const std::filesystem::path scenePath = refs / "scenes" / c.scene / (c.scene + ".x3d");
  if (!std::filesystem::exists(scenePath) || !std::filesystem::exists(refs / c.reference))
    SKIP_OR_FAIL("reference data not found under " + refs.string() + " (../shared/refs)");
  REQUIRE_DEVICE(device);

  auto expected = image::readPng((refs / c.reference).string());
  ASSERT_TRUE(expected) << "cannot read " << c.reference;
  auto parsed = x3d::parseFile(scenePath.string());
  ASSERT_TRUE(parsed.ok());
  auto drawList = scene::flatten(parsed.scene, {}, parsed.diagnostics);

  uint32_t messagesBefore = device->validationMessages();
  image::Image actual = render(*device, drawList, expected->width, expected->height, c.shading, 4);
  EXPECT_EQ(device->validationMessages(), messagesBefore) << "Vulkan validation messages";

  image::Difference d = image::compare(actual, *expected);
  std::cout << "conformance " << std::left << std::setw(18) << c.scene << std::setw(8)
            << modeName(c.shading) << " vs " << std::setw(36) << c.reference << std::fixed
            << std::setprecision(3) << " MAE " << d.meanAbsoluteError << "  >16: "
            << d.shareOver * 100 << "%\n";
  RecordProperty("mae", std::to_string(d.meanAbsoluteError));
  RecordProperty("share_over_16", std::to_string(d.shareOver));
  bool pass = d.meanAbsoluteError <= c.maxMeanError && d.shareOver <= c.maxShareOver16;
  if (!pass) {
    std::string name = c.scene + "-" + modeName(c.shading);
    ADD_FAILURE() << c.scene << " " << modeName(c.shading) << ": MAE " << d.meanAbsoluteError
                  << " (limit " << c.maxMeanError << "), share > 16 " << d.shareOver * 100
                  << "% (limit " << c.maxShareOver16 * 100 << "%); images in "
                  << writeFailureImages(name, actual, *expected);
  }
}

INSTANTIATE_TEST_SUITE_P(Refs, Conformance, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.scene + "_" + modeName(info.param.shading);
                         });
