// glTF materials, textures and samplers (glTF 3.9, 3.8) as X3D 4's Appearance,
// PhysicalMaterial or UnlitMaterial, ImageTexture and TextureProperties, the way X3D 4 and
// X_ITE map them (README, "glTF"). Each material's Appearance and each texture's
// ImageTexture is DEF'd the first time and USEd after, so shared ones decode once.
#pragma once
#include <map>
#include <optional>
#include <string>

#include "x3d/gltf_tree.h"
#include "x3d/tiny_gltf.h"

namespace x3d::detail::gltf {

// Whether the material samples any texture (its primitive then needs texture coordinates).
bool usesTextures(const tinygltf::Material* material);
// The texture coordinate set (N of TEXCOORD_N) its textures read: the first texture's (base
// colour, metallic-roughness, normal, occlusion, emissive), its KHR_texture_transform's
// texCoord if that names one. vkx3d gives a shape one set, so a texture that reads another
// gets a warning (MaterialMapper::appearance).
int texCoordSet(const tinygltf::Material* material);

class MaterialMapper {
 public:
  MaterialMapper(const tinygltf::Model& model, TreeWriter& tree) : model_(model), tree_(tree) {}

  // The Appearance of material `index` (-1: glTF's default material).
  syntax::Element appearance(int index);

 private:
  void addTextureTransform(syntax::Element& appearance, const tinygltf::Value& transform, const std::string& path);
  std::optional<syntax::Element> imageTexture(int index, const char* field);
  syntax::Element textureProperties(const tinygltf::Sampler& sampler);

  const tinygltf::Model& model_;
  TreeWriter& tree_;
  std::map<int, std::string> appearances_;  // material index -> its Appearance's DEF name
  std::map<int, std::string> textures_;     // texture index -> its ImageTexture's DEF name
};

}  // namespace x3d::detail::gltf
