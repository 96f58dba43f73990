#include "scene/camera.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace scene {

float verticalFieldOfView(float fieldOfView, uint32_t width, uint32_t height) {
  if (width >= height) return fieldOfView;
  return 2.0f * std::atan(std::tan(fieldOfView / 2) * float(height) / float(width));
}

namespace {

// OrthoViewpoint (23.4.5) leaves the aspect ratio to the browser. As X_ITE does, the box keeps
// its extent on the axis where it is relatively larger than the viewport and is widened about
// its centre on the other, so all of it shows, undistorted.
glm::mat4 orthographic(const Camera& camera, float aspect) {
  const glm::vec4& box = camera.orthoBox;  // minX minY maxX maxY
  float sizeX = box.z - box.x, sizeY = box.w - box.y;
  float left = box.x, right = box.z, bottom = box.y, top = box.w;
  if (aspect > sizeX / sizeY) {
    float center = (box.x + box.z) / 2, half = sizeY * aspect / 2;
    left = center - half, right = center + half;
  } else {
    float center = (box.y + box.w) / 2, half = sizeX / aspect / 2;
    bottom = center - half, top = center + half;
  }
  // Near and far swapped for reversed depth, as for the perspective projection.
  glm::mat4 m = glm::orthoRH_ZO(left, right, bottom, top, camera.zFar, camera.zNear);
  for (int c = 0; c < 4; ++c) m[c][1] = -m[c][1];  // y down, the box's offset included
  return m;
}

}  // namespace

glm::mat4 clipFromView(const Camera& camera, uint32_t width, uint32_t height) {
  float aspect = float(width) / float(height);
  if (camera.orthographic) return orthographic(camera, aspect);
  // Swapping near and far in a [0,1]-depth projection gives reversed depth.
  glm::mat4 m = glm::perspectiveRH_ZO(verticalFieldOfView(camera.fieldOfView, width, height),
                                      aspect, camera.zFar, camera.zNear);
  m[1][1] = -m[1][1];
  return m;
}

}  // namespace scene
