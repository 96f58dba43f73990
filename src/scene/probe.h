// The pixel probe (--probe X,Y): why a pixel has its colour. For the frontmost triangle under
// the pixel's centre it evaluates the lighting equation (scene/lighting.h) term by term, in
// each shading mode, and sets it beside the colour the GPU rendered there.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/render_modes.h"
#include "image/image.h"
#include "scene/drawlist.h"
#include "scene/image_based_light.h"
#include "scene/raycast.h"

namespace probe {

// One light's contribution; the terms already include atten * spot * IL (the light's colour),
// so a light's `total` is ambient + diffuse + specular and the colour is emissive + SUM totals.
struct LightTerm {
  int index = -1;  // into DrawList::lights; -1: the headlight
  scene::LightType type = scene::LightType::Directional;
  glm::vec3 location{0}, direction{0};  // world space (what the light's type uses)
  float NdotL = 0, NdotH = 0;
  float attenuation = 1, spot = 1;
  glm::vec3 ambient{0}, diffuse{0}, specular{0};
  // A light with shadows TRUE (scene::shadowAt): the shadow caster its map holds on the way
  // from the point to the light, and the share of the 3x3 map texels around the point that
  // shadow it (X_ITE's filter); shadowIntensity times that share is taken from the diffuse and
  // specular terms above.
  bool castsShadows = false;
  float shadowIntensity = 0;
  std::optional<scene::DrawOrigin> blocker;  // none: nothing in between
  float blockerDistance = 0;                 // from the point, world units
  bool shadowed = false;                     // the blocker lies beyond the bias
  float coverage = 0;                        // 0 to 1: the texels that shadow the point
  glm::vec3 total() const { return ambient + diffuse + specular; }
};

// The equation in one shading mode. Flat and Phong: at the fragment, with `normal`. Gouraud:
// at the triangle's three vertices, interpolated; the terms are the interpolated per-vertex
// terms, and the colour is the interpolation of the per-vertex colours clamped to [0, 1].
struct ModeResult {
  vkx3d::Shading mode;
  std::vector<glm::vec3> normals;  // 1 (flat, Phong) or 3 (Gouraud: at the vertices)
  std::vector<LightTerm> lights;
  // An EnvironmentLight's part (scene/image_based_light.h), linear: where one reaches a
  // PhysicalMaterial.
  std::optional<scene::EnvironmentTerms> environment;
  glm::vec3 color{0};              // after fog
};

struct Result {
  uint32_t x = 0, y = 0;
  std::optional<scene::Hit> hit;  // none: the ray hits no triangle (the background)
  scene::DrawOrigin origin;
  bool lit = false;               // has a Material
  std::optional<scene::MaterialParams> material;
  glm::vec3 diffuseColor{0};      // OD as used: Material, or the interpolated vertex colour
  bool vertexColor = false, textured = false, fog = false;
  // With a texture: its texel at the point, bilinear at level 0 (the GPU filters through the
  // mipmaps, so where the texture is minified the two differ), and whether it modulates (1 or
  // 2 channels) or replaces the colour (3 or 4).
  glm::vec4 texel{1.0f};
  glm::vec2 texCoord{0.0f};
  scene::TextureGeneration texGen = scene::TextureGeneration::None;  // made per fragment
  bool textureModulates = false;
  // The texture is a GeneratedCubeMapTexture's, drawn on the GPU: its texels are not known
  // here, and `texel` stands in as white.
  bool texelOnGpu = false;
  // A MultiTexture's stages, combined into OD (Gouraud: into the lit colour, as X_ITE does);
  // each stage's texel at the point, bilinear at level 0 like `texel`.
  std::vector<glm::vec4> stageTexels;
  bool linesOrPoints = false;     // the scene has lines or points, which the probe ignores
  // A nearer surface that a ClipPlane cuts away at this pixel (the ray went on to `hit`).
  struct Clipped {
    scene::DrawOrigin surface;
    scene::ClipPlaneInstance plane;
  };
  std::optional<Clipped> clipped;
  // The scene has a LayerSet: the layer of the surface hit (its LayerSet index, 0 the root
  // nodes), which was seen through that layer's own camera and lit by its headlight.
  std::optional<uint32_t> layer;
  glm::vec3 emissive{0};
  std::vector<ModeResult> modes;  // flat, Gouraud, Phong
  vkx3d::Shading renderedMode = vkx3d::Shading::Phong;
  glm::ivec3 rendered{0};         // levels read back from the image

  const ModeResult& mode(vkx3d::Shading s) const;
};

Result probe(const scene::DrawList& drawList, const image::Image& picture, vkx3d::Shading rendered,
             uint32_t x, uint32_t y);

// 8-bit levels of a colour, as a UNORM target stores it.
glm::ivec3 toLevels(glm::vec3 c);

std::string formatText(const Result& r, const std::string& sceneFile);
std::string formatJson(const std::vector<Result>& results);

}  // namespace probe
