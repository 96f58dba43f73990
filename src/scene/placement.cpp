// Where nodes place things in the world: Transform matrices, Viewpoint cameras and the
// headlight (declared in flatten.h).
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/flatten.h"
#include "scene/placement.h"

namespace scene {

glm::mat4 rotationMatrix(const glm::vec4& axisAngle) {
  glm::vec3 axis(axisAngle);
  // Divided by its largest component first: the length of an axis like (1e30 0 0) overflows
  // a float, and normalize() would make it NaN.
  float largest = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  if (largest == 0.0f || axisAngle.w == 0.0f) return glm::mat4(1.0f);
  return glm::rotate(glm::mat4(1.0f), axisAngle.w, glm::normalize(axis / largest));
}

std::optional<Camera> viewpointCamera(const x3d::Viewpoint& v, const glm::mat4& worldFromLocal) {
  glm::mat4 worldFromView = worldFromLocal * glm::translate(glm::mat4(1.0f), v.position) * rotationMatrix(v.orientation);
  if (!isFinite(worldFromView)) return std::nullopt;
  Camera camera{.worldFromView = worldFromView, .fieldOfView = v.fieldOfView};
  if (v.kind == x3d::NodeKind::OrthoViewpoint) {
    camera.orthographic = true;
    const std::vector<float>& box = static_cast<const x3d::OrthoViewpoint&>(v).orthoFieldOfView;
    if (box.size() == 4 && box[2] > box[0] && box[3] > box[1]) camera.orthoBox = {box[0], box[1], box[2], box[3]};
  } else if (!(v.fieldOfView > 0.0f && v.fieldOfView < x3d::kPi)) {
    camera.fieldOfView = x3d::kPi / 4;
  }
  return camera;
}

glm::mat4 transformMatrix(const x3d::Transform& t) {
  const glm::mat4 I(1.0f);
  glm::mat4 scaleOrientation = rotationMatrix(t.scaleOrientation);
  return glm::translate(I, t.translation) * glm::translate(I, t.center) * rotationMatrix(t.rotation) *
         scaleOrientation * glm::scale(I, t.scale) * glm::transpose(scaleOrientation) *
         glm::translate(I, -t.center);
}

LightInstance headlightFor(const Camera& camera) {
  // X3D 23.4.4: a directional light of intensity 1 along the viewer's -Z, no ambient.
  return LightInstance{.type = LightType::Directional,
                       .direction = worldDirection(camera.worldFromView, {0, 0, -1})};
}

}  // namespace scene
