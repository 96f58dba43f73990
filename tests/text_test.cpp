// Text and FontStyle: UTF-8 decoding, the layout rules (justify, spacing, length, maxExtent,
// horizontal/leftToRight/topToBottom) on made-up glyph boxes, the triangulation of outlines
// with holes (synthetic, and real DejaVu glyphs: the triangles' area equals the outline's), and
// Text nodes through parse and flatten (warnings, limits, defaults).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "scene/flatten.h"
#include "scene/fonts.h"
#include "scene/outline.h"
#include "scene/text.h"
#include "scene/text_layout.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace scene;

namespace {

// Every vertex of a mesh with all its attributes.
std::vector<Vertex> allVertices(const Mesh& m) {
  std::vector<Vertex> out;
  for (size_t i = 0; i < m.vertexCount(); ++i) out.push_back(m.vertex(i));
  return out;
}


// --- UTF-8 --------------------------------------------------------------------------------------

TEST(Utf8, DecodesOneToFourByteSequences) {
  size_t invalid = 99;
  EXPECT_EQ(decodeUtf8("a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80", &invalid), U"a\u00E9\u20AC\U0001F600");
  EXPECT_EQ(invalid, 0u);
}

TEST(Utf8, MalformedSequencesBecomeReplacementCharacters) {
  struct Case {
    const char* bytes;
    std::u32string expected;
    size_t invalid;
  } cases[] = {
      {"a\x80" "b", U"a\uFFFDb", 1},          // stray continuation byte
      {"\xFF\xFE", U"\uFFFD\uFFFD", 2},        // bytes that never occur in UTF-8
      {"\xC0\xAF", U"\uFFFD", 1},              // overlong '/'
      {"\xED\xA0\x80", U"\uFFFD", 1},          // a UTF-16 surrogate
      {"\xF4\x90\x80\x80", U"\uFFFD", 1},      // past U+10FFFF
      {"x\xE2\x82", U"x\uFFFD", 1},            // truncated at the end
      {"\xE2\x82" "A", U"\uFFFDA", 1},         // truncated before an ASCII byte, which is kept
  };
  for (const Case& c : cases) {
    size_t invalid = 0;
    EXPECT_EQ(decodeUtf8(c.bytes, &invalid), c.expected) << c.bytes;
    EXPECT_EQ(invalid, c.invalid) << c.bytes;
  }
}

// --- Layout ---------------------------------------------------------------------------------------

// n glyphs 0.5 wide and 0.7 tall on the baseline, advancing 0.6 em.
std::vector<GlyphBox> glyphs(size_t n) {
  return std::vector<GlyphBox>(n, GlyphBox{.min = {0.0f, 0.0f}, .max = {0.5f, 0.7f}, .advance = 0.6f});
}
float lineExtent(size_t n) { return 0.6f * float(n - 1) + 0.5f; }  // first left to last right edge

const PlacedGlyph& at(const TextLayout& layout, uint32_t line, uint32_t glyph) {
  for (const PlacedGlyph& g : layout.glyphs)
    if (g.line == line && g.glyph == glyph) return g;
  throw std::runtime_error("no such glyph");
}

TEST(TextLayout, BeginFirstStartsTheFirstBaselineAtTheOrigin) {
  LayoutParams p{.size = 2.0f, .spacing = 1.5f};
  TextLayout t = layoutText({glyphs(2), glyphs(3)}, p);
  ASSERT_EQ(t.glyphs.size(), 5u);
  EXPECT_FLOAT_EQ(at(t, 0, 0).offset.x, 0.0f);
  EXPECT_FLOAT_EQ(at(t, 0, 0).offset.y, 0.0f);
  EXPECT_FLOAT_EQ(at(t, 0, 1).offset.x, 0.6f * 2.0f);  // advance * size
  // The second line's baseline is spacing * size lower, starting at x = 0 again.
  EXPECT_FLOAT_EQ(at(t, 1, 0).offset.x, 0.0f);
  EXPECT_FLOAT_EQ(at(t, 1, 0).offset.y, -1.5f * 2.0f);
  EXPECT_FLOAT_EQ(t.max.y, 0.7f * 2.0f);
  EXPECT_FLOAT_EQ(t.max.x, lineExtent(3) * 2.0f);
}

TEST(TextLayout, MajorMiddleCentresAndEndRightAlignsEachLine) {
  for (Align major : {Align::Middle, Align::End}) {
    LayoutParams p{.size = 1.0f, .major = major};
    TextLayout t = layoutText({glyphs(2), glyphs(4)}, p);
    for (uint32_t line : {0u, 1u}) {
      const size_t n = line == 0 ? 2 : 4;
      const float left = at(t, line, 0).offset.x, right = at(t, line, uint32_t(n - 1)).offset.x + 0.5f;
      EXPECT_NEAR(right - left, lineExtent(n), 1e-6);
      if (major == Align::Middle) EXPECT_NEAR(left + right, 0.0f, 1e-6) << "centred on x = 0";
      else EXPECT_NEAR(right, 0.0f, 1e-6) << "ends at x = 0";
    }
  }
}

TEST(TextLayout, MinorJustifyPlacesTheTextBoxVertically) {
  const std::vector<std::vector<GlyphBox>> lines = {glyphs(2), glyphs(2), glyphs(2)};
  LayoutParams p{.size = 1.0f, .spacing = 1.25f};
  p.minor = Align::Begin;  // the top of the box at y = 0
  EXPECT_NEAR(layoutText(lines, p).max.y, 0.0f, 1e-6);
  p.minor = Align::Middle;  // its centre
  TextLayout middle = layoutText(lines, p);
  EXPECT_NEAR(middle.min.y + middle.max.y, 0.0f, 1e-6);
  p.minor = Align::End;  // the last baseline
  EXPECT_NEAR(at(layoutText(lines, p), 2, 0).offset.y, 0.0f, 1e-6);
  p.minor = Align::First;
  EXPECT_NEAR(at(layoutText(lines, p), 0, 0).offset.y, 0.0f, 1e-6);
}

TEST(TextLayout, LengthSpreadsTheGlyphsToTheGivenLength) {
  LayoutParams p{.size = 0.5f, .length = {4.0f, 0.0f}};
  TextLayout t = layoutText({glyphs(3), glyphs(3)}, p);
  EXPECT_NEAR(at(t, 0, 2).offset.x + 0.5f * 0.5f, 4.0f, 1e-5) << "line 0 ends at its length";
  EXPECT_NEAR(at(t, 0, 1).offset.x * 2, at(t, 0, 2).offset.x, 1e-5) << "evenly spaced";
  EXPECT_NEAR(at(t, 1, 2).offset.x + 0.5f * 0.5f, lineExtent(3) * 0.5f, 1e-5) << "0: natural";
}

TEST(TextLayout, MaxExtentCompressesOnlyLinesThatAreTooLong) {
  LayoutParams p{.size = 1.0f, .maxExtent = 2.0f};
  TextLayout t = layoutText({glyphs(6), glyphs(2)}, p);
  const float natural = lineExtent(6);  // 3.5
  ASSERT_GT(natural, 2.0f);
  EXPECT_NEAR(at(t, 0, 5).offset.x + 0.5f, 2.0f, 1e-5) << "the longest line fits maxExtent";
  EXPECT_NEAR(t.max.x - t.min.x, 2.0f, 1e-5);
  // The short line is squeezed by the same spacing change (X_ITE), still starting at 0.
  EXPECT_FLOAT_EQ(at(t, 1, 0).offset.x, 0.0f);
  // A maxExtent the text fits in changes nothing.
  p.maxExtent = 10.0f;
  EXPECT_NEAR(at(layoutText({glyphs(6)}, p), 0, 5).offset.x, 0.6f * 5, 1e-6);
}

TEST(TextLayout, VerticalTextStacksColumnsSpacingApart) {
  LayoutParams p{.size = 2.0f, .spacing = 1.0f, .horizontal = false};
  TextLayout t = layoutText({glyphs(3), glyphs(2)}, p);
  // Down the column one em (size) per glyph.
  EXPECT_NEAR(at(t, 0, 0).offset.y - at(t, 0, 1).offset.y, 2.0f, 1e-6);
  EXPECT_NEAR(at(t, 0, 1).offset.y - at(t, 0, 2).offset.y, 2.0f, 1e-6);
  // The next string is the next column, spacing * size to the right, its top aligned (BEGIN).
  EXPECT_NEAR(at(t, 1, 0).offset.x - at(t, 0, 0).offset.x, 2.0f, 1e-6);
  EXPECT_NEAR(at(t, 1, 0).offset.y, at(t, 0, 0).offset.y, 1e-6);
  // BEGIN: the top of the first glyph at y = 0.
  EXPECT_NEAR(at(t, 0, 0).offset.y + 0.7f * 2.0f, 0.0f, 1e-6);
}

TEST(TextLayout, RightToLeftAndBottomToTopMirrorTheDefaults) {
  x3d::FontStyle style;
  style.leftToRight = false;
  EXPECT_EQ(majorAlignment(style), Align::End) << "BEGIN of a right-to-left line is its right end";
  style.justify = {"END"};
  EXPECT_EQ(majorAlignment(style), Align::Begin);
  style.leftToRight = true;
  style.topToBottom = false;
  style.justify = {};
  EXPECT_EQ(minorAlignment(style), Align::End);
  // topToBottom FALSE: the first string is the lowest line.
  LayoutParams p{.size = 1.0f, .topToBottom = false, .minor = Align::End};
  TextLayout t = layoutText({glyphs(1), glyphs(1)}, p);
  EXPECT_LT(at(t, 0, 0).offset.y, at(t, 1, 0).offset.y);
  EXPECT_NEAR(at(t, 0, 0).offset.y, 0.0f, 1e-6);
}

TEST(TextLayout, UnknownJustifyIsReportedAndDefaulted) {
  x3d::FontStyle style;
  style.justify = {"SIDEWAYS", "MIDDLE"};
  std::string unknown;
  EXPECT_EQ(majorAlignment(style, &unknown), Align::Begin);
  EXPECT_EQ(unknown, "SIDEWAYS");
  EXPECT_EQ(minorAlignment(style), Align::Middle);
  style.justify = {"", ""};  // "" means the default (15.2.2), silently
  unknown.clear();
  EXPECT_EQ(majorAlignment(style, &unknown), Align::Begin);
  EXPECT_EQ(minorAlignment(style, &unknown), Align::First);
  EXPECT_TRUE(unknown.empty());
}

// --- Outlines ---------------------------------------------------------------------------------

double triangleArea(const OutlineMesh& m) {
  double sum = 0;
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const glm::dvec2 a(m.points[m.indices[i]]), b(m.points[m.indices[i + 1]]), c(m.points[m.indices[i + 2]]);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    EXPECT_GE(cross, -1e-9) << "triangle " << i / 3 << " is clockwise";
    sum += cross / 2;
  }
  return sum;
}

