// Conformance with reference images: the course's scenes against ../shared/refs (see its
// README), and vkx3d's own scenes/ against X_ITE images made with ../shared/tools/xite
// (tests/refs/xite, 300x200). Each scene is rendered at its reference's size.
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
  std::string scene;      // name of the .x3d file
  std::string reference;  // image path under the reference folder
  gpu::Shading shading;
  double maxMeanError;    // levels of 255
  double maxShareOver16;  // fraction of pixels off by more than 16 levels
  bool ownScene = false;  // scenes/NAME.x3d against tests/refs; else ../shared/refs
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

  // vkx3d's own scenes. two_sided has no flat reference: X_ITE's FLAT mode flips the
  // derivative normal of back faces twice and leaves them unlit (its Phong image agrees
  // with ours there).
  for (std::string s : {"headlight", "scoped_lights", "point_spot", "two_sided",
                               "crease_angle", "vertex_colors", "transforms"}) {
    double share = (s == "headlight" || s == "point_spot") ? 0.02 : 0.01;
    all.push_back({s, "xite/" + s + ".png", gpu::Shading::Phong, 1.0, share, true});
    if (s != "two_sided")
      all.push_back({s, "xite/" + s + "-flat.png", gpu::Shading::Flat, 1.0, share, true});
  }
  return all;
}

const char* modeName(gpu::Shading s) {
  return s == gpu::Shading::Flat ? "flat" : s == gpu::Shading::Gouraud ? "gouraud" : "phong";
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " " << modeName(c.shading) << " vs " << c.reference;
}

class Conformance : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Conformance, MatchesReference) {
  const Case& c = GetParam();
  const std::filesystem::path refs =
      c.ownScene ? std::filesystem::path(VKX3D_SOURCE_DIR "/tests/refs") : VKX3D_REFS_DIR;
  const std::filesystem::path scenePath =
      c.ownScene ? std::filesystem::path(VKX3D_SOURCE_DIR "/scenes") / (c.scene + ".x3d")
                 : refs / "scenes" / c.scene / (c.scene + ".x3d");
  if (!std::filesystem::exists(scenePath) || !std::filesystem::exists(refs / c.reference))
    SKIP_OR_FAIL("reference data not found under " + refs.string());
  REQUIRE_DEVICE(device);

  auto expected = image::readPng((refs / c.reference).string());
  ASSERT_TRUE(expected) << "cannot read " << c.reference;
  auto parsed = x3d::parseFile(scenePath.string());
  ASSERT_TRUE(parsed.ok());
  if (c.ownScene)
    for (const auto& d : parsed.diagnostics.items) ADD_FAILURE() << "own scene warns: " << d.format();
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
                           return info.param.scene + "_" + modeName(info.param.shading) +
                                  (info.param.reference.rfind("castle", 0) == 0 ? "_castle" : "");
                         });
