// The Text node -> a flat mesh in the local XY plane facing +Z (ISO/IEC 19775-1, 15.4.2):
// strings decoded from UTF-8, glyphs from Fonts, placed by layoutText.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "scene/drawlist.h"
#include "scene/fonts.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes_flat_geometry.h"

namespace scene {

// UTF-8 -> code points; each malformed sequence (a stray continuation byte, a truncated or
// overlong sequence, a surrogate or a value past U+10FFFF) becomes U+FFFD and counts in
// *invalid.
std::u32string decodeUtf8(std::string_view text, size_t* invalid = nullptr);

// The Text's triangles. Problems (no font, malformed UTF-8, a bad size or justify) are warnings
// at the Text's or FontStyle's line. Stops adding glyphs once the mesh holds more than
// maxTriangles triangles, so an enormous string fails the caller's limit quickly.
Mesh textMesh(const x3d::Text& text, Fonts& fonts, const std::string& sceneFile,
              x3d::Diagnostics& diag, uint64_t maxTriangles = UINT64_MAX);

}  // namespace scene