Contour square(float x0, float y0, float size, bool clockwise = false) {
  Contour c = {{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}};
  if (clockwise) std::reverse(c.begin(), c.end());
  return c;
}

TEST(Outline, HolesFollowTheNonzeroWindingRule) {
  // A 10x10 square (counter-clockwise) with a 2x2 hole turning the other way, and a 2x2 square
  // turning the same way, which fills nothing new; then a clockwise 10x10 square with a 4x4
  // hole (counter-clockwise) holding a 1x1 island (counter-clockwise again: filled).
  OutlineMesh m = triangulateOutline({square(0, 0, 10), square(2, 2, 2, true), square(6, 2, 2),
                                      square(20, 0, 10, true), square(23, 3, 4),
                                      square(24.5f, 4.5f, 1)});
  EXPECT_NEAR(triangleArea(m), (100 - 4) + (100 - 16 + 1), 1e-4);
  EXPECT_EQ(m.min, glm::vec2(0, 0));
  EXPECT_EQ(m.max, glm::vec2(30, 10));
}

TEST(Outline, HolesSharingTheRightmostColumnStillBridgeInside) {
  // Two holes whose rightmost vertices share x: the second bridge meets the first one's
  // duplicated vertices and must take the copy that opens towards it.
  OutlineMesh m = triangulateOutline({square(0, 0, 10), square(6, 1, 2, true),
                                      square(6, 6, 2, true), square(2, 3.5f, 2, true)});
  EXPECT_NEAR(triangleArea(m), 100 - 12, 1e-4);
}

