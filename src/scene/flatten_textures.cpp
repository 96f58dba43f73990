#include "scene/flatten_textures.h"

#include <array>

#include "scene/cube_maps.h"
#include "scene/texture_sampling.h"
#include "scene/textures.h"

namespace scene {

std::optional<Texture> TextureGatherer::decoded(const x3d::Texture2DNode& node) {
  if (!decoded_) return decodeTexture(node, fileOf(node), urls_, diag_);
  auto cached = decoded_->find(&node);
  // A ROUTE or a script that set its url or image: read again.
  if (cached != decoded_->end() && changed_ && changed_->count(&node)) {
    decoded_->erase(cached);
    cached = decoded_->end();
    out_.texelsChanged = true;
  }
  if (cached == decoded_->end())
    cached = decoded_->emplace(&node, decodeTexture(node, fileOf(node), urls_, diag_)).first;
  return cached->second;
}

int32_t TextureGatherer::add(Texture texture) {
  out_.textures.push_back(std::move(texture));
  return static_cast<int32_t>(out_.textures.size() - 1);
}

int32_t TextureGatherer::textureFor(const x3d::Texture2DNode& node) {
  auto [it, inserted] = textureOfNode_.try_emplace(&node, -1);
  if (inserted)
    if (std::optional<Texture> texture = decoded(node)) it->second = add(std::move(*texture));
  return it->second;
}

std::optional<Texture> TextureGatherer::composedCube(const x3d::ComposedCubeMapTexture& node) {
  const std::array<const x3d::Texture2DNode*, 6> nodes{node.frontTexture.get(), node.backTexture.get(),
                                                      node.leftTexture.get(),  node.rightTexture.get(),
                                                      node.topTexture.get(),   node.bottomTexture.get()};
  std::array<std::optional<Texture>, 6> faces;
  std::array<const Texture*, 6> facePointers{};
  for (size_t i = 0; i < 6; ++i) {
    if (nodes[i]) faces[i] = decoded(*nodes[i]);  // warned when unreadable
    facePointers[i] = faces[i] ? &*faces[i] : nullptr;
  }
  std::string why;
  std::optional<Texture> cube = cubeFromFaces(facePointers, &why);
  if (!cube)
    diag_.warning(node.loc, "<ComposedCubeMapTexture> needs six readable square faces of one size" +
                                (why.empty() ? std::string() : " (" + why + ")") +
                                "; the shape is drawn untextured");
  return cube;
}

std::optional<Texture> TextureGatherer::imageCube(const x3d::ImageCubeMapTexture& node) {
  node.image.typeName = node.typeName;
  node.image.loc = node.loc;
  node.image.url = node.url;
  std::optional<Texture> image = decoded(node.image);  // warned when unreadable
  if (!image) return std::nullopt;
  std::string why;
  std::optional<Texture> cube = cubeFromImage(*image, &why);
  if (!cube)
    diag_.warning(node.loc, "<ImageCubeMapTexture> needs a 4:3 cross or a 2:1 panorama (" + why +
                                "); the shape is drawn untextured");
  return cube;
}

int32_t TextureGatherer::textureFor(const x3d::EnvironmentTextureNode& node, const glm::mat4& worldFromLocal) {
  auto [it, inserted] = textureOfNode_.try_emplace(&node, -1);
  if (!inserted) return it->second;
  if (node.kind == x3d::NodeKind::GeneratedCubeMapTexture) {
    const auto& generated = x3d::as<x3d::GeneratedCubeMapTexture>(node);
    std::optional<GeneratedCube> placed = generatedCube(generated, worldFromLocal, diag_);
    if (!placed) return -1;
    const uint32_t size = static_cast<uint32_t>(generated.size);
    const TextureSampling clamped{.wrapS = TextureWrap::ClampToEdge, .wrapT = TextureWrap::ClampToEdge};
    it->second = add({.width = size, .height = size, .sampling = cubeSampling(node, clamped, diag_),
                      .cube = true, .generated = true});
    placed->texture = static_cast<uint32_t>(it->second);
    out_.generatedCubes.push_back(*placed);
    return it->second;
  }
  std::optional<Texture> cube = node.kind == x3d::NodeKind::ImageCubeMapTexture
                                    ? imageCube(x3d::as<x3d::ImageCubeMapTexture>(node))
                                    : composedCube(x3d::as<x3d::ComposedCubeMapTexture>(node));
  if (cube) {
    cube->sampling = cubeSampling(node, cube->sampling, diag_);
    it->second = add(std::move(*cube));
  }
  return it->second;
}

}  // namespace scene
