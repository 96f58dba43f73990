#include "scene/fonts.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "scene/geometry.h"

namespace scene {

struct Fonts::Library {
  FT_Library ft = nullptr;
  ~Library() {
    if (ft) FT_Done_FreeType(ft);
  }
};

struct Fonts::Face {
  FT_Face ft = nullptr;
  float unitsPerEm = 1.0f;
  ~Face() {
    if (ft) FT_Done_Face(ft);
  }
};

std::string fontDirectory() {
  const char* dir = std::getenv("VKX3D_FONT_DIR");
  return dir && *dir ? dir : "/usr/share/fonts/truetype/dejavu";
}

// X3D names three generic families (15.2.2); the DejaVu fonts cover the Latin, Greek and
// Cyrillic scripts in all three. The regular and bold files are in fonts-dejavu-core, the
// italic (oblique) ones in fonts-dejavu-extra.
std::string genericFontFile(const std::string& family, const std::string& style) {
  std::string base, italic;
  if (family == "SERIF" || family.empty()) base = "DejaVuSerif", italic = "Italic";
  else if (family == "SANS") base = "DejaVuSans", italic = "Oblique";
  else if (family == "TYPEWRITER") base = "DejaVuSansMono", italic = "Oblique";
  else return {};
  if (style == "BOLD") return base + "-Bold.ttf";
  if (style == "ITALIC") return base + "-" + italic + ".ttf";
  if (style == "BOLDITALIC") return base + "-Bold" + italic + ".ttf";
  return base + ".ttf";
}

namespace {

bool isFontFileName(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".ttf" || ext == ".otf" || ext == ".ttc" || ext == ".woff" || ext == ".woff2";
}

// FT_Outline_Decompose callbacks: contours in font units, Beziers as X_ITE's PolygonText
// flattens them at its default quality (5 points per curve including its start: 4 segments).
constexpr int kCurveSegments = 4;

struct Decomposer {
  std::vector<Contour> contours;
  glm::vec2 at{0.0f};
  float scale = 1.0f;  // font units -> em

