#include "scene/text.h"

#include <algorithm>
#include <cmath>

#include "scene/text_layout.h"

namespace scene {

std::u32string decodeUtf8(std::string_view s, size_t* invalid) {
  static constexpr char32_t kSmallest[] = {0, 0x80, 0x800, 0x10000};  // below: overlong
  std::u32string out;
  out.reserve(s.size());
  size_t bad = 0;
  for (size_t i = 0; i < s.size();) {
    const unsigned char b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      out.push_back(b), ++i;
      continue;
    }
    size_t extra = 0;
    char32_t c = 0;
    if ((b & 0xE0) == 0xC0) extra = 1, c = b & 0x1F;
    else if ((b & 0xF0) == 0xE0) extra = 2, c = b & 0x0F;
    else if ((b & 0xF8) == 0xF0) extra = 3, c = b & 0x07;
    size_t k = 1;  // bytes taken: the lead and the continuation bytes that follow it
    for (; extra && k <= extra && i + k < s.size() &&
           (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
         ++k)
      c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    const bool ok = extra && k == extra + 1 && c >= kSmallest[extra] &&
                    !(c >= 0xD800 && c <= 0xDFFF) && c <= 0x10FFFF;
    out.push_back(ok ? c : U'\uFFFD');
    bad += !ok;
    i += k;  // a malformed sequence resumes at the first byte that did not continue it
  }
  if (invalid) *invalid = bad;
  return out;
}

Mesh textMesh(const x3d::Text& text, Fonts& fonts, const std::string& sceneFile,
              x3d::Diagnostics& diag, uint64_t maxTriangles) {
  static const x3d::FontStyle kDefaultStyle;
  const x3d::FontStyle& style = text.fontStyle ? *text.fontStyle : kDefaultStyle;
  const x3d::FileLoc& styleLoc = text.fontStyle ? style.loc : text.loc;
  Mesh mesh;
  if (text.string.empty()) return mesh;
  if (!(style.size > 0.0f) || !std::isfinite(style.size)) {
    diag.warning(styleLoc, "FontStyle size " + std::to_string(style.size) +
                               " is not a positive number; Text not drawn");
    return mesh;
  }
  LayoutParams params{.size = style.size,
                      .spacing = style.spacing,
                      .horizontal = style.horizontal,
                      .leftToRight = style.leftToRight,
                      .topToBottom = style.topToBottom,
                      .length = text.length,
                      .maxExtent = text.maxExtent};
  if (!(style.spacing >= 0.0f) || !std::isfinite(style.spacing)) {
    diag.warning(styleLoc, "FontStyle spacing " + std::to_string(style.spacing) +
                               " is not a number >= 0; 1 used");
    params.spacing = 1.0f;
  }
  std::string unknown;
  params.major = majorAlignment(style, &unknown);
  params.minor = minorAlignment(style, &unknown);
  if (!unknown.empty())
    diag.warning(styleLoc, "FontStyle justify '" + unknown +
                               "' is not FIRST, BEGIN, MIDDLE or END; the default used");

  const Fonts::Face* face = fonts.faceFor(text.fontStyle.get(), sceneFile, styleLoc, diag);
  if (!face) return mesh;

  // Glyphs and their boxes, line by line. Each glyph with an outline adds at least one
  // triangle, so past maxTriangles of them the rest cannot be drawn anyway.
  std::vector<std::vector<uint32_t>> glyphs(text.string.size());
  std::vector<std::vector<GlyphBox>> boxes(text.string.size());
  uint64_t atLeast = 0;
  for (size_t l = 0; l < text.string.size() && atLeast <= maxTriangles; ++l) {
    size_t invalid = 0;
    std::u32string line = decodeUtf8(text.string[l], &invalid);
    if (invalid)
      diag.warning(text.loc, "Text string " + std::to_string(l + 1) + " is not valid UTF-8: " +
                                 std::to_string(invalid) + " malformed sequence(s) drawn as U+FFFD");
    if (style.horizontal && !style.leftToRight) std::reverse(line.begin(), line.end());
    for (char32_t c : line) {
      const uint32_t index = fonts.glyphIndex(face, c);
      const Glyph& g = fonts.glyph(face, index);
      if (!glyphs[l].empty() && style.horizontal)
        boxes[l].back().kerning = fonts.kerning(face, glyphs[l].back(), index);
      glyphs[l].push_back(index);
      boxes[l].push_back({.min = g.outline.min, .max = g.outline.max, .advance = g.advance});
      if (!g.outline.indices.empty() && ++atLeast > maxTriangles) break;
    }
  }

  const TextLayout layout = layoutText(boxes, params);
  const float s = style.size;
  for (const PlacedGlyph& placed : layout.glyphs) {
    const OutlineMesh& outline = fonts.glyph(face, glyphs[placed.line][placed.glyph]).outline;
    if (outline.indices.empty()) continue;
    const uint32_t first = static_cast<uint32_t>(mesh.vertices.size());
    for (const glm::vec2& p : outline.points) {
      const glm::vec2 local = p * s + placed.offset;
      // 15.2.1: the texture's origin is the first string's origin, one font height is one
      // unit in S and T.
      mesh.addVertex({.position = glm::vec3(local, 0.0f),
                      .normal = {0, 0, 1},
                      .faceNormal = {0, 0, 1},
                      .color = glm::vec4(1.0f),
                      .texCoord = (local - layout.firstOrigin) / s});
    }
    for (uint32_t k : outline.indices) mesh.indices.push_back(first + k);
    if (mesh.indices.size() / 3 > maxTriangles) break;
  }
  mesh.computeBounds();
  return mesh;
}

}  // namespace scene
