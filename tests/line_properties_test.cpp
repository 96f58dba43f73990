// LineProperties: the width a Shape's lines get in the DrawList, and the pixels the GPU covers.
#include <gtest/gtest.h>

#include "test_support.h"

using namespace testing_support;

namespace {

std::string lineWith(const std::string& properties, const std::string& points = "-4 0 0 4 0 0") {
  return "<NavigationInfo headlight='false'/><Shape><Appearance><Material emissiveColor='1 1 1'/>" +
         properties + "</Appearance><IndexedLineSet coordIndex='0 1'><Coordinate point='" + points +
         "'/></IndexedLineSet></Shape>";
}

// How many rows of column x (or columns of row y) are lit.
int litRows(const image::Image& img, uint32_t x) {
  int n = 0;
  for (uint32_t y = 0; y < img.height; ++y) n += pixelAt(img, x, y).r > 127;
  return n;
}

}  // namespace

TEST(LineProperties, TheWidthIsTheFactorAtLeastOnePixelWhenApplied) {
  const std::pair<std::string, float> cases[] = {
      {"", 1.0f},
      {"<LineProperties linewidthScaleFactor='3.5'/>", 3.5f},
      {"<LineProperties linewidthScaleFactor='0.25'/>", 1.0f},
      {"<LineProperties/>", 1.0f},
      {"<LineProperties applied='false' linewidthScaleFactor='6'/>", 1.0f},
  };
  for (const auto& [properties, width] : cases) {
    Flattened f = flattenXml(lineWith(properties));
    EXPECT_TRUE(f.parsed.diagnostics.items.empty()) << allDiagnostics(f.parsed.diagnostics);
    ASSERT_EQ(f.list.draws.size(), 1u);
    EXPECT_EQ(f.list.draws[0].lineWidth, width) << properties;
  }
}

TEST(LineProperties, ALinetypeOtherThanSolidIsOneWarningAtItsLine) {
  Flattened f = flattenXml("\n" + lineWith("<LineProperties linetype='3' linewidthScaleFactor='2'/>"));
  ASSERT_EQ(f.parsed.diagnostics.items.size(), 1u) << allDiagnostics(f.parsed.diagnostics);
  EXPECT_EQ(f.parsed.diagnostics.items[0].format(),
            "test.x3d:5: warning: <LineProperties> linetype 3 is not supported; the lines are drawn solid (linetype 1)");
  EXPECT_EQ(f.list.draws.at(0).lineWidth, 2.0f) << "the width still applies";
}

// A horizontal line through the middle of a 64x48 picture covers `width` rows (even widths:
// the line lies on a row boundary, its edges between pixel centres); a vertical
// one `width` columns (the quad is perpendicular to the segment, not along a minor axis).
TEST(LineProperties, AWideLineCoversThatManyPixelsAcross) {
  REQUIRE_DEVICE(device);
  for (int width : {2, 4, 8}) {
    const std::string properties = "<LineProperties linewidthScaleFactor='" + std::to_string(width) + "'/>";
    // The line lies on a row boundary (y = 0 is between rows 23 and 24), so the coverage is whole rows.
    image::Image horizontal = render(*device, flattenXml(lineWith(properties)).list, 64, 48, gpu::Shading::Phong, 1);
    EXPECT_EQ(litRows(horizontal, 32), width) << width;
    image::Image vertical = render(*device, flattenXml(lineWith(properties, "0 -4 0 0 4 0")).list, 64, 48,
                                   gpu::Shading::Phong, 1);
    int columns = 0;
    for (uint32_t x = 0; x < 64; ++x) columns += pixelAt(vertical, x, 24).r > 127;
    EXPECT_EQ(columns, width) << width;
  }
}
