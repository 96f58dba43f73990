// X3D 18.4.3 MultiTexture: up to four 2D textures (stages) combined in order with the colour
// before lighting, as X_ITE's getTextureColor() combines them (its rules decide where the spec
// is silent: a stage's source replaces the texel as the first argument, a missing mode is
// MODULATE, a stage past the last MultiTextureTransform or MultiTextureCoordinate entry takes
// the last one). The shaders combine in lighting.glsl multiTextureColor(), the probe with
// combineStages() here.
#pragma once
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "scene/texture_generation.h"

namespace x3d {
struct Diagnostics;
struct Appearance;
struct MultiTexture;
struct MultiTextureCoordinate;
struct Node;
struct TextureCoordinate;
struct Texture2DNode;
}  // namespace x3d

namespace scene {

// X_ITE's limit, and the texture set's (gpu/gpu_scene.cpp): stages past it are not drawn.
inline constexpr size_t kMaxTextureStages = 4;

// The values are shared.h's TEXTURE_MODE_*, TEXTURE_SOURCE_* and TEXTURE_FUNCTION_*.
enum class TextureMode : uint8_t {
  Replace, Modulate, Modulate2X, Modulate4X, Add, AddSigned, AddSigned2X, AddSmooth, Subtract,
  BlendDiffuseAlpha, BlendTextureAlpha, BlendFactorAlpha, BlendCurrentAlpha,
  ModulateAlphaAddColor, ModulateInvAlphaAddColor, ModulateInvColorAddAlpha, DotProduct3,
  SelectArg1, SelectArg2, Off
};
enum class TextureSource : uint8_t { Default, Diffuse, Specular, Factor };
enum class TextureFunction : uint8_t { Default, Complement, AlphaReplicate };

struct TextureStage {
  int32_t texture = -1;  // into DrawList::textures
  TextureMode mode = TextureMode::Modulate, alphaMode = TextureMode::Modulate;
  TextureSource source = TextureSource::Default;
  TextureFunction function = TextureFunction::Default;
  glm::mat4 textureFromTexCoord{1.0f};  // its TextureTransform (2D affine in a 4x4)
  TextureGeneration texGen = TextureGeneration::None;  // its MultiTextureCoordinate entry's
};

struct MultiTextureParams {
  std::vector<TextureStage> stages;  // at most kMaxTextureStages
  glm::vec4 factor{1.0f};            // color and alpha: the FACTOR source and BLENDFACTORALPHA
};

// The stages of `node` with their modes, sources and functions; textureFor gives a stage's
// index into the DrawList's textures (-1: none, drawn white). Values vkx3d does not know get
// one warning per node and X_ITE's default, as X_ITE reads them.
MultiTextureParams multiTextureParams(const x3d::MultiTexture& node,
                                      const std::function<int32_t(const x3d::Texture2DNode&)>& textureFor,
                                      x3d::Diagnostics& diag);

// Each stage's TextureTransform: the MultiTextureTransform's entry, or the one TextureTransform
// for every stage.
void setStageTransforms(MultiTextureParams& params, const x3d::Appearance& appearance);

// Each stage's coordinates from the geometry's texCoord field: a MultiTextureCoordinate's
// entry (a TextureCoordinateGenerator's mode), or the one generator for every stage. vkx3d
// keeps one set of explicit coordinates per mesh: a stage whose entry is another
// TextureCoordinate than the first one's uses the first, with a warning (returned true).
bool setStageCoordinates(MultiTextureParams& params, const x3d::Node& geometry);

// The colour after every stage: `current` is the colour the stages start from (the material's
// diffuse colour or the vertex colour, with its alpha), `specular` the SPECULAR source's.
// texels[i]: stage i's sample.
glm::vec4 combineStages(const MultiTextureParams& params, std::span<const glm::vec4> texels,
                        glm::vec4 current, glm::vec4 specular);

// The geometry's MultiTextureCoordinate (the composed sets and ElevationGrid), or null.
const x3d::MultiTextureCoordinate* multiTexCoordOf(const x3d::Node& geometry);

// The TextureCoordinate the mesh takes its coordinates from: texCoord, or the first one in a
// MultiTextureCoordinate; null when there is none.
const x3d::TextureCoordinate* explicitTexCoord(const x3d::Node& geometry);

}  // namespace scene
