// Text layout (ISO/IEC 19775-1, 15.2.2 "Text formatting"): where each glyph of a Text node
// goes, from the glyphs' boxes and advances and the FontStyle. Pure arithmetic on em units, no
// fonts, so the justification rules are tested on their own (text_test.cpp).
#pragma once
#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "x3d/nodes_flat_geometry.h"

namespace scene {

enum class Align { First, Begin, Middle, End };

// One glyph as the layout sees it, in em units (the font's height 1): its outline's box (zero
// for an empty glyph such as a space), its advance and the kerning to the glyph after it.
struct GlyphBox {
  glm::vec2 min{0.0f}, max{0.0f};
  float advance = 0.0f;
  float kerning = 0.0f;
};

struct LayoutParams {
  float size = 1.0f;     // FontStyle size: local units per em
  float spacing = 1.0f;  // FontStyle spacing: lines are spacing * size apart
  bool horizontal = true, leftToRight = true, topToBottom = true;
  Align major = Align::Begin, minor = Align::First;
  std::vector<float> length;  // Text length, per line (missing or <= 0: natural)
  float maxExtent = 0.0f;     // <= 0: unlimited
};

// Where a glyph goes: a point p of its outline (em units) lands at p * size + offset.
struct PlacedGlyph {
  uint32_t line = 0;   // index into the Text's strings
  uint32_t glyph = 0;  // index into that line's GlyphBoxes
  glm::vec2 offset{0.0f};
};

struct TextLayout {
  std::vector<PlacedGlyph> glyphs;
  glm::vec2 min{0.0f}, max{0.0f};  // the text's box (local units), glyph outlines and advances
  glm::vec2 firstOrigin{0.0f};     // where the first line starts: the texture's origin (15.2.1)
};

// FontStyle justify (major, minor) with the defaults and the mirroring of leftToRight and
// topToBottom FALSE, as X_ITE reads them. Unknown words are reported in *unknown.
Align majorAlignment(const x3d::FontStyle& style, std::string* unknown = nullptr);
Align minorAlignment(const x3d::FontStyle& style, std::string* unknown = nullptr);

// lines[l] holds line l's glyphs in the order they follow one another along the line: for
// horizontal text right to left (leftToRight FALSE) that is the string reversed.
TextLayout layoutText(const std::vector<std::vector<GlyphBox>>& lines, const LayoutParams& params);

}  // namespace scene
