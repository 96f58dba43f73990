// PointProperties (X3D 4, 12.4.5): what flatten reads, and the points the GPU draws: their
// size with distance, round, one pixel without PointProperties.
#include <gtest/gtest.h>

#include "test_support.h"

using namespace testing_support;

namespace {

std::string point(const std::string& properties, const std::string& where = "0 0 0") {
  return "<Shape><Appearance><Material emissiveColor='1 1 1'/>" + properties +
         "</Appearance><PointSet><Coordinate point='" + where + "'/></PointSet></Shape>";
}

// The lit pixels of row y, and of the whole picture.
int litInRow(const image::Image& img, uint32_t y) {
  int n = 0;
  for (uint32_t x = 0; x < img.width; ++x) n += pixelAt(img, x, y).r > 128;
  return n;
}
int lit(const image::Image& img) {
  int n = 0;
  for (uint32_t y = 0; y < img.height; ++y) n += litInRow(img, y);
  return n;
}

}  // namespace

TEST(PointProperties, FlattenReadsThemAsX_ITEDoes) {
  Flattened f = flattenXml(point("<PointProperties pointSizeScaleFactor='-2' pointSizeMinValue='3' "
                                 "pointSizeMaxValue='9' attenuation='1 -1 0.5'/>"));
  EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
  ASSERT_TRUE(f.list.draws.at(0).pointSize.has_value());
  const scene::Draw::PointSize& p = *f.list.draws[0].pointSize;
  EXPECT_EQ(p.scaleFactor, 0.0f) << "no negative size";
  EXPECT_EQ(p.minValue, 3.0f);
  EXPECT_EQ(p.maxValue, 9.0f);
  EXPECT_EQ(p.attenuation, glm::vec3(1, 0, 0.5f)) << "no negative term";
  EXPECT_FALSE(flattenXml(point("")).list.draws.at(0).pointSize.has_value());
}

TEST(PointProperties, APointIsRoundAndAsWideAsItsSizeSays) {
  REQUIRE_DEVICE(device);
  // 10 pixels, and one more untextured (X_ITE), at the centre of 64x64.
  Flattened f = flattenXml(point("<PointProperties pointSizeScaleFactor='10' pointSizeMaxValue='20'/>"));
  image::Image img = render(*device, f.list, 64, 64, gpu::Shading::Phong, 1);
  const int across = litInRow(img, 32);
  EXPECT_GE(across, 10);
  EXPECT_LE(across, 11);
  EXPECT_GT(lit(img), 70) << "about pi 5.5^2 = 95 pixels";
  EXPECT_LT(lit(img), 115) << "not the 121 of a square";
  EXPECT_EQ(pixelAt(img, 32 - 5, 32 - 5).r, pixelAt(img, 0, 0).r) << "a corner of its square is not drawn";

  Flattened plain = flattenXml(point(""));
  EXPECT_EQ(lit(render(*device, plain.list, 64, 64, gpu::Shading::Phong, 1)), 1) << "one pixel";
}

TEST(PointProperties, AttenuationShrinksFarPointsDownToTheMinimum) {
  REQUIRE_DEVICE(device);
  // 20 / (0.2 d): 10 pixels at the default viewpoint's 10 units (11 untextured), 2 at 50,
  // where the minimum of 4 holds it (5 untextured).
  const std::string props = "<PointProperties pointSizeScaleFactor='20' pointSizeMinValue='4' "
                            "pointSizeMaxValue='30' attenuation='0 0.2 0'/>";
  const int nearRow = litInRow(render(*device, flattenXml(point(props)).list, 64, 64, gpu::Shading::Phong, 1), 32);
  const int farRow = litInRow(render(*device, flattenXml(point(props, "0 0 -40")).list, 64, 64, gpu::Shading::Phong, 1), 32);
  EXPECT_GE(nearRow, 10);
  EXPECT_LE(nearRow, 11);
  EXPECT_GE(farRow, 4);
  EXPECT_LE(farRow, 5);
}
