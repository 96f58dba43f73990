// The Khronos glTF sample models of ../shared/gltf, placed in X3D scenes by Inline as
// ../shared/gltf/xite holds them, against X_ITE's pictures (its README says how they were
// made), to the conformance limits of conformance_test.cpp. Read from ../shared, never copied.
// And the project's own glTF files (tests/gltf, made by make_gltf.py), each opened by itself,
// against X_ITE's pictures of them (tests/refs/xite/gltf, make_gltf_refs.sh): "own/NAME.png".
//
// Every manifest image is in exactly one table:
//   kGltf         drawn as X_ITE draws it: within min(global limit, 3x what it measured);
//   kOpen         drawn, but over the global limits for a reason not found yet (see there);
//   kSpecDiffers  X_ITE departs from the glTF spec, vkx3d follows the spec: the model has no
//                 material, and glTF's default material is metallic 1 (glTF 3.9.6), where
//                 X_ITE's is metallic 0. Held to the same silhouette as X_ITE's and to being
//                 darker, as metal without an environment is;
//   kPartDiffers  kSpecDiffers' reason in one part of the picture only: that part (the labels
//                 of a model whose spheres have materials) is darker than X_ITE's, the rest
//                 is held like kGltf;
//   kNotYet       a glTF feature vkx3d does not read yet: the scene must say so (its warning),
//                 and the picture must still be over the global limits, so that the case moves
//                 to kGltf when the feature lands.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "image/compare.h"
#include "image/png.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "conformance_limits.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace testing_support;

