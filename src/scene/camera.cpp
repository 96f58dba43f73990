#include "scene/camera.h"

#include <algorithm>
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

std::optional<Bounds> drawBounds(const DrawList& list) {
  Bounds world;
  for (const Draw& d : list.draws) {
    const Bounds& local = list.meshes[d.mesh].bounds;
    if (local.empty()) continue;
    for (int corner = 0; corner < 8; ++corner) {
      glm::vec3 p(corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                  corner & 4 ? local.max.z : local.min.z);
      world.add(glm::vec3(d.worldFromLocal * glm::vec4(p, 1.0f)));
    }
  }
  if (world.empty() || !std::isfinite(world.min.x + world.min.y + world.min.z + world.max.x + world.max.y + world.max.z))
    return std::nullopt;
  return world;
}

Camera framedToBounds(const Camera& camera, const Bounds& box) {
  Camera framed = camera;
  const glm::vec3 centre = (box.min + box.max) * 0.5f;
  // A point or a flat box still gets some room.
  const float radius = std::max(glm::length(box.max - box.min) * 0.5f, 1e-6f);
  const glm::vec3 back = glm::normalize(glm::vec3(camera.worldFromView[2]));  // the view looks down -Z
  float distance = 0.0f;
  if (camera.orthographic) {
    const glm::vec4& b = camera.orthoBox;
    const float half = std::max(std::min(b.z - b.x, b.w - b.y) * 0.5f, 1e-12f);
    const float grow = radius / half;
    framed.orthoBox = {-(b.z - b.x) * 0.5f * grow, -(b.w - b.y) * 0.5f * grow, (b.z - b.x) * 0.5f * grow,
                       (b.w - b.y) * 0.5f * grow};
    distance = 2.0f * radius;
  } else {
    distance = radius / std::sin(std::clamp(camera.fieldOfView, 0.01f, 3.1f) * 0.5f);
  }
  framed.worldFromView[3] = glm::vec4(centre + back * distance, 1.0f);
  framed.zNear = std::min(camera.zNear, std::max((distance - radius) * 0.5f, distance * 1e-4f));
  framed.zFar = std::max(camera.zFar, (distance + radius) * 2.0f);
  return framed;
}

}  // namespace scene