TEST(Outline, DegenerateContoursAreDropped) {
  EXPECT_TRUE(triangulateOutline({}).indices.empty());
  EXPECT_TRUE(triangulateOutline({{{0, 0}, {1, 1}}, {{0, 0}, {1, 1}, {2, 2}}}).indices.empty());
}

// Fonts: the DejaVu files are a build dependency (Makefile PACKAGES); absent, these skip.
const Fonts::Face* dejavu(Fonts& fonts, const std::string& family, const std::string& style) {
  x3d::FontStyle fs;
  fs.family = {family};
  fs.style = style;
  x3d::Diagnostics diag;
  const Fonts::Face* face = fonts.faceFor(&fs, "", {}, diag);
  return diag.items.empty() ? face : nullptr;
}

TEST(Outline, DejaVuGlyphsWithHolesAndPartsKeepTheirArea) {
  Fonts fonts;
  size_t checked = 0;
  for (const char* family : {"SERIF", "SANS", "TYPEWRITER"})
    for (const char* style : {"PLAIN", "BOLD"}) {
      const Fonts::Face* face = dejavu(fonts, family, style);
      if (!face) SKIP_OR_FAIL(std::string("DejaVu ") + family + " " + style + " not installed");
      for (char32_t c : std::u32string(U"B8%@\u00E9AOQgij&\u00C5\u00D8")) {
        SCOPED_TRACE(std::string(family) + " " + style + " U+" + std::to_string(uint32_t(c)));
        const uint32_t index = fonts.glyphIndex(face, c);
        ASSERT_NE(index, 0u);
        double outlineArea = 0;  // outer contours and holes wind oppositely in TrueType
        for (const Contour& contour : fonts.contours(face, index)) outlineArea += signedArea2(contour) / 2;
        const OutlineMesh& mesh = fonts.glyph(face, index).outline;
        ASSERT_FALSE(mesh.indices.empty());
        EXPECT_NEAR(triangleArea(mesh), std::abs(outlineArea), 1e-5 * std::abs(outlineArea) + 1e-7);
        ++checked;
      }
    }
  EXPECT_EQ(checked, 3u * 2u * 14u);
}

