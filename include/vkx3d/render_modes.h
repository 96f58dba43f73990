// libvkx3d's public API: how a picture is drawn. Shared with the command line, the probe and
// the renderer inside vkx3d; no Vulkan here.
#pragma once

namespace vkx3d {

// Flat: the triangle's own normal at every fragment; Gouraud: lit per vertex, colours
// interpolated; Phong: normals interpolated, lit per fragment (DESIGN.md, shading modes).
enum class Shading { Flat = 0, Gouraud = 1, Phong = 2 };

// Tone mapping, as X_ITE's ToneMapping option (--tone-mapping): each lit fragment's colour
// times the exposure (--exposure), then the operator. None with exposure 1 is the picture
// without either.
enum class ToneMapping { None = 0, AcesNarkowicz = 1, AcesHill = 2, AcesHillExposureBoost = 3, KhrPbrNeutral = 4 };

enum class TextureFilter {
  Trilinear,  // box-filtered mipmaps, bilinear within a level, linear between levels
  // What the reference images' WebGL (ANGLE on SwiftShader) does with X_ITE's default
  // LINEAR_MIPMAP_LINEAR: mipmaps that copy one texel of each 2x2 block, and the nearest
  // texel within a level when minifying. A texture without mipmaps (a LINEAR glTF sampler,
  // TextureProperties generateMipMaps FALSE) keeps its own filter, as that WebGL does. It
  // aliases; it exists so that conformance tests and users comparing with X_ITE images can
  // compare everything else (--texture-filter).
  Reference,
};

}  // namespace vkx3d
