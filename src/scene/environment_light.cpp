#include "scene/environment_light.h"

#include <algorithm>

#include "scene/flatten.h"

namespace scene {

std::optional<EnvironmentLighting> environmentLighting(const x3d::EnvironmentLight& node,
                                                       const glm::mat4& worldFromLocal,
                                                       TextureGatherer& textures,
                                                       x3d::Diagnostics& diag) {
  if (!node.specularTexture) {
    diag.warning(node.loc, "<EnvironmentLight> has no specularTexture; it lights nothing");
    return std::nullopt;
  }
  if (node.specularTexture->kind == x3d::NodeKind::GeneratedCubeMapTexture) {
    diag.warning(node.loc, "<EnvironmentLight> specularTexture: a GeneratedCubeMapTexture is not "
                           "drawn into an environment light yet; it lights nothing");
    return std::nullopt;
  }
  int32_t texture = textures.textureFor(*node.specularTexture, worldFromLocal);
  if (texture < 0) return std::nullopt;  // warned
  // Only the rotation of its coordinate system turns the cube: it is at infinity.
  glm::mat3 world(worldFromLocal);
  for (int i = 0; i < 3; ++i) world[i] = glm::length(world[i]) > 0 ? glm::normalize(world[i]) : world[i];
  const glm::mat3 worldFromCube = world * glm::mat3(rotationMatrix(node.rotation));
  return EnvironmentLighting{.texture = static_cast<uint32_t>(texture),
                             .color = node.color * std::max(node.intensity, 0.0f),
                             .cubeFromWorld = glm::transpose(worldFromCube)};
}

void takeEnvironmentLight(std::vector<Draw>& draws) {
  for (Draw& draw : draws) {
    auto slot = std::find(draw.lights.begin(), draw.lights.end(), kEnvironmentLightSlot);
    if (slot == draw.lights.end()) continue;
    draw.environmentLit = true;
    draw.lights.erase(std::remove(slot, draw.lights.end(), kEnvironmentLightSlot), draw.lights.end());
  }
}

}  // namespace scene