TEST(Fonts, GlyphsAreTriangulatedOncePerFonts) {
  Fonts fonts;
  const Fonts::Face* face = dejavu(fonts, "SANS", "PLAIN");
  if (!face) SKIP_OR_FAIL("DejaVu Sans not installed");
  const uint32_t b = fonts.glyphIndex(face, U'B');
  EXPECT_EQ(&fonts.glyph(face, b), &fonts.glyph(face, b));
  EXPECT_GT(fonts.glyph(face, fonts.glyphIndex(face, U' ')).advance, 0.0f);
  EXPECT_TRUE(fonts.glyph(face, fonts.glyphIndex(face, U' ')).outline.indices.empty());
}

TEST(Fonts, GenericFamiliesNameTheDejaVuFiles) {
  EXPECT_EQ(genericFontFile("SERIF", "PLAIN"), "DejaVuSerif.ttf");
  EXPECT_EQ(genericFontFile("SERIF", "BOLDITALIC"), "DejaVuSerif-BoldItalic.ttf");
  EXPECT_EQ(genericFontFile("SANS", "ITALIC"), "DejaVuSans-Oblique.ttf");
  EXPECT_EQ(genericFontFile("TYPEWRITER", "BOLD"), "DejaVuSansMono-Bold.ttf");
  EXPECT_EQ(genericFontFile("Helvetica", "PLAIN"), "");
}

// --- Text nodes through parse and flatten -----------------------------------------------------

struct Flattened {
  DrawList list;
  x3d::Diagnostics diag;
};
Flattened flattenXml(const std::string& body, uint64_t maxTriangles = 50'000'000) {
  auto parsed = x3d::parseString("<X3D><Scene>" + body + "</Scene></X3D>", "t.x3d");
  EXPECT_TRUE(parsed.ok());
  Flattened f;
  f.diag = parsed.diagnostics;
  f.list = flatten(parsed.scene, {.maxTriangles = maxTriangles}, f.diag);
  return f;
}