namespace {

const std::filesystem::path kGltfRefs = VKX3D_REFS_DIR "/../gltf/xite";

struct Measured {
  const char* image;  // under ../shared/gltf/xite
  double mae, sharePercent, bias;
};

// clang-format off
const Measured kGltf[] = {
    // image                                   MAE    >16 %   |bias|
    {"refs/AnimatedMorphCube.png", 0.150, 0.476, 0.001},
    {"refs/AnimatedMorphCube-play-t0.png", 0.150, 0.476, 0.001},
    {"refs/AnimatedMorphCube-play-t0.5.png", 0.004, 0.000, 0.001},
    {"refs/Box.png", 0.075, 0.476, 0.000},
    {"refs/BoxAnimated.png", 0.002, 0.000, 0.000},
    {"refs/BoxAnimated-play-t0.png", 0.002, 0.000, 0.000},
    {"refs/BoxAnimated-play-t0.5.png", 0.014, 0.043, 0.004},
    {"refs/BoxDraco.png", 0.009, 0.000, 0.000},
    {"refs/BoxMeshopt.png", 0.075, 0.476, 0.000},
    {"refs/BoxTextured.png", 0.161, 0.476, 0.009},
    {"refs/Duck.png", 0.026, 0.048, 0.019},
    {"refs/EmissiveStrengthTest.png", 0.395, 0.380, 0.157},
    {"refs/InterpolationTest.png", 0.170, 0.332, 0.395},
    {"refs/InterpolationTest-play-t0.png", 0.254, 0.428, 0.395},
    {"refs/NormalTangentTest.png", 0.547, 0.744, 0.220},
    {"refs/OrientationTest.png", 0.042, 0.057, 0.030},
    {"refs/RiggedSimple.png", 0.013, 0.005, 0.035},
    {"refs/RiggedSimple-play-t0.png", 0.013, 0.005, 0.035},
    {"refs/TextureTransformTest.png", 0.108, 0.230, 0.022},
    {"refs/VertexColorTest.png", 0.339, 0.843, 0.069},
    {"own/hierarchy.png", 0.009, 0.039, 0.006},
    {"own/materials.png", 0.051, 0.148, 0.003},
    // X_ITE draws no non-indexed LINES (its LineSet gets no vertexCount); vkx3d draws them.
    {"own/primitive_modes.png", 0.217, 0.326, 0.001},
    {"own/textures.png", 0.154, 0.178, 0.001},
};

// Drawn, but not within the global limits for a reason not found yet: held to what they
// measure now (so that they get no worse) and to being over the global limits (so that a fix
// moves them to kGltf).
const Measured kOpen[] = {
    {"refs/AlphaBlendModeTest.png", 2.524, 5.675, 0.167},
    {"refs/InterpolationTest-play-t0.5.png", 0.203, 0.430, 0.507},
    {"refs/TextureCoordinateTest.png", 0.407, 2.108, 0.215},
    {"refs/TextureSettingsTest.png", 1.193, 3.207, 0.423},
    // The spot light's cone: X_ITE's light spreads wider on the floor.
    {"own/lights.png", 2.099, 0.388, 3.672},
};

struct Differs {
  const char* image;
  const char* why;
};
const Differs kSpecDiffers[] = {
    {"refs/AnimatedTriangle.png", "no material"},
    {"refs/AnimatedTriangle-play-t0.png", "no material"},
    {"refs/AnimatedTriangle-play-t0.5.png", "no material"},
    {"refs/BoxVertexColors.png", "no material"},
    {"refs/Cameras.png", "no material"},
    {"refs/MeshPrimitiveModes.png", "no material"},
    {"refs/SimpleMeshes.png", "no material"},
};

// The rectangle [x0, x1) x [y0, y1) holds every part with a material and is held like kGltf
// (to what it measures there); outside it, the parts with none must be darker than X_ITE's.
struct PartDiffers {
  const char* image;
  uint32_t x0, y0, x1, y1;
  Measured inside;  // what the rectangle measures (its image: the rectangle's)
  const char* why;
};
const PartDiffers kPartDiffers[] = {
    // The spheres have materials and end at row 264; the labels "Metal", "Non-metal" (x < 80)
    // and "Smooth", "Rough" (from row 273) have none.
    {"refs/MetalRoughSpheresNoTextures.png", 80, 0, 400, 268, {"the spheres", 0.309, 0.517, 0.076},
     "the labels have no material"},
};

struct NotYet {
  const char* image;
  const char* warning;  // a part of what the scene must say ("" when it cannot say it)
  const char* why;
};
const NotYet kNotYet[] = {
    {"refs/MultiUVTest.png", "TEXCOORD_1", "a second texture coordinate set"},
    {"refs/RiggedSimple-play-t0.5.png", "skinned", "skins"},
    {"refs/SimpleSkin.png", "skinned", "skins (and no material)"},
    {"refs/SimpleSkin-play-t0.png", "skinned", "skins (and no material)"},
    {"refs/SimpleSkin-play-t0.5.png", "skinned", "skins (and no material)"},
};
// clang-format on

struct Case {
  std::string scene, image;  // the image as the tables name it
  double time = 0.0;
  std::filesystem::path scenePath, imagePath;
};

const std::filesystem::path kOwnModels = VKX3D_SOURCE_DIR "/tests/gltf";
const std::filesystem::path kOwnRefs = VKX3D_SOURCE_DIR "/tests/refs/xite/gltf";

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<Case> cases(std::string* why) {
  const std::filesystem::path manifest = kGltfRefs / "manifest.json";
  if (!std::filesystem::exists(manifest)) {
    *why = "reference data not found: " + manifest.string();
    return {};
  }
  std::vector<Case> out;
  for (JsonObject& e : parseFlatJsonArray(readText(manifest))) {
    Case c{std::get<std::string>(e["scene"]), std::get<std::string>(e["image"])};
    if (std::holds_alternative<double>(e["time"])) c.time = std::get<double>(e["time"]);
    c.scenePath = kGltfRefs / c.scene;
    c.imagePath = kGltfRefs / c.image;
    out.push_back(c);
  }
  return out;
}

std::vector<Case> allCases() {
  std::string why;
  std::vector<Case> all = cases(&why);
  if (all.empty()) all.push_back({"", "", 0.0});  // one case that reports why
  for (const auto& entry : std::filesystem::directory_iterator(kOwnModels))
    if (entry.path().extension() == ".gltf") {
      const std::string name = entry.path().stem().string();
      all.push_back({entry.path().filename().string(), "own/" + name + ".png", 0.0, entry.path(),
                     kOwnRefs / (name + ".png")});
    }
  return all;
}

std::string nameOf(const Case& c) {
  std::string name = c.image.empty() ? "manifest" : std::filesystem::path(c.image).stem().string();
  if (c.image.rfind("own/", 0) == 0) name = "own_" + name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

template <typename T, size_t N>
const T* find(const T (&table)[N], const std::string& image) {
  for (const T& row : table)
    if (image == row.image) return &row;
  return nullptr;
}

// The rectangle [x0, x1) x [y0, y1) of `image`, as a picture of its own.
image::Image cropped(const image::Image& image, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
  image::Image out{x1 - x0, y1 - y0, {}, {}};
  for (uint32_t y = y0; y < y1; ++y)
    out.rgb.insert(out.rgb.end(), image.pixel(x0, y), image.pixel(x1, y));
  return out;
}

// The mean signed difference a - b per channel over the pixels outside the rectangle that
// either picture covers.
std::array<double, 3> biasOutside(const image::Image& a, const image::Image& b, const PartDiffers& part) {
  std::array<double, 3> sum{0, 0, 0};
  size_t count = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      if (x >= part.x0 && x < part.x1 && y >= part.y0 && y < part.y1) continue;
      const uint8_t* pa = a.pixel(x, y);
      const uint8_t* pb = b.pixel(x, y);
      if (!(pa[0] | pa[1] | pa[2] | pb[0] | pb[1] | pb[2])) continue;
      for (int c = 0; c < 3; ++c) sum[c] += double(pa[c]) - double(pb[c]);
      ++count;
    }
  for (double& v : sum) v = count ? v / double(count) : 0.0;
  return sum;
}

class GltfConformance : public ::testing::TestWithParam<Case> {};

TEST_P(GltfConformance, MatchesXiteOrSaysWhyNot) {
  const Case& c = GetParam();
  if (c.image.empty()) {
    std::string why;
    cases(&why);
    SKIP_OR_FAIL(why);
  }
  REQUIRE_DEVICE(device);
  auto expected = image::readPng(c.imagePath.string());
  ASSERT_TRUE(expected) << "cannot read " << c.imagePath;
  x3d::ParseResult parsed = x3d::parseFile(c.scenePath.string());
  ASSERT_TRUE(parsed.ok()) << allDiagnostics(parsed.diagnostics);
  scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
  animation.viewport = {expected->width, expected->height};
  scene::animate(animation, c.time);
  scene::DrawList drawList = scene::flatten(parsed.scene, {}, parsed.diagnostics);
  const uint32_t messagesBefore = device->validationMessages();
  image::Image actual = render(*device, drawList, expected->width, expected->height, gpu::Shading::Phong, 4,
                               gpu::TextureFilter::Reference);
  EXPECT_EQ(device->validationMessages(), messagesBefore) << "Vulkan validation messages";
  image::Difference d = image::compare(actual, *expected);
  const Limits global{kMaxMae, kMaxShare, kMaxBias};
  char line[160];
  std::snprintf(line, sizeof line, "{\"%s\", %.3f, %.3f, %.3f},", c.image.c_str(), d.meanAbsoluteError,
                d.shareOver * 100, d.maxAbsBias());
  std::cout << "gltf conformance " << line << "\n";

  const Measured* measured = find(kGltf, c.image);
  const Differs* differs = find(kSpecDiffers, c.image);
  const NotYet* notYet = find(kNotYet, c.image);
  const Measured* open = find(kOpen, c.image);
  const PartDiffers* part = find(kPartDiffers, c.image);
  ASSERT_EQ(int(bool(measured)) + int(bool(differs)) + int(bool(notYet)) + int(bool(open)) + int(bool(part)), 1)
      << c.image << " must be in exactly one table; measured now:\n    " << line;
  if (measured) {
    std::string over = overLimits(d, caseLimits(global, measured->mae, measured->sharePercent, measured->bias));
    EXPECT_TRUE(over.empty()) << c.image << ":" << over << " (now " << line << ")\nimages in "
                              << writeFailureImages("gltf-" + nameOf(c), actual, *expected);
  } else if (open) {
    // No worse than now (10% and a floor of lavapipe's spread between CPUs), still open.
    const Limits now{std::max(open->mae * 1.1, open->mae + kFloorMae), std::max(open->sharePercent * 1.1, open->sharePercent + 0.1) / 100,
                     std::max(open->bias * 1.1, open->bias + kFloorBias)};
    std::string over = overLimits(d, now);
    EXPECT_TRUE(over.empty()) << c.image << " got worse:" << over << " (now " << line << ")\nimages in "
                              << writeFailureImages("gltf-" + nameOf(c), actual, *expected);
    EXPECT_FALSE(overLimits(d, global).empty())
        << c.image << " meets the global limits now: move it to kGltf as " << line;
  } else if (part) {
    ASSERT_TRUE(part->x1 <= actual.width && part->y1 <= actual.height && part->x0 < part->x1 && part->y0 < part->y1);
    const image::Difference inside = image::compare(cropped(actual, part->x0, part->y0, part->x1, part->y1),
                                                    cropped(*expected, part->x0, part->y0, part->x1, part->y1));
    std::snprintf(line, sizeof line, "{\"%s\", %.3f, %.3f, %.3f}", part->inside.image, inside.meanAbsoluteError,
                  inside.shareOver * 100, inside.maxAbsBias());
    std::cout << "gltf conformance " << c.image << " inside its rectangle " << line << "\n";
    std::string over = overLimits(inside, caseLimits(global, part->inside.mae, part->inside.sharePercent, part->inside.bias));
    EXPECT_TRUE(over.empty()) << c.image << " inside its rectangle:" << over << " (now " << line << ")\nimages in "
                              << writeFailureImages("gltf-" + nameOf(c), actual, *expected);
    // Darker outside: metallic 1 against X_ITE's 0, lit by the headlight only.
    const std::array<double, 3> outside = biasOutside(actual, *expected, *part);
    for (int channel = 0; channel < 3; ++channel)
      EXPECT_LT(outside[channel], -10.0) << c.image << " (" << part->why << "): not darker than X_ITE's metallic 0";
  } else if (differs) {
    // The same silhouette: where one picture has the model, so does the other.
    size_t mismatched = 0, covered = 0;
    for (size_t i = 0; i + 2 < actual.rgb.size(); i += 3) {
      const bool a = actual.rgb[i] | actual.rgb[i + 1] | actual.rgb[i + 2];
      const bool b = expected->rgb[i] | expected->rgb[i + 1] | expected->rgb[i + 2];
      mismatched += a != b;
      covered += a || b;
    }
    EXPECT_GT(covered, actual.rgb.size() / 3 / 100) << c.image << ": the model is not drawn";
    EXPECT_LT(double(mismatched), 0.01 * double(actual.rgb.size() / 3))
        << c.image << ": the silhouettes differ; images in " << writeFailureImages("gltf-" + nameOf(c), actual, *expected);
    // Darker: metallic 1 against X_ITE's 0, lit by the headlight only.
    for (int channel = 0; channel < 3; ++channel)
      EXPECT_LT(d.bias[channel], -10.0) << c.image << " (" << differs->why << "): not darker than X_ITE's metallic 0";
  } else {
    if (*notYet->warning) {
      EXPECT_NE(allDiagnostics(parsed.diagnostics).find(notYet->warning), std::string::npos)
          << c.image << " should warn about " << notYet->why << ":\n" << allDiagnostics(parsed.diagnostics);
    }
    EXPECT_FALSE(overLimits(d, global).empty())
        << c.image << " meets the global limits now (" << notYet->why << "): move it to kGltf as " << line;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, GltfConformance, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return nameOf(info.param); });

}  // namespace
