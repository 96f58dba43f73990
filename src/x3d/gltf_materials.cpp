#include "x3d/gltf_materials.h"

#include <cmath>
#include <glm/glm.hpp>

#include "base/data_url.h"

namespace x3d::detail::gltf {

using syntax::Element;

bool usesTextures(const tinygltf::Material* m) {
  return m && (m->pbrMetallicRoughness.baseColorTexture.index >= 0 ||
               m->pbrMetallicRoughness.metallicRoughnessTexture.index >= 0 || m->normalTexture.index >= 0 ||
               m->occlusionTexture.index >= 0 || m->emissiveTexture.index >= 0);
}

namespace {

// The set a texture reads: KHR_texture_transform's texCoord overrides the textureInfo's.
template <class Info>
int setOf(const Info& info) {
  if (auto t = info.extensions.find("KHR_texture_transform"); t != info.extensions.end() && t->second.Has("texCoord"))
    return t->second.Get("texCoord").GetNumberAsInt();
  return info.texCoord;
}

}  // namespace

int texCoordSet(const tinygltf::Material* m) {
  if (!m) return 0;
  const tinygltf::PbrMetallicRoughness& pbr = m->pbrMetallicRoughness;
  if (pbr.baseColorTexture.index >= 0) return setOf(pbr.baseColorTexture);
  if (pbr.metallicRoughnessTexture.index >= 0) return setOf(pbr.metallicRoughnessTexture);
  if (m->normalTexture.index >= 0) return setOf(m->normalTexture);
  if (m->occlusionTexture.index >= 0) return setOf(m->occlusionTexture);
  if (m->emissiveTexture.index >= 0) return setOf(m->emissiveTexture);
  return 0;
}

// The Appearance of material `index` (-1: glTF's default material), DEF'd once and USEd by
// every other primitive of that material.
Element MaterialMapper::appearance(int index) {
  if (auto it = appearances_.find(index); it != appearances_.end()) {
    Element use = tree_.element("Appearance");
    tree_.set(use, "USE", it->second);
    return use;
  }
  const std::string path = "materials[" + std::to_string(index) + "]";
  const tinygltf::Material* m = index >= 0 && size_t(index) < model_.materials.size() ? &model_.materials[size_t(index)] : nullptr;
  if (index >= 0 && !m) tree_.warn(path, "no such material; the default material is used");
  Element a = tree_.element("Appearance");
  std::string def = tree_.defNameOr(m ? m->name : "", index >= 0 ? "Material" + std::to_string(index + 1) : "DefaultMaterial");
  tree_.set(a, "DEF", def);
  appearances_[index] = def;
  tree_.set(a, "alphaMode", m && !m->alphaMode.empty() ? m->alphaMode : "OPAQUE");
  if (m && m->alphaMode == "MASK") tree_.set(a, "alphaCutoff", numbers({m->alphaCutoff}));
  if (!m) {
    // glTF 3.9.1: "the default material ... all the default values of material apply":
    // metallic 1, roughness 1. (X_ITE makes it metallic 0.)
    Element physical = tree_.element("PhysicalMaterial");
    a.children.push_back(std::move(physical));
    return a;
  }
  const tinygltf::PbrMetallicRoughness& pbr = m->pbrMetallicRoughness;
  const std::vector<double>& base = pbr.baseColorFactor;
  const double alpha = base.size() == 4 ? base[3] : 1.0;
  const bool unlit = m->extensions.count("KHR_materials_unlit") > 0;
  Element material = tree_.element(unlit ? "UnlitMaterial" : "PhysicalMaterial");
  if (base.size() == 4) tree_.set(material, unlit ? "emissiveColor" : "baseColor", numbers({base[0], base[1], base[2]}));
  if (alpha != 1.0) tree_.set(material, "transparency", numbers({1.0 - alpha}));
  const tinygltf::Value* textureTransform = nullptr;
  const int set = texCoordSet(m);
  auto addTexture = [&](const char* field, const auto& info, const std::string& where) {
    if (info.index < 0) return;
    if (setOf(info) != set)
      tree_.warnOnce("texcoord", where, "uses TEXCOORD_" + std::to_string(setOf(info)) + ", the material's first texture TEXCOORD_" +
                                            std::to_string(set) + "; vkx3d reads that one set for every texture");
    if (auto t = info.extensions.find("KHR_texture_transform"); t != info.extensions.end() && !textureTransform)
      textureTransform = &t->second;
    if (std::optional<Element> image = imageTexture(info.index, field)) material.children.push_back(std::move(*image));
  };
  if (unlit) {
    addTexture("emissiveTexture", pbr.baseColorTexture, path + ".pbrMetallicRoughness.baseColorTexture");
  } else {
    tree_.set(material, "metallic", numbers({pbr.metallicFactor}));
    tree_.set(material, "roughness", numbers({pbr.roughnessFactor}));
    double strength = 1.0;
    if (auto s = m->extensions.find("KHR_materials_emissive_strength"); s != m->extensions.end() && s->second.Has("emissiveStrength"))
      strength = s->second.Get("emissiveStrength").GetNumberAsDouble();
    if (m->emissiveFactor.size() == 3 && (m->emissiveFactor[0] || m->emissiveFactor[1] || m->emissiveFactor[2]))
      tree_.set(material, "emissiveColor",
          numbers({m->emissiveFactor[0] * strength, m->emissiveFactor[1] * strength, m->emissiveFactor[2] * strength}));
    if (m->normalTexture.index >= 0) tree_.set(material, "normalScale", numbers({m->normalTexture.scale}));
    if (m->occlusionTexture.index >= 0) tree_.set(material, "occlusionStrength", numbers({m->occlusionTexture.strength}));
    addTexture("baseTexture", pbr.baseColorTexture, path + ".pbrMetallicRoughness.baseColorTexture");
    addTexture("metallicRoughnessTexture", pbr.metallicRoughnessTexture,
               path + ".pbrMetallicRoughness.metallicRoughnessTexture");
    addTexture("normalTexture", m->normalTexture, path + ".normalTexture");
    addTexture("occlusionTexture", m->occlusionTexture, path + ".occlusionTexture");
    addTexture("emissiveTexture", m->emissiveTexture, path + ".emissiveTexture");
  }
  for (const auto& [name, value] : m->extensions)
    if (name != "KHR_materials_unlit" && name != "KHR_materials_emissive_strength")
      tree_.warnOnce("ext " + name, path, "uses " + name + ", which vkx3d does not read; drawn without it");
  a.children.push_back(std::move(material));
  if (textureTransform) addTextureTransform(a, *textureTransform, path);
  return a;
}

// KHR_texture_transform as X3D's TextureTransform, in X3D's (s, t) = (u, 1 - v). glTF's is
// uv' = offset + R(-rotation) S uv (X_ITE rotates about -Z), which in (s, t) is
// st' = R(rotation) S st + b. X3D's TextureTransform (center 0) is st' = S R (st + T): the
// same linear part when the scale is uniform (or there is no rotation); otherwise the
// nearest one, with a warning.
void MaterialMapper::addTextureTransform(Element& appearance, const tinygltf::Value& t, const std::string& path) {
  auto vec2 = [&](const char* key, glm::dvec2 fallback) {
    if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return fallback;
    return glm::dvec2(t.Get(key).Get(0).GetNumberAsDouble(), t.Get(key).Get(1).GetNumberAsDouble());
  };
  const glm::dvec2 offset = vec2("offset", glm::dvec2(0.0)), scale = vec2("scale", glm::dvec2(1.0));
  const double rotation = t.Has("rotation") ? t.Get("rotation").GetNumberAsDouble() : 0.0;
  if (rotation != 0.0 && std::abs(scale.x - scale.y) > 1e-9 * std::max(std::abs(scale.x), std::abs(scale.y)))
    tree_.warn(path, "KHR_texture_transform rotates a non-uniform scale, which X3D's TextureTransform cannot; "
               "drawn as scale after rotation");
  auto rotate = [](double a, glm::dvec2 p) {
    return glm::dvec2(std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y);
  };
  // b = F offset + F R(-rotation) S (0, 1) + (0, 1), F = diag(1, -1).
  glm::dvec2 rs = rotate(-rotation, glm::dvec2(0.0, scale.y));
  glm::dvec2 b(offset.x + rs.x, -offset.y - rs.y + 1.0);
  // T = (S R)^-1 b = R(-rotation) S^-1 b.
  glm::dvec2 translation = rotate(-rotation, glm::dvec2(scale.x ? b.x / scale.x : 0.0, scale.y ? b.y / scale.y : 0.0));
  Element x3d = tree_.element("TextureTransform");
  tree_.set(x3d, "translation", numbers({translation.x, translation.y}));
  tree_.set(x3d, "rotation", numbers({rotation}));
  tree_.set(x3d, "scale", numbers({scale.x, scale.y}));
  appearance.children.push_back(std::move(x3d));
}

// glTF texture `index` as an ImageTexture in `field`: the image (a data: url for bytes in a
// buffer or a data: uri, else its uri relative to the glTF file) and the sampler as
// TextureProperties. DEF'd once, USEd by every other material that samples it.
std::optional<Element> MaterialMapper::imageTexture(int index, const char* field) {
  Element e = tree_.element("ImageTexture");
  tree_.set(e, "containerField", field);
  if (auto it = textures_.find(index); it != textures_.end()) {
    tree_.set(e, "USE", it->second);
    return e;
  }
  const std::string path = "textures[" + std::to_string(index) + "]";
  if (size_t(index) >= model_.textures.size()) {
    tree_.warn(path, "no such texture; drawn without it");
    return std::nullopt;
  }
  const tinygltf::Texture& texture = model_.textures[size_t(index)];
  if (texture.source < 0 || size_t(texture.source) >= model_.images.size()) {
    tree_.warn(path, "has no image vkx3d can read (source " + std::to_string(texture.source) + "); drawn without it");
    return std::nullopt;
  }
  const tinygltf::Image& image = model_.images[size_t(texture.source)];
  std::string def = tree_.defNameOr(texture.name.empty() ? image.name : texture.name, "Texture" + std::to_string(index + 1));
  tree_.set(e, "DEF", def);
  textures_[index] = def;
  std::string url;
  if (!image.image.empty()) {
    url = base::encodeDataUrl(image.mimeType.empty() ? "image/png" : image.mimeType, image.image.data(), image.image.size());
  } else {
    tree_.warn("images[" + std::to_string(texture.source) + "]", "could not be read; drawn without it");
  }
  std::string quoted = "\"";
  quoted += url;
  quoted += '"';
  tree_.set(e, "url", std::move(quoted));
  if (texture.sampler >= 0 && size_t(texture.sampler) < model_.samplers.size())
    e.children.push_back(textureProperties(model_.samplers[size_t(texture.sampler)]));
  return e;
}

// glTF 3.8.4 samplers as X_ITE maps them onto TextureProperties.
Element MaterialMapper::textureProperties(const tinygltf::Sampler& s) {
  Element p = tree_.element("TextureProperties");
  const char* minification = "AVG_PIXEL_AVG_MIPMAP";
  bool mipmaps = true;
  switch (s.minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST: minification = "NEAREST_PIXEL", mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: minification = "AVG_PIXEL", mipmaps = false; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: minification = "NEAREST_PIXEL_NEAREST_MIPMAP"; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: minification = "AVG_PIXEL_NEAREST_MIPMAP"; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: minification = "NEAREST_PIXEL_AVG_MIPMAP"; break;
    default: break;
  }
  tree_.set(p, "minificationFilter", minification);
  tree_.set(p, "magnificationFilter", s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? "NEAREST_PIXEL" : "AVG_PIXEL");
  tree_.set(p, "generateMipMaps", mipmaps ? "TRUE" : "FALSE");
  auto wrap = [](int mode) {
    return mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? "CLAMP_TO_EDGE"
           : mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? "MIRRORED_REPEAT"
                                                           : "REPEAT";
  };
  tree_.set(p, "boundaryModeS", wrap(s.wrapS));
  tree_.set(p, "boundaryModeT", wrap(s.wrapT));
  return p;
}

}  // namespace x3d::detail::gltf
