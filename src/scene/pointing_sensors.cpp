#include "scene/pointing_sensors.h"

#include <algorithm>

#include "scene/raycast.h"

namespace scene {
namespace {

bool holds(const std::vector<x3d::PointingSensor*>& list, const x3d::PointingSensor* s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

// A TouchSensor's hit outputs, when they change.
void sendHit(x3d::TouchSensor& s, const PointerInput& input,
             const std::function<void(x3d::PointingSensor&, std::string_view)>& sent) {
  if (s.hitPoint_changed != input.hitPoint) s.hitPoint_changed = input.hitPoint, sent(s, "hitPoint_changed");
  if (s.hitNormal_changed != input.hitNormal) s.hitNormal_changed = input.hitNormal, sent(s, "hitNormal_changed");
  if (s.hitTexCoord_changed != input.hitTexCoord)
    s.hitTexCoord_changed = input.hitTexCoord, sent(s, "hitTexCoord_changed");
}

// The topmost layer drawn that has a Shape under a pointing device sensor; without layers 0.
uint32_t sensingLayer(const DrawList& list) {
  for (auto it = list.layerOrder.rbegin(); it != list.layerOrder.rend(); ++it)
    for (const Draw& draw : list.draws)
      if (draw.layer == *it && draw.pointing >= 0 && list.layers[*it].pickable) return *it;
  return list.activeLayer;
}

}  // namespace

PointerInput pick(const DrawList& list, const Camera& camera, uint32_t width, uint32_t height, uint32_t x,
                  uint32_t y) {
  PointerInput input;
  if (list.pointingGroups.empty() || x >= width || y >= height) return input;
  std::optional<Hit> hit = castPickRay(list, camera, width, height, x, y);
  // With layers, the ray of the layer hit, or where nothing is hit of the layer that senses the
  // topmost layer that has pointing sensors (a drag off a HUD's slider stays in the HUD).
  const uint32_t layer = hit ? list.draws[hit->draw].layer : sensingLayer(list);
  const Ray ray = layerRay(list, camera, width, height, x, y, layer);
  input.rayOrigin = ray.origin, input.rayDirection = ray.direction;
  if (!hit || list.draws[hit->draw].pointing < 0) return input;
  const PointingGroup& group = list.pointingGroups[size_t(list.draws[hit->draw].pointing)];
  input.over = group.sensors;
  input.worldFromSensor = group.worldFromSensor;
  const glm::mat4 sensorFromWorld = glm::inverse(group.worldFromSensor);
  input.hitPoint = glm::vec3(sensorFromWorld * glm::vec4(hit->position, 1.0f));
  // Normals go by the inverse transpose: from world to the sensor's system, the transpose of
  // worldFromSensor.
  glm::vec3 n = glm::transpose(glm::mat3(group.worldFromSensor)) * hit->normal;
  input.hitNormal = glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 0, 1);
  const glm::vec3& b = hit->barycentric;
  input.hitTexCoord = b.x * hit->triangle[0].texCoord + b.y * hit->triangle[1].texCoord + b.z * hit->triangle[2].texCoord;
  return input;
}

void deliverPointer(const PointerInput& input, PointerState& state,
                    const std::function<x3d::PointingSensor*(const x3d::Node*)>& sensorOf, double now,
                    const std::function<void(x3d::PointingSensor&, std::string_view)>& sent) {
  std::vector<x3d::PointingSensor*> over;
  for (const x3d::Node* node : input.over)
    if (x3d::PointingSensor* s = sensorOf(node); s && s->enabled && !holds(over, s)) over.push_back(s);
  for (x3d::PointingSensor* s : state.over)
    if (!holds(over, s)) s->isOver = false, sent(*s, "isOver");
  for (x3d::PointingSensor* s : over) {
    if (!holds(state.over, s)) s->isOver = true, sent(*s, "isOver");
    if (s->kind == x3d::NodeKind::TouchSensor) sendHit(static_cast<x3d::TouchSensor&>(*s), input, sent);
  }
  if (input.pressed && !state.pressed) {
    state.active = over;
    for (x3d::PointingSensor* s : over) {
      s->isActive = true;
      sent(*s, "isActive");
      if (x3d::isDragSensor(s->kind))
        state.drags.push_back(startDrag(static_cast<x3d::DragSensor&>(*s), input.worldFromSensor, input.hitPoint,
                                        input.rayDirection));
    }
  } else if (input.pressed) {
    for (DragTrack& drag : state.drags)
      trackDrag(drag, input.rayOrigin, input.rayDirection, [&](std::string_view output) { sent(*drag.sensor, output); });
  } else if (state.pressed) {
    for (x3d::PointingSensor* s : state.active) {
      s->isActive = false;
      sent(*s, "isActive");
      if (s->kind == x3d::NodeKind::TouchSensor && holds(over, s))
        static_cast<x3d::TouchSensor&>(*s).touchTime = now, sent(*s, "touchTime");
    }
    for (DragTrack& drag : state.drags) endDrag(drag, [&](std::string_view output) { sent(*drag.sensor, output); });
    state.active.clear();
    state.drags.clear();
  }
  // A sensor disabled while active lets go.
  std::erase_if(state.active, [&](x3d::PointingSensor* s) {
    if (s->enabled) return false;
    s->isActive = false;
    sent(*s, "isActive");
    std::erase_if(state.drags, [&](const DragTrack& d) { return d.sensor == s; });
    return true;
  });
  state.over = std::move(over);
  state.pressed = input.pressed;
}

}  // namespace scene
