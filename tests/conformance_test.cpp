// Conformance with reference images: the course's scenes against ../shared/refs (driven by its
// manifest.json, see its README), and vkx3d's own scenes/ against X_ITE images made with
// ../shared/tools/xite (tests/refs/xite, 300x200; text 600x400). Each scene is rendered at its
// reference's size and compared three ways:
//
//   MAE         mean absolute error over all pixels and channels;
//   share > 16  the fraction of pixels with a channel off by more than 16 levels;
//   bias        the mean signed error per channel over the interior of the surfaces
//               (image::Difference::bias): silhouettes dominate MAE and share, so a lighting
//               term a few percent off everywhere stays under their limits; the bias does not.
//
// Each case must stay within min(the global limit, 3x what it measures today) (kCases below),
// so a change that makes a good case several times worse fails even when it is still under
// the global limit. Cases the renderer cannot draw yet are in the table as Expect::Pending:
// they report their numbers and skip outside CI, and fail in CI, so none lands silently.
//
// Animated references (manifest entries with a "time", kAnimated) are rendered at that
// simulation time (scene::animate, as `vkx3d --time T`) and held to the same limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

#include "image/compare.h"
#include "image/png.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "conformance_limits.h"
#include "test_support.h"
#include "x3d/parser.h"

using namespace testing_support;