  glm::vec2 em(const FT_Vector* v) const { return glm::vec2(float(v->x), float(v->y)) * scale; }
  static Decomposer& of(void* user) { return *static_cast<Decomposer*>(user); }
  void lineTo(glm::vec2 p) {
    if (contours.empty()) contours.emplace_back();
    contours.back().push_back(p);
    at = p;
  }
  static int move(const FT_Vector* to, void* user) {
    Decomposer& d = of(user);
    d.contours.emplace_back();
    d.lineTo(d.em(to));
    return 0;
  }
  static int line(const FT_Vector* to, void* user) {
    of(user).lineTo(of(user).em(to));
    return 0;
  }
  static int conic(const FT_Vector* control, const FT_Vector* to, void* user) {
    Decomposer& d = of(user);
    const glm::vec2 p0 = d.at, p1 = d.em(control), p2 = d.em(to);
    for (int i = 1; i <= kCurveSegments; ++i) {
      const float t = float(i) / kCurveSegments, u = 1 - t;
      d.lineTo(u * u * p0 + 2 * u * t * p1 + t * t * p2);
    }
    return 0;
  }
  static int cubic(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    Decomposer& d = of(user);
    const glm::vec2 p0 = d.at, p1 = d.em(c1), p2 = d.em(c2), p3 = d.em(to);
    for (int i = 1; i <= kCurveSegments; ++i) {
      const float t = float(i) / kCurveSegments, u = 1 - t;
      d.lineTo(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3);
    }
    return 0;
  }
};

}  // namespace

Fonts::Fonts(base::UrlResolver urls)
    : library_(std::make_unique<Library>()), budget_(kEarClipBudget), urls_(std::move(urls)) {}
Fonts::~Fonts() {
  faces_.clear();  // before the library
}

const Fonts::Face* Fonts::load(const std::string& path) {
  auto [it, inserted] = faces_.try_emplace(path);
  if (!inserted) return it->second.get();
  if (!library_->ft && FT_Init_FreeType(&library_->ft) != 0) return nullptr;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return nullptr;
  FT_Face ft = nullptr;
  if (FT_New_Face(library_->ft, path.c_str(), 0, &ft) != 0) return nullptr;
  if (!FT_IS_SCALABLE(ft) || ft->units_per_EM == 0) {
    FT_Done_Face(ft);
    return nullptr;
  }
  FT_Select_Charmap(ft, FT_ENCODING_UNICODE);
  it->second = std::make_unique<Face>();
  it->second->ft = ft;
  it->second->unitsPerEm = float(ft->units_per_EM);
  return it->second.get();
}

const Fonts::Face* Fonts::faceFor(const x3d::FontStyle* style, const std::string& sceneFile,
                                  const x3d::FileLoc& loc, x3d::Diagnostics& diag) {
  auto warnOnce = [&](const std::string& message) {
    if (!warned_.emplace(message, true).second) return;
    diag.warning(loc, message);
  };
  std::vector<std::string> families = style ? style->family : std::vector<std::string>{};
  families.push_back("SERIF");
  std::string styleName = style ? style->style : "PLAIN";
  if (styleName != "PLAIN" && styleName != "BOLD" && styleName != "ITALIC" &&
      styleName != "BOLDITALIC") {
    warnOnce("FontStyle style '" + styleName + "' is not PLAIN, BOLD, ITALIC or BOLDITALIC; PLAIN used");
    styleName = "PLAIN";
  }
  const std::filesystem::path dir = fontDirectory();
  for (const std::string& family : families) {
    if (std::string file = genericFontFile(family, styleName); !file.empty()) {
      if (const Face* face = load((dir / file).string())) return face;
      const std::string plain = genericFontFile(family, "PLAIN");
      if (const Face* face = load((dir / plain).string())) {
        warnOnce("font file " + (dir / file).string() + " not found (Debian: fonts-dejavu-extra); " +
                 family + " " + styleName + " drawn with " + plain);
        return face;
      }
      warnOnce("font file " + (dir / plain).string() +
               " not found (Debian: apt-get install fonts-dejavu-core)");
      continue;
    }
    if (isFontFileName(family)) {
      base::ResolvedUrl path = urls_.resolvePath(family, sceneFile);
      if (!path.ok()) {
        warnOnce("FontStyle family '" + family + "': the font file " + path.path + " is " +
                 path.why(urls_.rootShown()));
        continue;
      }
      if (const Face* face = load(path.path)) return face;
      warnOnce("FontStyle family '" + family + "': cannot read the font file " + path.path);
      continue;
    }
    warnOnce("FontStyle family '" + family +
             "' is not SERIF, SANS, TYPEWRITER or a font file; the next family is used");
  }
  warnOnce("no font could be read; Text not drawn");
  return nullptr;
}

uint32_t Fonts::glyphIndex(const Face* face, char32_t codepoint) const {
  return FT_Get_Char_Index(face->ft, FT_ULong(codepoint));
}

float Fonts::kerning(const Face* face, uint32_t left, uint32_t right) const {
  if (!FT_HAS_KERNING(face->ft)) return 0.0f;
  FT_Vector k{0, 0};
  if (FT_Get_Kerning(face->ft, left, right, FT_KERNING_UNSCALED, &k) != 0) return 0.0f;
  return float(k.x) / face->unitsPerEm;
}

std::vector<Contour> Fonts::contours(const Face* face, uint32_t index, float* advance) {
  // Unscaled and unhinted: the outline as designed, in font units.
  if (FT_Load_Glyph(face->ft, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0)
    return {};
  FT_GlyphSlot slot = face->ft->glyph;
  if (advance) *advance = float(slot->metrics.horiAdvance) / face->unitsPerEm;
  if (slot->format != FT_GLYPH_FORMAT_OUTLINE) return {};
  Decomposer d;
  d.scale = 1.0f / face->unitsPerEm;
  const FT_Outline_Funcs funcs{.move_to = &Decomposer::move, .line_to = &Decomposer::line,
                               .conic_to = &Decomposer::conic, .cubic_to = &Decomposer::cubic,
                               .shift = 0, .delta = 0};
  if (FT_Outline_Decompose(&slot->outline, &funcs, &d) != 0) return {};
  return std::move(d.contours);
}

const Glyph& Fonts::glyph(const Face* face, uint32_t index) {
  auto [it, inserted] = glyphs_.try_emplace({face, index});
  if (inserted) it->second.outline = triangulateOutline(contours(face, index, &it->second.advance), &budget_);
  return it->second;
}

}  // namespace scene
