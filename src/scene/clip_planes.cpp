#include "scene/clip_planes.h"

#include <string>

namespace scene {

std::optional<ClipPlaneInstance> clipPlaneInWorld(const x3d::ClipPlane& node, const glm::mat4& worldFromLocal,
                                                  size_t planesInForce, x3d::Diagnostics* warnings) {
  if (!node.enabled) return std::nullopt;
  if (planesInForce >= kMaxClipPlanes) {
    if (warnings)
      warnings->warning(node.loc, "<ClipPlane> is the " + std::to_string(kMaxClipPlanes + 1) +
                                      "th to clip the same geometry; at most " + std::to_string(kMaxClipPlanes) +
                                      " do (as in X_ITE), so this one is ignored");
    return std::nullopt;
  }
  if (glm::vec3(node.plane) == glm::vec3(0.0f)) {
    if (warnings) warnings->warning(node.loc, "<ClipPlane> plane has no normal (a b c are 0); ignored");
    return std::nullopt;
  }
  // A plane is a row vector on points: in world space it is the local one times localFromWorld.
  return ClipPlaneInstance{.plane = glm::transpose(glm::inverse(worldFromLocal)) * node.plane, .loc = node.loc};
}

std::optional<uint32_t> clippingPlane(const DrawList& list, const Draw& draw, glm::vec3 p) {
  for (uint32_t c : draw.clipPlanes)
    if (glm::dot(list.clipPlanes[c].plane, glm::vec4(p, 1.0f)) < 0.0f) return c;
  return std::nullopt;
}

}  // namespace scene