namespace {

enum class Expect {
  Pass,     // must meet its limits
  Pending,  // cannot be drawn right yet (see `why`): reports, skips outside CI, fails in CI
};

constexpr gpu::Shading Flat = gpu::Shading::Flat;
constexpr gpu::Shading Gouraud = gpu::Shading::Gouraud;
constexpr gpu::Shading Phong = gpu::Shading::Phong;

// What each case measured on lavapipe when its line was last edited. When a change improves a
// case (or a feature lands for a pending one), run this test and paste the line it prints.
struct Measured {
  const char* scene;    // folder under refs/scenes (course) or scenes/NAME.x3d (own)
  const char* image;    // reference image under refs/ or tests/refs/
  gpu::Shading mode;
  double mae;           // levels of 255
  double sharePercent;  // % of pixels off by more than 16 levels
  double bias;          // largest |per-channel bias|, levels of 255
  Expect expect = Expect::Pass;
  const char* why = "";  // for Expect::Pending: what the renderer lacks
};

// clang-format off
const Measured kCourse[] = {
    // scene              image                                    mode     MAE    >16 %   |bias|
    {"aleatorios",        "xite/aleatorios.png",                   Phong,    0.004,  0.007,   0.000},
    {"linhas_cores",      "xite/linhas_cores.png",                 Phong,    0.223,  0.492,   0.000},
    {"octogono",          "xite/octogono.png",                     Phong,    0.195,  0.350,   0.000},
    {"linhas_cruzes",     "xite/linhas_cruzes.png",                Phong,    0.253,  0.783,   0.000},
    {"varias_linhas",     "xite/varias_linhas.png",                Phong,    0.455,  0.995,   0.000},
    {"circulo",           "xite/circulo.png",                      Phong,    0.091,  0.200,   0.000},
    {"triangulos",        "xite/triangulos.png",                   Phong,    0.018,  0.045,   0.000},
    {"helice",            "xite/helice.png",                       Phong,    0.002,  0.000,   0.000},
    {"pontas",            "xite/pontas.png",                       Phong,    0.000,  0.000,   0.000},
    {"um_triangulo",      "xite/um_triangulo.png",                 Phong,    0.007,  0.013,   0.000},
    {"um_triangulo",      "xite/um_triangulo-flat.png",            Flat,     0.007,  0.013,   0.000},
    {"varios_triangs",    "xite/varios_triangs.png",               Phong,    0.024,  0.048,   0.000},
    {"varios_triangs",    "xite/varios_triangs-flat.png",          Flat,     0.024,  0.048,   0.000},
    {"zoom",              "xite/zoom.png",                         Phong,    0.000,  0.000,   0.000},
    {"zoom",              "xite/zoom-flat.png",                    Flat,     0.000,  0.000,   0.000},
    {"tiras",             "xite/tiras.png",                        Phong,    0.016,  0.063,   0.000},
    {"tiras",             "xite/tiras-flat.png",                   Flat,     0.016,  0.063,   0.000},
    {"letras",            "xite/letras.png",                       Phong,    0.165,  0.272,   0.072},
    {"letras",            "xite/letras-flat.png",                  Flat,     0.165,  0.272,   0.072},
    {"leques",            "xite/leques.png",                       Phong,    0.001,  0.005,   0.000},
    {"leques",            "xite/leques-flat.png",                  Flat,     0.001,  0.005,   0.000},
    {"vertices10",        "xite/vertices10.png",                   Phong,    0.017,  0.080,   0.000},
    {"vertices10",        "xite/vertices10-flat.png",              Flat,     0.017,  0.080,   0.000},
    {"estrela",           "xite/estrela.png",                      Phong,    0.004,  0.008,   0.000},
    {"estrela",           "xite/estrela-flat.png",                 Flat,     0.004,  0.008,   0.000},
    {"bound500",          "xite/bound500.png",                     Phong,    0.540,  0.710,   0.000},
    {"bound500",          "xite/bound500-flat.png",                Flat,     0.540,  0.710,   0.000},
    {"avatar",            "xite/avatar.png",                       Phong,    0.020,  0.053,   0.072},
    {"avatar",            "xite/avatar-flat.png",                  Flat,     0.020,  0.053,   0.072},
    {"girando",           "xite/girando.png",                      Phong,    0.015,  0.042,   0.000},
    {"girando",           "xite/girando-flat.png",                 Flat,     0.015,  0.042,   0.000},
    {"quadrado",          "xite/quadrado.png",                     Phong,    0.015,  0.000,   0.029},
    {"quadrado",          "xite/quadrado-flat.png",                Flat,     0.015,  0.000,   0.029},
    {"flechas",           "xite/flechas.png",                      Phong,    0.032,  0.088,   0.047},
    {"flechas",           "xite/flechas-flat.png",                 Flat,     0.032,  0.088,   0.047},
    {"textura",           "xite/textura.png",                      Phong,    0.106,  0.293,   0.013},
    {"textura",           "xite/textura-flat.png",                 Flat,     0.106,  0.293,   0.013},
    {"texturas",          "xite/texturas.png",                     Phong,    0.005,  0.000,   0.005},
    {"texturas",          "xite/texturas-flat.png",                Flat,     0.005,  0.000,   0.005},
    {"retangulos",        "xite/retangulos.png",                   Phong,    0.020,  0.075,   0.027},
    {"retangulos",        "xite/retangulos-flat.png",              Flat,     0.020,  0.075,   0.027},
    {"transparente",      "xite/transparente.png",                 Phong,    0.015,  0.040,   0.035},
    {"transparente",      "xite/transparente-flat.png",            Flat,     0.015,  0.040,   0.035},
    {"tri_color",         "xite/tri_color.png",                    Phong,    0.003,  0.007,   0.091},
    {"tri_color",         "xite/tri_color-flat.png",               Flat,     0.003,  0.007,   0.091},
    {"tri_textur",        "xite/tri_textur.png",                   Phong,    0.005,  0.007,   0.073},
    {"tri_textur",        "xite/tri_textur-flat.png",              Flat,     0.005,  0.007,   0.073},
    {"dois_tri",          "xite/dois_tri.png",                     Phong,    0.001,  0.000,   0.002},
    {"dois_tri",          "xite/dois_tri-flat.png",                Flat,     0.001,  0.000,   0.002},
    {"tri_trans",         "xite/tri_trans.png",                    Phong,    0.002,  0.000,   0.004},
    {"tri_trans",         "xite/tri_trans-flat.png",               Flat,     0.002,  0.000,   0.004},
    {"difusos",           "xite/difusos.png",                      Phong,    0.005,  0.025,   0.000},
    {"difusos",           "xite/difusos-flat.png",                 Flat,     0.005,  0.025,   0.000},
    {"mineiro",           "xite/mineiro.png",                      Phong,    0.013,  0.024,   0.001},
    {"mineiro",           "xite/mineiro-flat.png",                 Flat,     0.015,  0.024,   0.001},
    {"senoide_difusa",    "xite/senoide_difusa.png",               Phong,    0.010,  0.028,   0.004},
    {"senoide_difusa",    "xite/senoide_difusa-flat.png",          Flat,     0.012,  0.028,   0.008},
    {"senoide_especular", "xite/senoide_especular.png",            Phong,    0.015,  0.028,   0.006},
    {"senoide_especular", "xite/senoide_especular-flat.png",       Flat,     0.017,  0.045,   0.011},
    {"teapot",            "xite/teapot.png",                       Phong,    0.020,  0.055,   0.009},
    {"teapot",            "xite/teapot-flat.png",                  Flat,     0.020,  0.055,   0.009},
    {"coelho",            "xite/coelho.png",                       Phong,    0.116,  0.059,   0.155},
    {"coelho",            "xite/coelho-flat.png",                  Flat,     0.116,  0.059,   0.155},
    {"duas",              "xite/duas.png",                         Phong,    0.015,  0.033,   0.000},
    {"duas",              "xite/duas-flat.png",                    Flat,     0.015,  0.033,   0.000},
    {"outras_duas",       "xite/outras_duas.png",                  Phong,    0.017,  0.047,   0.000},
    {"outras_duas",       "xite/outras_duas-flat.png",             Flat,     0.017,  0.047,   0.000},
    {"caixas",            "xite/caixas.png",                       Phong,    0.021,  0.053,   0.004},
    {"caixas",            "xite/caixas-flat.png",                  Flat,     0.021,  0.053,   0.004},
    {"esferas",           "xite/esferas.png",                      Phong,    0.008,  0.007,   0.039},
    {"esferas",           "xite/esferas-flat.png",                 Flat,     0.012,  0.010,   0.104},
    {"cubo",              "xite/cubo.png",                         Phong,    0.001,  0.000,   0.000},
    {"cubo",              "xite/cubo-flat.png",                    Flat,     0.001,  0.000,   0.000},
    {"cubo2",             "xite/cubo2.png",                        Phong,    0.013,  0.060,   0.012},
    {"cubo2",             "xite/cubo2-flat.png",                   Flat,     0.013,  0.060,   0.012},
    {"moire",             "xite/moire.png",                        Phong,    0.302,  0.042,   0.160},
    {"moire",             "xite/moire-flat.png",                   Flat,     0.302,  0.042,   0.160},
    {"esferas",           "castle/esferas-gouraud.png",            Gouraud,  0.099,  0.112,   0.234},
    {"senoide_difusa",    "castle/senoide_difusa-gouraud.png",     Gouraud,  0.000,  0.000,   0.000},
    {"senoide_especular", "castle/senoide_especular-gouraud.png",  Gouraud,  0.000,  0.000,   0.000},
};

// The manifest's timed entries (X_ITE at fraction = fract(T / cycleInterval)).
const Measured kAnimated[] = {
    // scene              image                                    mode     MAE    >16 %   |bias|
    {"onda",              "xite/onda@t3.png",                      Phong,    0.000,  0.000,   0.000},
    {"onda",              "xite/onda@t12.png",                     Phong,    0.000,  0.000,   0.000},
    {"onda",              "xite/onda-flat@t3.png",                 Flat,     0.000,  0.000,   0.000},
    {"onda",              "xite/onda-flat@t12.png",                Flat,     0.000,  0.000,   0.000},
    {"piramide",          "xite/piramide@t10.png",                 Phong,    0.004,  0.007,   0.020},
    {"piramide",          "xite/piramide@t40.png",                 Phong,    0.004,  0.007,   0.020},
    {"piramide",          "xite/piramide-flat@t10.png",            Flat,     0.004,  0.007,   0.020},
    {"piramide",          "xite/piramide-flat@t40.png",            Flat,     0.004,  0.007,   0.020},
    {"voltas",            "xite/voltas@t1.5.png",                  Phong,    0.012,  0.036,   0.012},
    {"voltas",            "xite/voltas@t6.png",                    Phong,    0.022,  0.054,   0.045},
    {"voltas",            "xite/voltas-flat@t1.5.png",             Flat,     0.012,  0.036,   0.012},
    {"voltas",            "xite/voltas-flat@t6.png",               Flat,     0.022,  0.054,   0.045},
    {"danca",             "xite/danca@t1.png",                     Phong,    0.006,  0.005,   0.044},
    {"danca",             "xite/danca@t5.png",                     Phong,    0.007,  0.008,   0.112},
    {"danca",             "xite/danca-flat@t1.png",                Flat,     0.008,  0.010,   0.021},
    {"danca",             "xite/danca-flat@t5.png",                Flat,     0.010,  0.007,   0.163},
    {"avatar_animado",    "xite/avatar_animado@t0.5.png",          Phong,    0.010,  0.050,   0.053},
    {"avatar_animado",    "xite/avatar_animado@t2.2.png",          Phong,    0.015,  0.075,   0.155},
    {"avatar_animado",    "xite/avatar_animado-flat@t0.5.png",     Flat,     0.010,  0.050,   0.053},
    {"avatar_animado",    "xite/avatar_animado-flat@t2.2.png",     Flat,     0.015,  0.075,   0.155},
};

const Measured kOwn[] = {
    {"headlight",         "xite/headlight.png",                    Phong,    0.015,  0.005,   0.074},
    {"headlight",         "xite/headlight-flat.png",               Flat,     0.025,  0.038,   0.227},
    {"scoped_lights",     "xite/scoped_lights.png",                Phong,    0.022,  0.070,   0.026},
    {"scoped_lights",     "xite/scoped_lights-flat.png",           Flat,     0.022,  0.070,   0.026},
    {"point_spot",        "xite/point_spot.png",                   Phong,    0.014,  0.002,   0.007},
    {"point_spot",        "xite/point_spot-flat.png",              Flat,     0.015,  0.002,   0.007},
    {"two_sided",         "xite/two_sided.png",                    Phong,    0.031,  0.120,   0.026},
    {"crease_angle",      "xite/crease_angle.png",                 Phong,    0.023,  0.048,   0.052},
    {"crease_angle",      "xite/crease_angle-flat.png",            Flat,     0.023,  0.065,   0.051},
    {"vertex_colors",     "xite/vertex_colors.png",                Phong,    0.051,  0.143,   0.077},
    {"vertex_colors",     "xite/vertex_colors-flat.png",           Flat,     0.051,  0.143,   0.077},
    {"transforms",        "xite/transforms.png",                   Phong,    0.039,  0.070,   0.018},
    {"transforms",        "xite/transforms-flat.png",              Flat,     0.039,  0.070,   0.018},
    {"textures",          "xite/textures.png",                     Phong,    0.130,  0.608,   0.015},
    {"textures",          "xite/textures-flat.png",                Flat,     0.130,  0.608,   0.015},
    // ClipPlane (make_node_type_refs.sh). PHONG only: in FLAT, X_ITE leaves the back
    // faces of solid FALSE shapes unlit (black), the insides the planes open on the Sphere and
    // the Box, where the spec lights them as vkx3d does (as two_sided, above).
    {"clip_plane",        "xite/clip_plane.png",                   Phong,    0.112,  0.168,   0.060},
    // LayerSet, Layer and Viewport (make_node_type_refs.sh).
    {"layers",            "xite/layers.png",                       Phong,    0.272,  0.303,   0.217},
    {"layers",            "xite/layers-flat.png",                  Flat,     0.273,  0.307,   0.216},
    // PointProperties (make_node_type_refs.sh). PHONG only: points are unlit.
    {"point_properties",  "xite/point_properties.png",             Phong,    0.610,  0.940,   0.072},
    // MultiTexture, MultiTextureTransform and MultiTextureCoordinate (make_node_type_refs.sh:
    // X_ITE renders each shape alone, in the mode named). No GOURAUD: X_ITE lights an X3D 4
    // Material per pixel in every mode.
    {"multi_texture",     "xite/multi_texture.png",                Phong,    0.114,  0.232,   0.026},
    {"multi_texture",     "xite/multi_texture-flat.png",           Flat,     0.116,  0.233,   0.029},
    // TwoSidedMaterial (make_node_type_refs.sh). PHONG only: X_ITE's FLAT leaves the back
    // faces of solid FALSE shapes unlit (see clip_plane).
    {"two_sided_material", "xite/two_sided_material.png",          Phong,    0.058,  0.173,   0.050},
    // PixelTexture and TextureProperties (make_node_type_refs.sh).
    {"pixel_texture",     "xite/pixel_texture.png",                Phong,    0.085,  0.258,   0.034},
    {"pixel_texture",     "xite/pixel_texture-flat.png",           Flat,     0.085,  0.258,   0.034},
    {"transparency",      "xite/transparency.png",                 Phong,    0.099,  0.108,   0.096},
    {"transparency",      "xite/transparency-flat.png",            Flat,     0.099,  0.108,   0.096},
    // X_ITE departs from 24.4.1 twice for Background: it stretches the last ground colour up to
    // the horizon where X3D leaves the ground open, and it interpolates colours along the
    // chords of a coarse sphere, not by angle. The scene keeps clear of both (see its comment).
    {"background",        "xite/background.png",                   Phong,    0.530,  0.372,   0.120},
    {"background",        "xite/background-flat.png",              Flat,     0.530,  0.372,   0.120},
    {"background_plain",  "xite/background_plain.png",             Phong,    0.007,  0.043,   0.005},
    {"background_plain",  "xite/background_plain-flat.png",        Flat,     0.007,  0.043,   0.005},
    {"fog",               "xite/fog.png",                          Phong,    0.075,  0.157,   0.015},
    {"fog",               "xite/fog-flat.png",                     Flat,     0.075,  0.157,   0.015},
    {"fog_exp",           "xite/fog_exp.png",                      Phong,    0.073,  0.158,   0.014},
    {"fog_exp",           "xite/fog_exp-flat.png",                 Flat,     0.073,  0.158,   0.014},
    {"geometry2d",        "xite/geometry2d.png",                   Phong,    0.148,  0.342,   0.011},
    {"geometry2d",        "xite/geometry2d-flat.png",              Flat,     0.148,  0.342,   0.011},
    {"point_line_sets",   "xite/point_line_sets.png",              Phong,    0.308,  0.580,  25.000},
    {"point_line_sets",   "xite/point_line_sets-flat.png",         Flat,     0.308,  0.580,  25.000},
    // LineProperties (make_node_type_refs.sh). Most of the difference is the bottom row:
    // X_ITE draws a LineProperties line of width 1 (applied FALSE, a factor under 1) thicker
    // than the same line without one; the spec makes them the same, as vkx3d draws them.
    {"line_properties",   "xite/line_properties.png",              Phong,    0.394,  0.960,   0.228},
    {"strips_fans",       "xite/strips_fans.png",                  Phong,    0.040,  0.108,   0.012},
    {"strips_fans",       "xite/strips_fans-flat.png",             Flat,     0.041,  0.110,   0.028},
    {"cone_cylinder",     "xite/cone_cylinder.png",                Phong,    0.029,  0.058,   0.014},
    {"cone_cylinder",     "xite/cone_cylinder-flat.png",           Flat,     0.030,  0.060,   0.015},
    {"concave",           "xite/concave.png",                      Phong,    0.017,  0.047,   0.001},
    {"concave",           "xite/concave-flat.png",                 Flat,     0.017,  0.047,   0.001},
    {"extrusion",         "xite/extrusion.png",                    Phong,    0.030,  0.068,   0.034},
    {"extrusion",         "xite/extrusion-flat.png",               Flat,     0.030,  0.097,   0.024},
    {"elevation_grid",    "xite/elevation_grid.png",               Phong,    0.021,  0.053,   0.061},
    {"elevation_grid",    "xite/elevation_grid-flat.png",          Flat,     0.025,  0.065,   0.072},
    // Text: X_ITE draws SERIF, SANS and TYPEWRITER with Droid Serif, Ubuntu and Ubuntu Mono,
    // vkx3d with DejaVu, so every glyph differs (text.png, under the Text limits below);
    // text-dejavu.png is X_ITE given the DejaVu files themselves (make_text_refs.sh), where
    // only rasterisation and the tessellation of the curves differ.
    {"text",              "xite/text.png",                         Phong,   10.845,  8.622,   6.263},
    {"text",              "xite/text-dejavu.png",                  Phong,    0.349,  0.546,   0.047},
    {"grouping",          "xite/grouping.png",                     Phong,    0.037,  0.060,   0.015},
    {"grouping",          "xite/grouping-flat.png",                Flat,     0.035,  0.064,   0.026},
    {"lod_billboard",     "xite/lod_billboard.png",                Phong,    0.018,  0.034,   0.010},
    {"lod_billboard",     "xite/lod_billboard-flat.png",           Flat,     0.019,  0.039,   0.020},
    {"ortho_viewpoint",   "xite/ortho_viewpoint.png",              Phong,    0.034,  0.061,   0.009},
    {"ortho_viewpoint",   "xite/ortho_viewpoint-flat.png",         Flat,     0.033,  0.072,   0.012},
    {"inline",            "xite/inline.png",                       Phong,    0.007,  0.010,   0.013},
    {"inline",            "xite/inline-flat.png",                  Flat,     0.008,  0.015,   0.019},
    {"prototypes",        "xite/prototypes.png",                   Phong,    0.028,  0.049,   0.006},
    {"prototypes",        "xite/prototypes-flat.png",              Flat,     0.028,  0.049,   0.017},
    // Inline -> ProtoInstance -> Text; X_ITE given the DejaVu files (make_text_refs.sh). What
    // differs is mostly DejaVu's kerning, which X_ITE does not apply ("Proto Text").
    {"inline_proto",      "xite/inline_proto-dejavu.png",          Phong,    0.722,  0.744,   0.065},
    {"inline_proto",      "xite/inline_proto-dejavu-flat.png",     Flat,     0.722,  0.744,   0.065},
    // X3D 4 materials (X_ITE's PBR; these scenes have no EnvironmentLight).
    {"unlit_material",    "xite/unlit_material.png",              Phong,    0.069,  0.138,   0.080},
    {"unlit_material",    "xite/unlit_material-flat.png",         Flat,     0.069,  0.138,   0.080},
    {"physical_material", "xite/physical_material.png",           Phong,    0.049,  0.087,   0.041},
    {"physical_material", "xite/physical_material-flat.png",      Flat,     0.061,  0.088,   0.089},
    {"material_textures", "xite/material_textures.png",           Phong,    0.038,  0.108,   0.014},
    {"material_textures", "xite/material_textures-flat.png",      Flat,     0.040,  0.108,   0.020},
    {"alpha_mode",        "xite/alpha_mode.png",                  Phong,    0.029,  0.000,   0.037},
    {"alpha_mode",        "xite/alpha_mode-flat.png",             Flat,     0.029,  0.000,   0.037},
    // FLAT only: X_ITE's tangent frame from derivatives, which vkx3d uses, is its path for
    // geometry without normals; with normals (PHONG) X_ITE generates per-vertex tangents, which
    // vkx3d does not (measured there: MAE 5.9, 10% of pixels over 16).
    {"normal_texture",    "xite/normal_texture-flat.png",         Flat,     0.097,  0.108,   0.039},
    // A Background's six faces (make_background_refs.sh), also turned by its Transform.
    {"background_faces",  "xite/background_faces.png",            Phong,    0.391,  0.470,   0.236},
    {"background_faces_turned", "xite/background_faces_turned.png", Phong,  0.159,  0.417,   0.033},
    // TextureCoordinateGenerator's modes (make_texture_generation_refs.sh).
    {"texture_generation", "xite/texture_generation.png",        Phong,    0.108,  0.223,   0.034},
    {"texture_generation", "xite/texture_generation-flat.png",   Flat,     0.145,  0.365,   0.053},
    // ComposedCubeMapTexture through COORD and CAMERASPACEREFLECTIONVECTOR (unlit).
    {"cube_map",          "xite/cube_map.png",                    Phong,    0.346,  0.748,   0.103},
    // ImageCubeMapTexture from a 4:3 cross and from a 2:1 panorama.
    {"image_cube_map",    "xite/image_cube_map.png",              Phong,    0.144,  0.403,   0.074},
    // GeneratedCubeMapTexture drawn from inside the scene (update NONE: MAE 12.4, 7.3% over 16).
    {"generated_cube_map", "xite/generated_cube_map.png",        Phong,    0.242,  0.415,   0.220},
    // EnvironmentLight: PhysicalMaterial lit by a cube map alone (make_environment_light_refs.sh).
    // Without the light the PHONG case measured MAE 40.5, 29% over 16.
    {"environment_light", "xite/environment_light.png",           Phong,    0.542,  0.222,   0.300},
    {"environment_light", "xite/environment_light-flat.png",      Flat,     0.533,  0.230,   0.292},
    // TextureBackground: the faces as texture nodes (one repeating, one clamped, one absent).
    {"texture_background", "xite/texture_background.png",        Phong,    0.316,  0.088,   0.142},
    // Shadow maps of a DirectionalLight and a SpotLight (make_shadow_refs.sh). Without the
    // shadows the PHONG case measured MAE 2.40, 3.0% over 16, bias 2.73.
    {"shadows",           "xite/shadows.png",                     Phong,    0.070,  0.068,   0.113},
    {"shadows",           "xite/shadows-flat.png",                Flat,     0.071,  0.073,   0.113},
    // A PointLight's six views (without the shadows: MAE 4.68, 7.6% over 16, bias 4.81).
    {"shadows_point",     "xite/shadows_point.png",               Phong,    0.116,  0.043,   0.056},
    {"shadows_point",     "xite/shadows_point-flat.png",          Flat,     0.116,  0.045,   0.055},
    // The other encodings and what comes with them (a scene name with its extension).
    {"classic_protos.x3dv", "xite/classic_protos.png",            Phong,    0.059,  0.163,   0.189},
    {"classic_protos.x3dv", "xite/classic_protos-flat.png",       Flat,     0.061,  0.160,   0.212},
    {"vrml97.wrl",        "xite/vrml97.png",                      Phong,    0.201,  0.530,   0.026},
    {"vrml97.wrl",        "xite/vrml97-flat.png",                 Flat,     0.200,  0.543,   0.036},
    {"json_scene.x3dj",   "xite/json_scene.png",                  Phong,    0.030,  0.065,   0.029},
    {"json_scene.x3dj",   "xite/json_scene-flat.png",             Flat,     0.031,  0.065,   0.042},
    {"units",             "xite/units.png",                       Phong,    0.031,  0.095,   0.060},
    {"units",             "xite/units-flat.png",                  Flat,     0.034,  0.100,   0.052},
    {"inline_wrl",        "xite/inline_wrl.png",                  Phong,    0.043,  0.118,   0.104},
    {"inline_wrl",        "xite/inline_wrl-flat.png",             Flat,     0.053,  0.113,   0.262},
    {"compressed.x3dvz",  "xite/compressed.png",                  Phong,    0.036,  0.058,   0.042},
    {"compressed.x3dvz",  "xite/compressed-flat.png",             Flat,     0.039,  0.107,   0.063},
    // Events, at the time in the image's name ("@t1.5"). The latch's, the followers' and the
    // script's references step X_ITE's clock from 0 at 1/60 s, its frame rate pinned at 60 (render.mjs
    // pins the clock at T, which shows none of the events before T; X_ITE's dampers step by
    // 1 / the real frame rate): see the scenes' README.
    {"event_utilities",   "xite/event_utilities@t1.5.png",        Phong,    0.020,  0.023,   0.042},
    {"event_utilities",   "xite/event_utilities@t3.5.png",        Phong,    0.019,  0.023,   0.006},
    {"event_utilities",   "xite/event_utilities-flat@t1.5.png",   Flat,     0.021,  0.022,   0.031},
    {"event_utilities",   "xite/event_utilities-flat@t3.5.png",   Flat,     0.021,  0.027,   0.059},
    {"event_latch",       "xite/event_latch@t0.5.png",            Phong,    0.009,  0.010,   0.038},
    {"event_latch",       "xite/event_latch@t2.5.png",            Phong,    0.011,  0.018,   0.043},
    {"event_latch",       "xite/event_latch-flat@t0.5.png",       Flat,     0.009,  0.012,   0.041},
    {"event_latch",       "xite/event_latch-flat@t2.5.png",       Flat,     0.011,  0.020,   0.034},
    {"followers",         "xite/followers@t0.5.png",              Phong,    0.016,  0.022,   0.115},
    {"followers",         "xite/followers@t1.7.png",              Phong,    0.016,  0.032,   0.078},
    {"followers",         "xite/followers-flat@t0.5.png",         Flat,     0.016,  0.020,   0.115},
    {"followers",         "xite/followers-flat@t1.7.png",         Flat,     0.016,  0.028,   0.099},
    {"script_basics",     "xite/script_basics@t1.5.png",          Phong,    0.013,  0.023,   0.071},
    {"script_basics",     "xite/script_basics@t2.5.png",          Phong,    0.015,  0.027,   0.057},
    {"script_basics",     "xite/script_basics-flat@t1.5.png",     Flat,     0.014,  0.038,   0.075},
    {"script_basics",     "xite/script_basics-flat@t2.5.png",     Flat,     0.015,  0.038,   0.062},
    {"script_styles.x3dv", "xite/script_styles@t1.4.png",         Phong,    0.021,  0.072,   0.049},
    {"script_styles.x3dv", "xite/script_styles@t2.2.png",         Phong,    0.022,  0.078,   0.042},
    {"script_styles.x3dv", "xite/script_styles-flat@t1.4.png",    Flat,     0.022,  0.082,   0.055},
    {"script_styles.x3dv", "xite/script_styles-flat@t2.2.png",    Flat,     0.023,  0.075,   0.071},
    {"environment_sensors", "xite/environment_sensors@t1.png",    Phong,    0.009,  0.012,   0.142},
    {"environment_sensors", "xite/environment_sensors@t3.png",    Phong,    0.042,  0.107,   0.064},
    {"environment_sensors", "xite/environment_sensors@t5.png",    Phong,    0.009,  0.012,   0.092},
    {"environment_sensors", "xite/environment_sensors-flat@t1.png", Flat,   0.010,  0.008,   0.102},
    {"environment_sensors", "xite/environment_sensors-flat@t3.png", Flat,   0.044,  0.140,   0.154},
    {"environment_sensors", "xite/environment_sensors-flat@t5.png", Flat,   0.008,  0.007,   0.125},
    // The window-driven scenes before any input (after it: the window test's
    // DraggedTypedAndClickedScenesMatchXiteAfterTheSameInput).
    {"drag_sensors",      "xite/drag_sensors-still.png",          Phong,    0.023,  0.099,   0.283},
    {"drag_sensors",      "xite/drag_sensors-still-flat.png",     Flat,     0.024,  0.099,   0.283},
    {"key_sensors",       "xite/key_sensors-still.png",           Phong,    0.064,  0.094,   0.184},
    {"key_sensors",       "xite/key_sensors-still-flat.png",      Flat,     0.064,  0.094,   0.184},
    {"anchor",            "xite/anchor-still.png",                Phong,    0.004,  0.012,   0.020},
    {"anchor",            "xite/anchor-still-flat.png",           Flat,     0.004,  0.016,   0.023},
};
// clang-format on


struct Case {
  std::string scene;
  std::filesystem::path scenePath;
  std::filesystem::path referencePath;
  std::string reference;  // as in the table
  gpu::Shading shading;
  bool castle = false;
  bool own = false;
  const Measured* measured = nullptr;  // nullptr: not in the table (a failure)
  std::optional<double> time;          // simulation time of an animated reference
  std::string problem;                 // set when the case cannot even be set up
};

const char* modeName(gpu::Shading s) {
  return s == Flat ? "flat" : s == Gouraud ? "gouraud" : "phong";
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " " << modeName(c.shading) << " vs " << c.reference;
}

const std::filesystem::path kRefs = VKX3D_REFS_DIR;
const std::filesystem::path kOwnRefs = VKX3D_SOURCE_DIR "/tests/refs";

std::optional<gpu::Shading> shadingNamed(const std::string& name) {
  if (name == "flat") return Flat;
  if (name == "gouraud") return Gouraud;
  if (name == "phong") return Phong;
  return std::nullopt;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The manifest's static entries ("time": null) or its timed ones, or a problem in `why`.
std::vector<JsonObject> manifestEntries(std::string* why, bool timed) {
  const std::filesystem::path path = kRefs / "manifest.json";
  if (!std::filesystem::exists(path)) {
    *why = "reference data not found: " + path.string();
    return {};
  }
  std::vector<JsonObject> out;
  try {
    for (JsonObject& e : parseFlatJsonArray(readText(path)))
      if (std::holds_alternative<std::nullptr_t>(e["time"]) != timed) out.push_back(std::move(e));
  } catch (const std::exception& e) {
    *why = path.string() + ": " + e.what();
    return {};
  }
  return out;
}

std::vector<JsonObject> staticManifestEntries(std::string* why) { return manifestEntries(why, false); }

std::string textOf(const JsonObject& o, const std::string& key) {
  auto it = o.find(key);
  return it != o.end() && std::holds_alternative<std::string>(it->second)
             ? std::get<std::string>(it->second)
             : std::string();
}

std::vector<Case> cases() {
  std::vector<Case> all;
  std::string why;
  std::vector<JsonObject> entries = staticManifestEntries(&why);
  if (entries.empty()) {
    // One case that reports why, so that a checkout without the references says so.
    all.push_back({.scene = "manifest", .reference = "manifest.json", .shading = Phong,
                   .problem = why.empty() ? "manifest.json lists no static images" : why});
  }
  for (const JsonObject& e : entries) {
    Case c;
    c.scenePath = kRefs / textOf(e, "scene");
    c.scene = c.scenePath.stem().string();
    c.reference = textOf(e, "image");
    c.referencePath = kRefs / c.reference;
    c.castle = textOf(e, "source") == "castle";
    auto shading = shadingNamed(textOf(e, "shading"));
    c.shading = shading.value_or(Phong);
    if (!shading) c.problem = "unknown shading '" + textOf(e, "shading") + "' in manifest.json";
    for (const Measured& m : kCourse)
      if (c.reference == m.image) c.measured = &m;
    if (c.measured && (c.measured->scene != c.scene || c.measured->mode != c.shading))
      c.problem = std::string("kCourse line for ") + c.reference + " says " + c.measured->scene +
                  " " + modeName(c.measured->mode) + ", the manifest " + c.scene + " " +
                  modeName(c.shading);
    all.push_back(c);
  }
  std::string whyTimed;
  for (const JsonObject& e : manifestEntries(&whyTimed, true)) {
    Case c;
    c.scenePath = kRefs / textOf(e, "scene");
    c.scene = c.scenePath.stem().string();
    c.reference = textOf(e, "image");
    c.referencePath = kRefs / c.reference;
    c.shading = shadingNamed(textOf(e, "shading")).value_or(Phong);
    auto time = e.find("time");
    if (time != e.end() && std::holds_alternative<double>(time->second))
      c.time = std::get<double>(time->second);
    else
      c.problem = c.reference + ": \"time\" is not a number in manifest.json";
    for (const Measured& m : kAnimated)
      if (c.reference == m.image) c.measured = &m;
    all.push_back(c);
  }
  // An own reference of an animated scene names its time: "NAME@t2.5.png".
  auto timeIn = [](std::string_view image) -> std::optional<double> {
    size_t at = image.rfind("@t"), dot = image.rfind(".png");
    if (at == std::string_view::npos || dot == std::string_view::npos || dot < at) return std::nullopt;
    return std::stod(std::string(image.substr(at + 2, dot - at - 2)));
  };
  for (const Measured& m : kOwn)
    all.push_back({.scene = std::filesystem::path(m.scene).stem().string(),
                   .scenePath = std::filesystem::path(VKX3D_SOURCE_DIR "/scenes") /
                                (std::string(m.scene).find('.') == std::string::npos
                                     ? std::string(m.scene) + ".x3d"
                                     : std::string(m.scene)),
                   .referencePath = kOwnRefs / m.image,
                   .reference = m.image,
                   .shading = m.mode,
                   .own = true,
                   .measured = &m,
                   .time = timeIn(m.image)});
  return all;
}

// 1.5 -> "1_5": test names allow only letters, digits and underscores.
std::string timeName(double t) {
  std::ostringstream out;
  out << t;
  std::string name = out.str();
  std::replace(name.begin(), name.end(), '.', '_');
  std::replace(name.begin(), name.end(), '-', 'm');
  return name;
}

// A second reference of one scene in one mode, e.g. xite/text-dejavu.png: "_dejavu".
std::string variantName(const Case& c) {
  if (!c.own) return "";
  std::string stem = std::filesystem::path(c.reference).stem().string();
  if (stem.rfind(c.scene, 0) != 0) return "";
  std::string rest = stem.substr(c.scene.size());
  if (size_t at = rest.rfind("@t"); at != std::string::npos) rest.resize(at);  // the time is named apart
  if (rest == "-flat" || rest.empty()) return "";
  std::string name = "_";
  for (char ch : rest.substr(1)) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

// Sphere, Cone, Cylinder and the round 2D nodes: their silhouettes depend on tessellation,
// which differs between renderers.
bool hasRoundPrimitives(const std::filesystem::path& scene) {
  static const std::regex round("<\\s*(Sphere|Cone|Cylinder|Circle2D|Disk2D|Arc2D|ArcClose2D)\\b");
  return std::regex_search(readText(scene), round);
}


// Text compared with another renderer's fonts differs in every glyph: the limits are about 1.5x
// what X_ITE's fonts against DejaVu cost on scenes/text.x3d (MAE 10.8, 8.6% over 16). The
// per-case 3x rule still holds a case drawn with the same fonts (text-dejavu) near its own.
bool hasText(const std::filesystem::path& scene) {
  static const std::regex text("<\\s*Text\\b");
  return std::regex_search(readText(scene), text);
}
constexpr double kMaxMaeText = 16.0;
constexpr double kMaxShareText = 0.13;
constexpr double kMaxBiasText = 10.0;

Limits globalLimits(const Case& c, bool round) {
  if (hasText(c.scenePath)) return {kMaxMaeText, kMaxShareText, kMaxBiasText};
  return {kMaxMae, round ? kMaxShareRound : kMaxShare,
          c.castle && c.shading == Gouraud && round ? kMaxBiasGouraudRound : kMaxBias};
}

Limits caseLimits(const Limits& global, const Measured& m) {
  return caseLimits(global, m.mae, m.sharePercent, m.bias);
}

// The table line that records `d` for this case.
std::string tableLine(const Case& c, const image::Difference& d) {
  char line[256];
  std::snprintf(line, sizeof line, "{\"%s\", \"%s\", %s, %.3f, %.3f, %.3f},", c.scene.c_str(),
                c.reference.c_str(), c.shading == Flat ? "Flat" : c.shading == Gouraud ? "Gouraud" : "Phong",
                d.meanAbsoluteError, d.shareOver * 100, d.maxAbsBias());
  return line;
}

// With VKX3D_REPORT_DIR set (`cmake --build build --target report`), each case leaves its
// three images and one line of results there for tests/make_report.py to lay out.
void writeReportCase(const std::filesystem::path& dir, const std::string& name, const Case& c,
                     const image::Difference& d, const Limits& limits, const std::string& verdict,
                     const image::Image& actual, const image::Image& expected) {
  std::filesystem::create_directories(dir);
  image::writePng((dir / (name + "-vkx3d.png")).string(), actual);
  image::writePng((dir / (name + "-reference.png")).string(), expected);
  image::writePng((dir / (name + "-diff.png")).string(), image::heatMap(actual, expected));
  std::ofstream out(dir / (name + ".tsv"));
  out << std::fixed << std::setprecision(4) << name << "\t" << c.scene << "\t" << modeName(c.shading)
      << "\t" << c.reference << "\t" << verdict << "\t" << d.meanAbsoluteError << "\t"
      << d.shareOver * 100 << "\t" << d.maxAbsBias() << "\t" << limits.mae << "\t"
      << limits.share * 100 << "\t" << limits.bias << "\t" << d.interiorShare * 100 << "\t"
      << (c.measured && c.measured->expect == Expect::Pending ? c.measured->why : "") << "\n";
}

class Conformance : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Conformance, MatchesReference) {
  const Case& c = GetParam();
  if (!c.problem.empty()) {
    if (c.problem.rfind("reference data not found", 0) == 0) SKIP_OR_FAIL(c.problem);
    FAIL() << c.problem;
  }
  if (!std::filesystem::exists(c.scenePath) || !std::filesystem::exists(c.referencePath))
    SKIP_OR_FAIL("reference data not found: " + c.scenePath.string() + " or " +
                 c.referencePath.string());
  REQUIRE_DEVICE(device);

  auto expected = image::readPng(c.referencePath.string());
  ASSERT_TRUE(expected) << "cannot read " << c.referencePath;
  auto parsed = x3d::parseFile(c.scenePath.string());
  ASSERT_TRUE(parsed.ok());
  if (c.time) {  // seen through the reference's viewport (a VisibilitySensor's view)
    scene::Animation animation = scene::prepareAnimation(parsed.scene, parsed.diagnostics);
    animation.viewport = {expected->width, expected->height};
    scene::animate(animation, *c.time);
  }
  auto drawList = scene::flatten(parsed.scene, {}, parsed.diagnostics);
  // Own scenes are written to draw without a single diagnostic, from the parser or from
  // flatten (which reports what it cannot draw as asked). A pending case warns for the
  // reason it is pending, so its warnings go into its report instead of failing it twice.
  std::string ownWarnings;
  if (c.own)
    for (const auto& d : parsed.diagnostics.items) {
      if (c.measured && c.measured->expect == Expect::Pending)
        ownWarnings += "\n    " + d.format();
      else
        ADD_FAILURE() << "own scene warns: " << d.format();
    }

  uint32_t messagesBefore = device->validationMessages();
  // The references' textures were filtered by WebGL on SwiftShader (gpu::TextureFilter):
  // compared with that filter, the rest of texturing is checked to the same limits. The
  // product's trilinear filter is checked against closed forms in appearance_test.
  image::Image actual = render(*device, drawList, expected->width, expected->height, c.shading, 4,
                               gpu::TextureFilter::Reference);
  EXPECT_EQ(device->validationMessages(), messagesBefore) << "Vulkan validation messages";

  const bool round = hasRoundPrimitives(c.scenePath);
  const Limits global = globalLimits(c, round);
  image::Difference d = image::compare(actual, *expected);
  RecordProperty("mae", std::to_string(d.meanAbsoluteError));
  RecordProperty("share_over_16", std::to_string(d.shareOver));
  RecordProperty("max_abs_bias", std::to_string(d.maxAbsBias()));
  RecordProperty("interior_share", std::to_string(d.interiorShare));

  std::string verdict, over;
  if (!c.measured) {
    verdict = "FAIL";
    over = " not in the table";
  } else if (c.measured->expect == Expect::Pending) {
    verdict = "PENDING";
  } else {
    over = overLimits(d, caseLimits(global, *c.measured));
    verdict = over.empty() ? "PASS" : "FAIL";
  }
  std::cout << "conformance " << std::left << std::setw(18) << c.scene << std::setw(8)
            << modeName(c.shading) << std::setw(38) << c.reference << std::right << std::fixed
            << std::setprecision(3) << " MAE " << std::setw(6) << d.meanAbsoluteError
            << "  >16 " << std::setw(6) << d.shareOver * 100 << "%  bias " << std::setw(6)
            << d.maxAbsBias() << "  interior " << std::setprecision(1) << std::setw(5)
            << d.interiorShare * 100 << "%  " << verdict
            << (c.measured && c.measured->expect == Expect::Pending
                    ? std::string(" (") + c.measured->why + ")"
                    : std::string())
            << "\n";

  const std::string name = c.scene + "-" + modeName(c.shading) + (c.castle ? "-castle" : "") +
                           (c.time ? "-t" + timeName(*c.time) : "");
  if (const char* reportDir = std::getenv("VKX3D_REPORT_DIR"))
    writeReportCase(reportDir, name, c, d, c.measured ? caseLimits(global, *c.measured) : global,
                    verdict, actual, *expected);
  if (!c.measured) {
    FAIL() << c.reference << " is not in the table; measured now:\n    " << tableLine(c, d)
           << "\nimages in " << writeFailureImages(name, actual, *expected);
  }
  if (c.measured->expect == Expect::Pending) {
    std::string passesNow = overLimits(d, global).empty()
                                ? " It meets the global limits now: record " + tableLine(c, d) +
                                      " as Expect::Pass."
                                : "";
    SKIP_OR_FAIL("pending: " + std::string(c.measured->why) + "." + passesNow +
                 (ownWarnings.empty() ? "" : " Its warnings:" + ownWarnings));
  }
  if (!over.empty())
    ADD_FAILURE() << c.scene << " " << modeName(c.shading) << " vs " << c.reference << ":" << over
                  << " (table: MAE " << c.measured->mae << ", " << c.measured->sharePercent
                  << "%, bias " << c.measured->bias << "; now " << tableLine(c, d)
                  << ")\nimages in " << writeFailureImages(name, actual, *expected);
}

INSTANTIATE_TEST_SUITE_P(Refs, Conformance, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return info.param.scene + "_" + modeName(info.param.shading) +
                                  (info.param.castle ? "_castle" : "") + variantName(info.param) +
                                  (info.param.time ? "_t" + timeName(*info.param.time) : "");
                         });

// Every table line names a manifest image, so a stale line cannot hide.
TEST(ConformanceTable, EveryCourseLineIsInTheManifest) {
  std::string why;
  std::vector<JsonObject> entries = staticManifestEntries(&why);
  if (entries.empty()) SKIP_OR_FAIL(why);
  for (const Measured& m : kCourse) {
    bool found = std::any_of(entries.begin(), entries.end(),
                             [&](const JsonObject& e) { return textOf(e, "image") == m.image; });
    EXPECT_TRUE(found) << m.image << " is in kCourse but not a static image of manifest.json";
  }
  for (const Measured& m : kCourse)
    EXPECT_EQ(std::count_if(std::begin(kCourse), std::end(kCourse),
                            [&](const Measured& other) { return std::string(other.image) == m.image; }),
              1)
        << m.image << " has more than one line";
  for (const Measured& m : kCourse)
    EXPECT_EQ(m.expect == Expect::Pending, std::string(m.why) != "")
        << m.image << ": a pending case says why, a passing one does not";
}

TEST(ConformanceTable, EveryAnimatedLineIsATimedManifestEntry) {
  std::string why;
  std::vector<JsonObject> entries = manifestEntries(&why, true);
  if (entries.empty()) SKIP_OR_FAIL(why.empty() ? "manifest.json lists no timed images" : why);
  for (const Measured& m : kAnimated) {
    bool found = std::any_of(entries.begin(), entries.end(),
                             [&](const JsonObject& e) { return textOf(e, "image") == m.image; });
    EXPECT_TRUE(found) << m.image << " is in kAnimated but not a timed image of manifest.json";
    EXPECT_EQ(m.expect == Expect::Pending, std::string(m.why) != "")
        << m.image << ": a pending case says why, a passing one does not";
  }
}

TEST(FlatJson, ReadsTheManifestShape) {
  auto objects = parseFlatJsonArray(
      R"( [ {"a": "x\u00e7\"", "n": -1.5e2, "t": null, "b": true}, {} ] )");
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(std::get<std::string>(objects[0]["a"]), "x\xc3\xa7\"");
  EXPECT_EQ(std::get<double>(objects[0]["n"]), -150.0);
  EXPECT_TRUE(std::holds_alternative<std::nullptr_t>(objects[0]["t"]));
  EXPECT_TRUE(std::get<bool>(objects[0]["b"]));
  EXPECT_TRUE(objects[1].empty());
  EXPECT_THROW(parseFlatJsonArray(R"([{"a": {"nested": 1}}])"), std::runtime_error);
  EXPECT_THROW(parseFlatJsonArray("[1] x"), std::runtime_error);
}
