#include "scene/navigation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace scene {

namespace {

void addDraw(Bounds& world, const DrawList& drawList, const Draw& draw) {
  const Bounds& local = drawList.meshes[draw.mesh].bounds;
  if (local.empty()) return;
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p{corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                corner & 4 ? local.max.z : local.min.z};
    world.add(glm::vec3(draw.worldFromLocal * glm::vec4(p, 1.0f)));
  }
}

}  // namespace

Bounds worldBounds(const DrawList& drawList) {
  Bounds world;
  for (const Draw& draw : drawList.draws) addDraw(world, drawList, draw);
  return world;
}

Bounds drawBounds(const DrawList& drawList, size_t draw) {
  Bounds world;
  addDraw(world, drawList, drawList.draws.at(draw));
  return world;
}

ExamineTarget examineTarget(const DrawList& drawList) {
  Bounds b = worldBounds(drawList);
  if (b.empty()) return {};
  float size = glm::length(b.max - b.min);
  return {.center = b.center(), .size = size > 0.0f ? size : 1.0f};
}

void examineRotate(Camera& camera, const ExamineTarget& target, float yaw, float pitch) {
  glm::vec3 right = glm::normalize(glm::vec3(camera.worldFromView[0]));
  glm::vec3 up = glm::normalize(glm::vec3(camera.worldFromView[1]));
  // Both axes are the view's own, so a drag turns the scene the same way on screen whatever
  // the camera's orientation. A positive angle about `up` carries the camera to its right; one
  // about `right` carries it down, hence -pitch.
  glm::mat4 turn = glm::rotate(glm::mat4(1.0f), yaw, up) * glm::rotate(glm::mat4(1.0f), -pitch, right);
  glm::mat4 aboutCenter = glm::translate(glm::mat4(1.0f), target.center) * turn *
                          glm::translate(glm::mat4(1.0f), -target.center);
  camera.worldFromView = aboutCenter * camera.worldFromView;
}

void examineZoom(Camera& camera, const ExamineTarget& target, float steps) {
  glm::vec3 forward = -glm::normalize(glm::vec3(camera.worldFromView[2]));
  float distance = glm::length(target.center - camera.position());
  float step = std::max(distance * 0.1f, target.size * 0.01f);
  glm::vec3 moved = camera.position() + forward * (step * steps);
  camera.worldFromView[3] = glm::vec4(moved, 1.0f);
}

void examinePan(Camera& camera, const ExamineTarget& target, float dx, float dy,
                float verticalFov, float height) {
  glm::vec3 right = glm::normalize(glm::vec3(camera.worldFromView[0]));
  glm::vec3 up = glm::normalize(glm::vec3(camera.worldFromView[1]));
  glm::vec3 forward = -glm::normalize(glm::vec3(camera.worldFromView[2]));
  float depth = glm::dot(target.center - camera.position(), forward);
  if (depth <= 0.0f) depth = target.size;  // the centre is behind: pan at the scene's scale
  float worldPerPixel = 2.0f * depth * std::tan(verticalFov / 2) / std::max(height, 1.0f);
  // The scene follows the cursor, so the camera moves the other way.
  glm::vec3 moved = camera.position() - right * (dx * worldPerPixel) + up * (dy * worldPerPixel);
  camera.worldFromView[3] = glm::vec4(moved, 1.0f);
}

}  // namespace scene

namespace scene {

NavigationType navigationType(const std::vector<std::string>& types) {
  for (const std::string& t : types) {
    if (t == "EXAMINE" || t == "ANY") return NavigationType::Examine;
    if (t == "WALK") return NavigationType::Walk;
    if (t == "FLY") return NavigationType::Fly;
    if (t == "LOOKAT") return NavigationType::LookAt;
    if (t == "NONE") return NavigationType::None;
  }
  return NavigationType::Examine;
}

void walk(Camera& camera, bool fly, float turn, float pitch, float forward) {
  const glm::vec3 position = camera.position();
  glm::mat3 orientation = glm::mat3(camera.worldFromView);
  const glm::vec3 up = fly ? glm::normalize(orientation[1]) : glm::vec3(0, 1, 0);
  orientation = glm::mat3(glm::rotate(glm::mat4(1.0f), -turn, up)) * orientation;
  const glm::vec3 right = glm::normalize(orientation[0]);
  if (!fly) {
    // Upright: the view may look up or down to 85 degrees, no further.
    const glm::vec3 view = -glm::normalize(orientation[2]);
    const float now = std::asin(std::clamp(glm::dot(view, up), -1.0f, 1.0f));
    constexpr float kLimit = 1.48353f;
    pitch = std::clamp(now + pitch, -kLimit, kLimit) - now;
  }
  orientation = glm::mat3(glm::rotate(glm::mat4(1.0f), pitch, right)) * orientation;
  glm::vec3 ahead = -glm::normalize(orientation[2]);
  if (!fly) {
    ahead -= up * glm::dot(ahead, up);
    // Looking straight down, the level way ahead is where the top of the view points.
    ahead = glm::length(ahead) > 1e-4f ? glm::normalize(ahead) : glm::normalize(orientation[1]);
  }
  camera.worldFromView = glm::mat4(orientation);
  camera.worldFromView[3] = glm::vec4(position + ahead * forward, 1.0f);
}

void lookAt(Camera& camera, const Bounds& box, float verticalFov) {
  if (box.empty()) return;
  const glm::vec3 target = box.center();
  const float radius = std::max(0.5f * glm::length(box.max - box.min), 1e-3f);
  glm::vec3 toTarget = target - camera.position();
  const glm::vec3 view = glm::length(toTarget) > 1e-6f ? glm::normalize(toTarget) : -glm::normalize(glm::vec3(camera.worldFromView[2]));
  glm::vec3 up = glm::normalize(glm::vec3(camera.worldFromView[1]));
  if (std::abs(glm::dot(up, view)) > 0.999f) up = glm::normalize(glm::vec3(camera.worldFromView[2]));
  const glm::vec3 right = glm::normalize(glm::cross(view, up));
  up = glm::cross(right, view);
  const float distance = radius / std::sin(std::max(verticalFov, 0.01f) / 2);
  camera.worldFromView = glm::mat4(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(-view, 0),
                                   glm::vec4(target - view * distance, 1));
}

}  // namespace scene
