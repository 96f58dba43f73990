// The layout rules of ISO/IEC 19775-1 15.2.2 as X_ITE 15 applies them (X3DTextGeometry.js),
// since X_ITE draws the reference images:
//
//  - Horizontal: a line's pen starts at x = 0 and moves by each glyph's advance plus kerning;
//    line k (in topToBottom order) has its baseline k * spacing * size below the first. Major
//    justify BEGIN/FIRST puts the pen start at x = 0, MIDDLE centres and END right-aligns the
//    line's extent (the first glyph's left edge to the last glyph's right edge). Minor justify
//    FIRST puts the first baseline at y = 0, BEGIN the top of the text's box, MIDDLE its centre
//    and END the last baseline.
//  - Vertical (horizontal FALSE): glyphs go down one em each, in columns spacing * size apart;
//    major justify works along the column, minor across the columns.
//  - leftToRight / topToBottom FALSE reverse the order, and mirror justify (BEGIN acts as END).
//  - length and maxExtent change the space between the glyphs, not their size (X_ITE's default
//    TextCompression CHAR_SPACING; the spec allows size or spacing).
#include "scene/text_layout.h"

#include <algorithm>
#include <limits>

namespace scene {
namespace {

Align alignmentOf(const std::string& word, bool normal, bool minor, std::string* unknown) {
  if (word == "FIRST") return normal ? Align::First : Align::End;
  if (word == "BEGIN") return normal ? Align::Begin : Align::End;
  if (word == "MIDDLE") return Align::Middle;
  if (word == "END") return normal ? Align::End : Align::Begin;
  // "" is the spec's way of saying "the default" (15.2.2); anything else is a mistake.
  if (!word.empty() && unknown) *unknown = word;
  return minor ? Align::First : Align::Begin;
}

struct Box {
  glm::vec2 min{std::numeric_limits<float>::max()}, max{std::numeric_limits<float>::lowest()};
  bool empty() const { return min.x > max.x; }
  void add(glm::vec2 lo, glm::vec2 hi) {
    min = glm::min(min, lo);
    max = glm::max(max, hi);
  }
  glm::vec2 lo() const { return empty() ? glm::vec2(0.0f) : min; }
  glm::vec2 hi() const { return empty() ? glm::vec2(0.0f) : max; }
};

float lengthOf(const LayoutParams& p, size_t line) {
  return line < p.length.size() && p.length[line] > 0.0f ? p.length[line] : 0.0f;
}

TextLayout horizontal(const std::vector<std::vector<GlyphBox>>& lines, const LayoutParams& p) {
  const size_t n = lines.size();
  const float s = p.size, sp = p.spacing;
  std::vector<float> charSpacing(n, 0.0f), lineBound(n, 0.0f);
  std::vector<glm::vec2> translation(n);
  Box box;
  for (size_t k = 0; k < n; ++k) {
    const size_t l = p.topToBottom ? k : n - 1 - k;
    const std::vector<GlyphBox>& g = lines[l];
    float xMin = 0, xMax = 0, yMin = 0, yMax = 0;
    if (!g.empty()) {
      yMin = std::numeric_limits<float>::max(), yMax = std::numeric_limits<float>::lowest();
      for (size_t i = 0; i < g.size(); ++i) {
        xMax += i + 1 < g.size() ? g[i].advance + g[i].kerning : g[i].max.x;
        yMin = std::min(yMin, g[i].min.y);
        yMax = std::max(yMax, g[i].max.y);
      }
      xMin = g.front().min.x;
    }
    if (p.major == Align::Begin || p.major == Align::First) xMin = 0;
    glm::vec2 size(xMax - xMin, yMax - yMin);
    lineBound[l] = size.x * s;
    if (float length = lengthOf(p, l)) {
      if (g.size() > 1) charSpacing[l] = (length - lineBound[l]) / float(g.size() - 1);
      lineBound[l] = length;
      size.x = length / s;
    }
    float x = 0;
    if (p.major == Align::Middle) x = -xMin - size.x / 2;
    if (p.major == Align::End) x = -xMin - size.x;
    translation[l] = glm::vec2(x, -float(k) * sp) * s;
    glm::vec2 lo = glm::vec2(xMin, yMin) * s + translation[l];
    box.add(lo, lo + size * s);
  }
  if (p.maxExtent > 0.0f) {
    float extent = n ? *std::max_element(lineBound.begin(), lineBound.end()) : 0.0f;
    if (extent > p.maxExtent) {
      const float r = p.maxExtent / extent;
      for (size_t l = 0; l < n; ++l) {
        if (lines[l].size() > 1)
          charSpacing[l] -= (lineBound[l] - lineBound[l] * r) / float(lines[l].size() - 1);
        translation[l].x *= r;
      }
      if (!box.empty()) box.min.x *= r, box.max.x *= r;
    }
  }
  const glm::vec2 lo = box.lo(), hi = box.hi();
  glm::vec2 minor(0.0f);
  if (p.minor == Align::Begin) minor.y = -hi.y;
  if (p.minor == Align::Middle) minor.y = -(lo.y + hi.y) / 2;
  if (p.minor == Align::End) minor.y = float(n ? n - 1 : 0) * sp * s;

  TextLayout out;
  for (size_t l = 0; l < n; ++l) {
    float pen = 0;
    for (size_t i = 0; i < lines[l].size(); ++i) {
      out.glyphs.push_back({uint32_t(l), uint32_t(i),
                            minor + translation[l] + glm::vec2(pen + float(i) * charSpacing[l], 0)});
      pen += (lines[l][i].advance + lines[l][i].kerning) * s;
    }
  }
  out.min = lo + minor, out.max = hi + minor;
  out.firstOrigin = n ? minor + translation[0] : minor;
  return out;
}

TextLayout vertical(const std::vector<std::vector<GlyphBox>>& lines, const LayoutParams& p) {
  const size_t n = lines.size();
  const float s = p.size, sp = p.spacing;
  std::vector<float> charSpacing(n, 0.0f);
  std::vector<glm::vec2> lineBound(n);
  std::vector<std::vector<glm::vec2>> translation(n);  // per line, per glyph
  Box box;
  for (size_t k = 0; k < n; ++k) {
    const size_t l = p.leftToRight ? k : n - 1 - k;
    const std::vector<GlyphBox>& g = lines[l];
    const size_t count = g.size();
    translation[l].resize(count);
    Box lineBox;
    for (size_t i = 0; i < count; ++i) {
      const glm::vec2 size = g[i].max - g[i].min;
      const size_t number = p.topToBottom ? i : count - 1 - i;  // glyphs down from the top
      translation[l][i] = {(sp - size.x - g[i].min.x) / 2, -float(number)};
      lineBox.add(g[i].min + translation[l][i], g[i].max + translation[l][i]);
    }
    glm::vec2 lo = lineBox.lo(), hi = lineBox.hi(), size = hi - lo;
    const size_t column = p.leftToRight ? l : n - 1 - l;
    const float padding = (sp - size.x) / 2;
    lineBound[l] = glm::vec2(l == 0 ? sp - padding : sp, count ? size.y : 0.0f) * s;
    if (float length = lengthOf(p, l)) {
      if (count > 1) charSpacing[l] = (length - lineBound[l].y) / float(count - 1);
      lineBound[l].y = length;
      size.y = length / s;
      lo.y = hi.y - size.y;
    }
    glm::vec2 shift(float(column) * sp, -hi.y);
    if (p.major == Align::Middle) shift.y = size.y / 2 - hi.y;
    if (p.major == Align::End) shift.y = size.y - hi.y;
    for (glm::vec2& t : translation[l]) t = (t + shift) * s;
    box.add((lo + shift) * s, (lo + size + shift) * s);
  }
  if (p.maxExtent > 0.0f) {
    float extent = 0;
    for (const glm::vec2& b : lineBound) extent = std::max(extent, b.y);
    if (extent > p.maxExtent) {
      const float r = p.maxExtent / extent;
      for (size_t l = 0; l < n; ++l) {
        const float squeeze = lineBound[l].y - lineBound[l].y * r;
        if (lines[l].size() > 1) charSpacing[l] -= squeeze / float(lines[l].size() - 1);
        for (glm::vec2& t : translation[l])
          t.y -= p.major == Align::Middle ? squeeze / 2 : p.major == Align::End ? squeeze : 0.0f;
      }
      if (!box.empty()) box.min.y *= r, box.max.y *= r;
    }
  }
  const glm::vec2 lo = box.lo(), hi = box.hi();
  glm::vec2 minor(-lo.x, 0.0f);
  if (p.minor == Align::Middle) minor.x = -lo.x - (hi.x - lo.x) / 2;
  if (p.minor == Align::End) minor.x = -hi.x;

  TextLayout out;
  for (size_t l = 0; l < n; ++l) {
    const size_t count = lines[l].size();
    for (size_t i = 0; i < count; ++i) {
      const size_t number = p.topToBottom ? i : count - 1 - i;
      out.glyphs.push_back({uint32_t(l), uint32_t(i),
                            minor + translation[l][i] -
                                glm::vec2(0, float(number) * charSpacing[l])});
    }
  }
  out.min = lo + minor, out.max = hi + minor;
  out.firstOrigin = n && !translation[0].empty() ? out.glyphs.front().offset : minor;
  return out;
}

}  // namespace

Align majorAlignment(const x3d::FontStyle& f, std::string* unknown) {
  const bool normal = f.horizontal ? f.leftToRight : f.topToBottom;
  if (f.justify.empty()) return normal ? Align::Begin : Align::End;
  return alignmentOf(f.justify[0], normal, false, unknown);
}

Align minorAlignment(const x3d::FontStyle& f, std::string* unknown) {
  const bool normal = f.horizontal ? f.topToBottom : f.leftToRight;
  if (f.justify.size() < 2) return normal ? Align::First : Align::End;
  return alignmentOf(f.justify[1], normal, true, unknown);
}

TextLayout layoutText(const std::vector<std::vector<GlyphBox>>& lines, const LayoutParams& p) {
  return p.horizontal ? horizontal(lines, p) : vertical(lines, p);
}

}  // namespace scene
