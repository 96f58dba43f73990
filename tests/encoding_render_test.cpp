// Every scene of scenes/ as X_ITE writes it in ClassicVRML (tests/encodings/classic) and JSON
// (tests/encodings/json), and in VRML 97 where its nodes allow (tests/encodings/vrml97, made by
// tests/encodings/make_vrml97.py), each plain and gzip-compressed, renders pixel-identical to
// its XML original on the same device.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "image/compare.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace testing_support;

namespace {

namespace fs = std::filesystem;
const fs::path kSource = VKX3D_SOURCE_DIR;

struct Converted {
  fs::path file;      // under tests/encodings
  fs::path original;  // under scenes/
  bool gzip = false;
};

void PrintTo(const Converted& c, std::ostream* os) {
  *os << c.file.parent_path().filename().string() << "/" << c.file.filename().string() << (c.gzip ? " (gzip)" : "");
}

std::vector<Converted> convertedScenes() {
  std::vector<Converted> all;
  for (const char* encoding : {"classic", "json", "vrml97"}) {
    const fs::path dir = kSource / "tests/encodings" / encoding;
    if (!fs::is_directory(dir)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      fs::path original = kSource / "scenes" / (f.stem().string() + ".x3d");
      if (!fs::exists(original)) original = kSource / "scenes/inline" / (f.stem().string() + ".x3d");
      for (bool gzip : {false, true}) all.push_back({f, original, gzip});
    }
  }
  return all;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// At 1.3 s of simulation time: X_ITE writes an animated field's value of the moment it
// converts, not the file's, and at any time after 0 every routed field holds what its ROUTE
// gives it, whatever the file said.
image::Image renderFile(const gpu::Device& device, const fs::path& file, std::string& problems) {
  x3d::ParseResult parsed = x3d::parseFile(file.string());
  if (!parsed.ok()) problems += allDiagnostics(parsed.diagnostics);
  scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
  scene::animate(animation, 1.3);
  scene::DrawList list = scene::flatten(parsed.scene, {}, parsed.diagnostics);
  return render(device, list, 160, 120, gpu::Shading::Phong, 4);
}

class EncodingRender : public testing::TestWithParam<Converted> {};

TEST_P(EncodingRender, LooksExactlyLikeTheXmlOriginal) {
  REQUIRE_DEVICE(device);
  const Converted& c = GetParam();
  ASSERT_TRUE(fs::exists(c.original)) << "no XML original for " << c.file;
  fs::path file = c.file;
  if (c.gzip) {
    // Beside the textures and the files the scene inlines, under a name that says nothing.
    const fs::path dir = testTempDir("encoding_render");
    for (const auto& sibling : fs::directory_iterator(c.file.parent_path()))
      if (sibling.path() != c.file) {
        fs::remove(dir / sibling.path().filename());  // left by an earlier run
        fs::create_symlink(fs::canonical(sibling.path()), dir / sibling.path().filename());
      }
    file = dir / (c.file.stem().string() + ".gz");
    std::ofstream(file, std::ios::binary) << gzipCompressed(readAll(c.file));
  }
  std::string problems;
  uint32_t messagesBefore = device->validationMessages();
  image::Image expected = renderFile(*device, c.original, problems);
  image::Image actual = renderFile(*device, file, problems);
  ASSERT_TRUE(problems.empty()) << problems;
  EXPECT_EQ(device->validationMessages(), messagesBefore) << "Vulkan validation messages";
  ASSERT_EQ(actual.width, expected.width);
  if (actual.rgb != expected.rgb) {
    image::Difference d = image::compare(actual, expected);
    std::string name = c.file.parent_path().filename().string() + "_" + c.file.stem().string();
    std::string where = writeFailureImages(name, actual, expected);
    FAIL() << "differs from " << c.original << ": MAE " << d.meanAbsoluteError << ", max " << d.maxDifference << ", images in " << where;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, EncodingRender, testing::ValuesIn(convertedScenes()),
                         [](const testing::TestParamInfo<Converted>& info) {
                           std::string name = info.param.file.parent_path().filename().string() + "_" +
                                              info.param.file.stem().string() + (info.param.gzip ? "_gzip" : "");
                           for (char& ch : name)
                             if (!std::isalnum(uint8_t(ch))) ch = '_';
                           return name;
                         });

}  // namespace
