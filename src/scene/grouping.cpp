#include "scene/grouping.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace scene {

int switchChild(const x3d::Switch& node) {
  int choice = node.whichChoice;
  return choice >= 0 && size_t(choice) < node.children.size() ? choice : -1;
}

int lodLevel(const x3d::LOD& node, const glm::mat4& worldFromLocal, const glm::vec3& eyeWorld) {
  if (node.children.empty()) return -1;
  glm::vec3 eye = glm::vec3(glm::inverse(worldFromLocal) * glm::vec4(eyeWorld, 1.0f));
  float d = glm::length(eye - node.center);
  size_t level = 0;
  while (level < node.range.size() && d >= node.range[level]) ++level;
  // More levels than ranges + 1 leaves the extra ones unused; fewer: the last one stands in
  // for the missing ones (as X_ITE does).
  return static_cast<int>(std::min(level, node.children.size() - 1));
}

glm::mat4 billboardRotation(const x3d::Billboard& node, const glm::mat4& worldFromLocal,
                            const Camera& viewer) {
  const glm::mat4 localFromWorld = glm::inverse(worldFromLocal);
  glm::vec3 toViewer = glm::vec3(localFromWorld * glm::vec4(viewer.position(), 1.0f));
  const float kTiny = 1e-6f;
  if (glm::length(toViewer) < kTiny) return glm::mat4(1.0f);
  toViewer = glm::normalize(toViewer);
  glm::vec3 axis = node.axisOfRotation;
  if (glm::length(axis) < kTiny) {
    // Screen-aligned: Z to the viewer, Y as close to the viewer's up as Z allows.
    glm::vec3 up = glm::mat3(localFromWorld) * glm::mat3(viewer.worldFromView) * glm::vec3(0, 1, 0);
    glm::vec3 x = glm::cross(up, toViewer);
    if (glm::length(x) < kTiny) return glm::mat4(1.0f);
    x = glm::normalize(x);
    glm::vec3 y = glm::cross(toViewer, x);
    return glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(toViewer, 0), glm::vec4(0, 0, 0, 1));
  }
  // About the axis: turn the plane holding the axis and local Z into the plane holding the axis
  // and the viewer. Both normals are perpendicular to the axis, so the turn is about it.
  axis = glm::normalize(axis);
  glm::vec3 from = glm::cross(axis, glm::vec3(0, 0, 1));
  glm::vec3 to = glm::cross(axis, toViewer);
  if (glm::length(from) < kTiny || glm::length(to) < kTiny) return glm::mat4(1.0f);
  from = glm::normalize(from);
  to = glm::normalize(to);
  float angle = std::atan2(glm::dot(axis, glm::cross(from, to)), glm::dot(from, to));
  return glm::mat4_cast(glm::angleAxis(angle, axis));
}

}  // namespace scene
