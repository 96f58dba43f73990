#include "scene/materials.h"

#include <algorithm>

namespace scene {

std::optional<MaterialParams> materialParams(const x3d::Appearance& appearance,
                                             x3d::Diagnostics& diag) {
  const x3d::MaterialNode* node = appearance.material.get();
  if (!node) return std::nullopt;
  MaterialParams p{.transparency = std::clamp(node->transparency, 0.0f, 1.0f)};
  if (node->kind == x3d::NodeKind::Material) {
    const auto* m = &x3d::as<x3d::Material>(*node);
    p.model = MaterialModel::Phong;
    p.diffuseColor = m->diffuseColor;
    p.specularColor = m->specularColor;
    p.emissiveColor = m->emissiveColor;
    p.shininess = m->shininess;
    p.ambientIntensity = m->ambientIntensity;
    p.normalScale = m->normalScale;
    const char* ignored = m->ambientTexture     ? "ambientTexture"
                          : m->specularTexture  ? "specularTexture"
                          : m->shininessTexture ? "shininessTexture"
                          : m->occlusionTexture ? "occlusionTexture"
                                                : nullptr;
    if (ignored)
      diag.warning(m->loc, std::string("<Material> ") + ignored +
                               " is not drawn (vkx3d draws diffuseTexture, emissiveTexture and "
                               "normalTexture)");
  } else if (node->kind == x3d::NodeKind::UnlitMaterial) {
    p.model = MaterialModel::Unlit;
    p.emissiveColor = x3d::as<x3d::UnlitMaterial>(*node).emissiveColor;
  } else if (node->kind == x3d::NodeKind::PhysicalMaterial) {
    const auto* ph = &x3d::as<x3d::PhysicalMaterial>(*node);
    p.model = MaterialModel::Physical;
    p.diffuseColor = ph->baseColor;
    p.emissiveColor = ph->emissiveColor;
    // X_ITE clamps both to [0, 1], as glTF requires.
    p.metallic = std::clamp(ph->metallic, 0.0f, 1.0f);
    p.roughness = std::clamp(ph->roughness, 0.0f, 1.0f);
    p.normalScale = ph->normalScale;
    p.occlusionStrength = std::clamp(ph->occlusionStrength, 0.0f, 1.0f);  // glTF's range
  }
  return p;
}

AppearanceTextures appearanceTextures(const x3d::Appearance& appearance) {
  return appearanceTextures(appearance, appearance.material.get());
}

AppearanceTextures appearanceTextures(const x3d::Appearance& appearance,
                                      const x3d::MaterialNode* node) {
  AppearanceTextures t{.surface = appearance.texture.get(),
                       .cube = appearance.cubeTexture.get(),
                       .multi = appearance.multiTexture.get()};
  auto own = [&](const std::shared_ptr<x3d::Texture2DNode>& texture) {
    if (texture) {
      t.surface = texture.get();
      t.cube = nullptr;
      t.multi = nullptr;
      t.surfaceFromMaterial = true;
    }
  };
  const x3d::NodeKind kind = node ? node->kind : x3d::NodeKind::Other;
  if (kind == x3d::NodeKind::Material) {
    const auto* m = &x3d::as<x3d::Material>(*node);
    own(m->diffuseTexture);
    t.emissive = m->emissiveTexture.get();
    t.normal = m->normalTexture.get();
  } else if (kind == x3d::NodeKind::UnlitMaterial) {
    // X_ITE: the emissiveTexture is UnlitMaterial's own colour texture, like diffuseTexture.
    own(x3d::as<x3d::UnlitMaterial>(*node).emissiveTexture);
  } else if (kind == x3d::NodeKind::PhysicalMaterial) {
    const auto* ph = &x3d::as<x3d::PhysicalMaterial>(*node);
    own(ph->baseTexture);
    t.emissive = ph->emissiveTexture.get();
    t.metallicRoughness = ph->metallicRoughnessTexture.get();
    t.normal = ph->normalTexture.get();
    t.occlusion = ph->occlusionTexture.get();
  }
  return t;
}

bool samplesTextures(const x3d::Appearance& appearance) {
  return appearanceTextures(appearance).any() ||
         (appearance.backMaterial &&
          appearanceTextures(appearance, appearance.backMaterial.get()).any());
}

AlphaMode alphaMode(const x3d::Appearance& appearance, x3d::Diagnostics& diag) {
  const std::string& mode = appearance.alphaMode;
  if (mode == "AUTO") return AlphaMode::Auto;
  if (mode == "OPAQUE") return AlphaMode::Opaque;
  if (mode == "MASK") return AlphaMode::Mask;
  if (mode == "BLEND") return AlphaMode::Blend;
  diag.warning(appearance.loc, "<Appearance> alphaMode '" + mode +
                                   "' is not AUTO, OPAQUE, MASK or BLEND; using AUTO");
  return AlphaMode::Auto;
}

std::shared_ptr<x3d::MaterialNode> twoSidedBackMaterial(const x3d::MaterialNode* node) {
  if (!node || node->typeName != "TwoSidedMaterial") return nullptr;
  const auto& twoSided = static_cast<const x3d::TwoSidedMaterial&>(*node);
  if (!twoSided.separateBackColor) return nullptr;
  auto back = std::make_shared<x3d::Material>();
  back->typeName = twoSided.typeName;  // its name and place in the file, for messages
  back->kind = x3d::NodeKind::Material;
  back->loc = twoSided.loc;
  back->version = twoSided.version;
  back->ambientIntensity = twoSided.backAmbientIntensity;
  back->diffuseColor = twoSided.backDiffuseColor;
  back->emissiveColor = twoSided.backEmissiveColor;
  back->shininess = twoSided.backShininess;
  back->specularColor = twoSided.backSpecularColor;
  back->transparency = twoSided.backTransparency;
  return back;
}

}  // namespace scene
