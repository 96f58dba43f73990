// X3D 4 appearance -> draw state: which material model (Material, UnlitMaterial,
// PhysicalMaterial) with its parameters, which textures feed it, and the alpha mode.
#pragma once
#include <memory>
#include <optional>

#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// The texture nodes a draw samples; null where it has none.
struct AppearanceTextures {
  const x3d::Texture2DNode* surface = nullptr;  // multiplies (or replaces) the base colour
  const x3d::EnvironmentTextureNode* cube = nullptr;  // Appearance.texture, when a cube map
  const x3d::MultiTexture* multi = nullptr;           // ... when a MultiTexture
  bool surfaceFromMaterial = false;  // diffuseTexture or baseTexture: always multiplies
  const x3d::Texture2DNode* emissive = nullptr;
  const x3d::Texture2DNode* metallicRoughness = nullptr;
  const x3d::Texture2DNode* normal = nullptr;
  const x3d::Texture2DNode* occlusion = nullptr;  // PhysicalMaterial's
  bool any() const {
    return surface || cube || multi || emissive || metallicRoughness || normal || occlusion;
  }
};

// The material's parameters, or none (no material node: unlit, white or the vertex colours).
// Fields that vkx3d does not draw get one warning per material node.
std::optional<MaterialParams> materialParams(const x3d::Appearance& appearance,
                                             x3d::Diagnostics& diag);

// X_ITE's rule: a material's own colour texture (Material.diffuseTexture,
// PhysicalMaterial.baseTexture) is used in place of Appearance.texture when both are set.
AppearanceTextures appearanceTextures(const x3d::Appearance& appearance);
// ... with `material` in place of the appearance's own (its backMaterial).
AppearanceTextures appearanceTextures(const x3d::Appearance& appearance,
                                      const x3d::MaterialNode* material);
// Whether a shape of this appearance samples any texture (front or back material): its mesh
// needs texture coordinates.
bool samplesTextures(const x3d::Appearance& appearance);

// Appearance.alphaMode; an unknown value is AUTO with a warning.
AlphaMode alphaMode(const x3d::Appearance& appearance, x3d::Diagnostics& diag);

// A TwoSidedMaterial's back faces with separateBackColor, as a Material of its back* fields
// (flatten draws them as a backMaterial); nullptr for any other material.
std::shared_ptr<x3d::MaterialNode> twoSidedBackMaterial(const x3d::MaterialNode* material);

}  // namespace scene