bool fontsInstalled() {
  Fonts fonts;
  return dejavu(fonts, "SERIF", "PLAIN") != nullptr;
}

TEST(TextNode, IsAFlatTwoSidedMeshFacingPlusZ) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  Flattened f = flattenXml("<Shape><Text string='\"Hi\"'/></Shape>");
  EXPECT_TRUE(f.diag.items.empty());
  ASSERT_EQ(f.list.draws.size(), 1u);
  EXPECT_FALSE(f.list.draws[0].solid) << "Text solid defaults to FALSE";
  const Mesh& mesh = f.list.meshes[f.list.draws[0].mesh];
  ASSERT_GT(mesh.primitiveCount(), 0u);
  EXPECT_EQ(mesh.bounds.min.z, 0.0f);
  EXPECT_EQ(mesh.bounds.max.z, 0.0f);
  for (const Vertex& v : allVertices(mesh)) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
  // SERIF at size 1: "H" starts near x = 0 and caps are about 0.73 em tall.
  EXPECT_NEAR(mesh.bounds.min.x, 0.0f, 0.15f);
  EXPECT_NEAR(mesh.bounds.max.y, 0.73f, 0.05f);
}

TEST(TextNode, SizeScalesAndSpacingSeparatesLines) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  auto bounds = [](const std::string& style, const std::string& strings) {
    Flattened f = flattenXml("<Shape><Text string='" + strings + "'>" + style + "</Text></Shape>");
    return f.list.meshes.at(0).bounds;
  };
  Bounds one = bounds("", "\"H\""), three = bounds("<FontStyle size='3'/>", "\"H\"");
  EXPECT_NEAR(three.max.y, 3 * one.max.y, 1e-4);
  EXPECT_NEAR(three.max.x - three.min.x, 3 * (one.max.x - one.min.x), 1e-4);
  // Two lines of "H": the second's baseline is spacing * size lower, so its bottom is too.
  Bounds two = bounds("<FontStyle size='2' spacing='1.5'/>", "\"H\" \"H\"");
  EXPECT_NEAR(two.min.y, -1.5f * 2.0f, 1e-4);
}

TEST(TextNode, TextureCoordinatesStartAtTheFirstStringsOriginOneUnitPerSize) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  // BEGIN FIRST: the first string starts at (0, 0), so (s, t) = position / size.
  Flattened f = flattenXml("<Shape><Text string='\"HH\" \"H\"'><FontStyle size='2'/></Text></Shape>");
  for (const Vertex& v : allVertices(f.list.meshes.at(0))) {
    EXPECT_NEAR(v.texCoord.x, v.position.x / 2, 1e-5);
    EXPECT_NEAR(v.texCoord.y, v.position.y / 2, 1e-5);
  }
  // MIDDLE MIDDLE: the first string starts left of x = 0; the texture's origin moves with
  // it, still one unit per size.
  Flattened m = flattenXml("<Shape><Text string='\"HH\" \"H\"'><FontStyle size='2' "
                           "justify='\"MIDDLE\" \"MIDDLE\"'/></Text></Shape>");
  const std::vector<Vertex> vs = allVertices(m.list.meshes.at(0));
  const glm::vec2 origin = glm::vec2(vs[0].position) - vs[0].texCoord * 2.0f;
  EXPECT_LT(origin.x, -0.5f) << "the first line is centred on x = 0";
  for (const Vertex& v : vs) {
    EXPECT_NEAR(v.position.x - v.texCoord.x * 2, origin.x, 1e-4);
    EXPECT_NEAR(v.position.y - v.texCoord.y * 2, origin.y, 1e-4);
  }
}

TEST(TextNode, AFamilyCanNameAFontFile) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  const std::string file = fontDirectory() + "/DejaVuSansMono.ttf";
  Flattened mono = flattenXml("<Shape><Text string='\"iiii\"'><FontStyle family='\"" + file +
                              "\"'/></Text></Shape>");
  Flattened typewriter =
      flattenXml("<Shape><Text string='\"iiii\"'><FontStyle family='\"TYPEWRITER\"'/></Text></Shape>");
  EXPECT_TRUE(mono.diag.items.empty());
  ASSERT_EQ(mono.list.meshes.size(), 1u);
  EXPECT_EQ(mono.list.meshes[0].bounds.max, typewriter.list.meshes.at(0).bounds.max);
}

