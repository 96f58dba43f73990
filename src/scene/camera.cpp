#include "scene/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace scene {

float verticalFieldOfView(float fieldOfView, uint32_t width, uint32_t height) {
  if (width >= height) return fieldOfView;
  return 2.0f * std::atan(std::tan(fieldOfView / 2) * float(height) / float(width));
}

glm::mat4 clipFromView(const Camera& camera, uint32_t width, uint32_t height) {
  float aspect = float(width) / float(height);
  // Swapping near and far in a [0,1]-depth projection gives reversed depth.
  glm::mat4 m = glm::perspectiveRH_ZO(verticalFieldOfView(camera.fieldOfView, width, height),
                                      aspect, camera.zFar, camera.zNear);
  m[1][1] = -m[1][1];
  return m;
}

}  // namespace scene
