// Fonts for Text: FontStyle family and style -> a font file (the DejaVu fonts for SERIF, SANS
// and TYPEWRITER, or a font file named by path) read with FreeType, and each glyph's outline
// flattened and triangulated once per flatten.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include "base/url_resolver.h"
#include "scene/outline.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes_flat_geometry.h"

namespace scene {

// Where the DejaVu fonts are: $VKX3D_FONT_DIR, else Debian's fonts-dejavu-core directory.
std::string fontDirectory();

// The file for a generic family and style, e.g. ("SANS", "BOLD") -> "DejaVuSans-Bold.ttf";
// empty for a family that is not SERIF, SANS or TYPEWRITER.
std::string genericFontFile(const std::string& family, const std::string& style);

// A glyph in em units (the font's units per em scaled to 1), as the layout and the mesh use it.
struct Glyph {
  OutlineMesh outline;
  float advance = 0.0f;
};

class Fonts {
 public:
  // Font files that a FontStyle names are read through `urls` (--root); the generic
  // families' DejaVu files are vkx3d's own and always read.
  explicit Fonts(base::UrlResolver urls = {});
  ~Fonts();
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  struct Face;
  // The face for a FontStyle (nullptr: the X3D defaults): the first family that loads, else
  // SERIF; nullptr when no font could be read (warned once, at loc). Families that are not
  // generic are font files, relative to sceneFile; one that is neither warns once.
  const Face* faceFor(const x3d::FontStyle* style, const std::string& sceneFile,
                      const x3d::FileLoc& loc, x3d::Diagnostics& diag);
  uint32_t glyphIndex(const Face* face, char32_t codepoint) const;  // 0: .notdef
  float kerning(const Face* face, uint32_t left, uint32_t right) const;  // em
  // The glyph's outline, flattened as X_ITE does (4 segments per Bezier) and triangulated.
  const Glyph& glyph(const Face* face, uint32_t index);
  // The flattened contours glyph() triangulates (empty for a glyph without an outline).
  std::vector<Contour> contours(const Face* face, uint32_t index, float* advance = nullptr);

 private:
  const Face* load(const std::string& path);
  struct Library;
  std::unique_ptr<Library> library_;
  std::map<std::string, std::unique_ptr<Face>> faces_;  // by path; nullptr: unreadable
  std::map<std::pair<const Face*, uint32_t>, Glyph> glyphs_;
  std::unordered_map<std::string, bool> warned_;
  uint64_t budget_;  // ear clipping steps for all glyphs together
  base::UrlResolver urls_;
};

}  // namespace scene