TEST(TextNode, UnknownFamilyFallsBackWithOneWarning) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  Flattened f = flattenXml(
      "<Shape><Text string='\"a\"'><FontStyle family='\"Nope\"'/></Text></Shape>"
      "<Shape><Text string='\"b\"'><FontStyle family='\"Nope\" \"SANS\"'/></Text></Shape>");
  ASSERT_EQ(f.diag.items.size(), 1u);
  EXPECT_NE(f.diag.items[0].format().find("t.x3d:1: warning: FontStyle family 'Nope'"), std::string::npos)
      << f.diag.items[0].format();
  EXPECT_EQ(f.list.draws.size(), 2u) << "both drawn, with SERIF and SANS";
}

TEST(TextNode, EmptyStringsDrawNothingAndSayNothing) {
  Flattened f = flattenXml("<Shape><Text/></Shape><Shape><Text string='\"\" \"\"'/></Shape>");
  EXPECT_TRUE(f.diag.items.empty());
  EXPECT_TRUE(f.list.draws.empty());
}

TEST(TextNode, MissingFontsWarnAndDrawNothing) {
  ASSERT_EQ(setenv("VKX3D_FONT_DIR", "/nonexistent/fonts", 1), 0);
  Flattened f = flattenXml("<Shape><Text string='\"a\"'/></Shape><Shape><Text string='\"b\"'/></Shape>");
  unsetenv("VKX3D_FONT_DIR");
  EXPECT_TRUE(f.list.draws.empty());
  ASSERT_FALSE(f.diag.items.empty());
  EXPECT_NE(f.diag.items[0].message.find("/nonexistent/fonts/DejaVuSerif.ttf not found"), std::string::npos)
      << f.diag.items[0].message;
  EXPECT_LE(f.diag.items.size(), 2u) << "once per flatten, not once per Text";
}

TEST(TextNode, HugeSizeAndBadNumbersNeverCrash) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  Flattened f = flattenXml(
      "<Shape><Text string='\"big\"'><FontStyle size='1e38'/></Text></Shape>"
      "<Shape><Text string='\"neg\"'><FontStyle size='-1'/></Text></Shape>"
      "<Shape><Text string='\"sp\"'><FontStyle spacing='-2'/></Text></Shape>"
      "<Shape><Text string='\"len\"' length='-5 1e30' maxExtent='-1'/></Shape>");
  std::string all;
  for (const auto& d : f.diag.items) all += d.format() + "\n";
  EXPECT_NE(all.find("size -1.000000 is not a positive number"), std::string::npos) << all;
  EXPECT_NE(all.find("spacing -2.000000 is not a number >= 0"), std::string::npos) << all;
}

TEST(TextNode, AVeryLongStringStopsAtTheTriangleLimit) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  const std::string line(200000, 'B');
  Flattened f = flattenXml("<Shape><Text string='\"" + line + "\"'/></Shape>", 10000);
  EXPECT_TRUE(f.list.draws.empty());
  ASSERT_FALSE(f.diag.items.empty());
  EXPECT_NE(f.diag.items.back().message.find("--max-triangles"), std::string::npos);
}

TEST(TextNode, InvalidUtf8IsDrawnWithReplacementCharactersAndWarned) {
  if (!fontsInstalled()) SKIP_OR_FAIL("DejaVu fonts not installed");
  Flattened f = flattenXml("<Shape>\n<Text string='\"ok\" \"b\xFF" "d\"'/></Shape>");
  ASSERT_EQ(f.diag.items.size(), 1u);
  EXPECT_EQ(f.diag.items[0].format(),
            "t.x3d:2: warning: Text string 2 is not valid UTF-8: 1 malformed sequence(s) drawn as U+FFFD");
  EXPECT_EQ(f.list.draws.size(), 1u);
}

}  // namespace
