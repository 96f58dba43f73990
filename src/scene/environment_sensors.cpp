#include "scene/environment_sensors.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "scene/camera.h"
#include "scene/flatten.h"
#include "scene/grouping.h"
#include "x3d/nodes_grouping.h"

namespace scene {
namespace {

// flatten()'s default limit on node instances: a walk of a USE fan-out stops there (flatten
// then fails the scene with an error of its own).
constexpr uint64_t kMaxVisits = 2'000'000;

struct Walker {
  const std::unordered_set<const x3d::Node*>& targets;
  const Camera& viewer;
  SensorPlaces places;
  bool viewDependent = false;
  uint64_t visits = 0;

  void visitAll(const std::vector<x3d::NodePtr>& children, const glm::mat4& worldFromLocal) {
    for (const x3d::NodePtr& child : children)
      if (child) visit(*child, worldFromLocal);
  }

  void visit(const x3d::Node& node, const glm::mat4& worldFromLocal) {
    if (++visits > kMaxVisits) return;
    using K = x3d::NodeKind;
    if (x3d::isEnvironmentSensor(node.kind)) places.instances.push_back({&node, worldFromLocal});
    // A target's place is the coordinate system of its children (a Transform's own included).
    if (targets.count(&node))
      places.instances.push_back(
          {&node, x3d::isTransform(node.kind) ? worldFromLocal * transformMatrix(static_cast<const x3d::Transform&>(node))
                                              : worldFromLocal});
    if (x3d::isViewpoint(node.kind) && !places.boundCamera)
      places.boundCamera = viewpointCamera(static_cast<const x3d::Viewpoint&>(node), worldFromLocal);
    if (node.kind == K::LayerSet) {  // each layer's children, in its own world (35.2)
      for (const auto& layer : static_cast<const x3d::LayerSet&>(node).layers)
        if (layer) visit(*layer, glm::mat4(1.0f));
      return;
    }
    if (!x3d::isGrouping(node.kind)) return;
    const auto& group = static_cast<const x3d::GroupingNode&>(node);
    switch (node.kind) {
      case K::Transform:
      case K::CADPart:
        return visitAll(group.children, worldFromLocal * transformMatrix(static_cast<const x3d::Transform&>(node)));
      case K::Switch:
        if (int k = switchChild(static_cast<const x3d::Switch&>(node)); k >= 0) visitAll({group.children[k]}, worldFromLocal);
        return;
      case K::LOD: {
        viewDependent = true;
        int k = lodLevel(static_cast<const x3d::LOD&>(node), worldFromLocal, viewer.position());
        if (k >= 0) visitAll({group.children[k]}, worldFromLocal);
        return;
      }
      case K::Billboard:
        viewDependent = true;
        return visitAll(group.children,
                        worldFromLocal * billboardRotation(static_cast<const x3d::Billboard&>(node), worldFromLocal, viewer));
      default:
        return visitAll(group.children, worldFromLocal);
    }
  }
};

// An orthonormal rotation as an SFRotation (axis, angle).
glm::vec4 axisAngle(const glm::mat3& m) {
  glm::mat3 r(glm::normalize(m[0]), glm::normalize(m[1]), glm::normalize(m[2]));
  glm::quat q = glm::normalize(glm::quat_cast(r));
  if (q.w < 0) q = -q;
  float angle = 2.0f * std::acos(std::min(q.w, 1.0f));
  glm::vec3 axis(q.x, q.y, q.z);
  float length = glm::length(axis);
  if (length < 1e-6f) return {0, 0, 1, 0};
  return glm::vec4(axis / length, angle);
}

// X3D 4 (22.3.1): a size of -1 -1 -1 is a box without bounds.
bool isUnbounded(const x3d::EnvironmentSensor& s) { return s.size == glm::vec3(-1.0f); }

bool insideBox(const x3d::EnvironmentSensor& s, const glm::vec3& local) {
  if (isUnbounded(s)) return true;
  glm::vec3 d = glm::abs(local - s.center);
  return d.x <= s.size.x / 2 && d.y <= s.size.y / 2 && d.z <= s.size.z / 2;
}

bool hasVolume(const x3d::EnvironmentSensor& s) {
  return isUnbounded(s) || (s.size.x > 0 && s.size.y > 0 && s.size.z > 0);
}

// Whether the box, seen from `viewer`, is not wholly outside one of the view frustum's planes
// (the usual conservative test: a box larger than the view, around the viewer, counts).
bool boxInView(const x3d::EnvironmentSensor& s, const glm::mat4& worldFromLocal, const Camera& viewer,
               Viewport viewport) {
  if (isUnbounded(s)) return true;
  const glm::mat4 clipFromLocal = clipFromView(viewer, std::max(viewport.width, 1u), std::max(viewport.height, 1u)) *
                                  glm::inverse(viewer.worldFromView) * worldFromLocal;
  int outside[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    glm::vec3 corner = s.center + s.size * 0.5f * glm::vec3((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    glm::vec4 c = clipFromLocal * glm::vec4(corner, 1.0f);
    // Vulkan clip space with reversed depth: -w <= x, y <= w and 0 <= z <= w.
    outside[0] += c.x < -c.w, outside[1] += c.x > c.w;
    outside[2] += c.y < -c.w, outside[3] += c.y > c.w;
    outside[4] += c.z < 0, outside[5] += c.z > c.w;
  }
  for (int plane : outside)
    if (plane == 8) return false;
  return true;
}

}  // namespace

std::vector<glm::mat4> SensorPlaces::placesOf(const x3d::Node* node) const {
  std::vector<glm::mat4> out;
  for (const auto& [n, m] : instances)
    if (n == node) out.push_back(m);
  return out;
}

SensorPlaces placeSensors(const std::vector<x3d::NodePtr>& roots, const std::unordered_set<const x3d::Node*>& targets,
                          const std::optional<Camera>& viewer) {
  const Camera guess = viewer.value_or(Camera{});
  Walker walker{targets, guess, {}};
  walker.visitAll(roots, glm::mat4(1.0f));
  // As flatten(): LOD and Billboard met before the bound Viewpoint saw the default camera.
  if (walker.viewDependent && !viewer && walker.places.boundCamera &&
      walker.places.boundCamera->worldFromView != guess.worldFromView) {
    const Camera bound = *walker.places.boundCamera;
    Walker again{targets, bound, {}};
    again.visitAll(roots, glm::mat4(1.0f));
    return std::move(again.places);
  }
  return std::move(walker.places);
}

void stepEnvironmentSensor(x3d::EnvironmentSensor& sensor, EnvironmentRun& run, const SensorPlaces& places,
                           const Camera& viewer, Viewport viewport, double now,
                           const std::function<void(std::string_view)>& sent) {
  bool inside = false;
  glm::vec3 position(0.0f);
  glm::vec4 orientation(0, 0, 1, 0);
  if (sensor.enabled && hasVolume(sensor)) {
    for (const glm::mat4& worldFromLocal : places.placesOf(&sensor)) {
      const glm::mat4 localFromWorld = glm::inverse(worldFromLocal);
      if (sensor.kind == x3d::NodeKind::VisibilitySensor) {
        inside = boxInView(sensor, worldFromLocal, viewer, viewport);
      } else if (sensor.kind == x3d::NodeKind::ProximitySensor) {
        glm::vec3 eye = glm::vec3(localFromWorld * glm::vec4(viewer.position(), 1.0f));
        if ((inside = insideBox(sensor, eye))) {
          position = eye;
          orientation = axisAngle(glm::mat3(localFromWorld) * glm::mat3(viewer.worldFromView));
        }
      } else {  // TransformSensor: its target's origin, in each of the target's places
        const auto& ts = static_cast<const x3d::TransformSensor&>(sensor);
        for (const glm::mat4& worldFromTarget : places.placesOf(ts.targetObject.get())) {
          glm::mat4 localFromTarget = localFromWorld * worldFromTarget;
          glm::vec3 origin(localFromTarget[3]);
          if ((inside = insideBox(sensor, origin))) {
            position = origin;
            orientation = axisAngle(glm::mat3(localFromTarget));
            break;
          }
        }
      }
      if (inside) break;
    }
  }
  auto* proximity = sensor.kind == x3d::NodeKind::ProximitySensor ? static_cast<x3d::ProximitySensor*>(&sensor) : nullptr;
  auto* transform = sensor.kind == x3d::NodeKind::TransformSensor ? static_cast<x3d::TransformSensor*>(&sensor) : nullptr;
  const bool entered = inside && !run.inside;
  if (entered) {
    sensor.isActive = true;
    sensor.enterTime = now;
    sent("isActive");
    sent("enterTime");
  }
  if (inside && (proximity || transform)) {
    glm::vec3& p = proximity ? proximity->position_changed : transform->position_changed;
    glm::vec4& o = proximity ? proximity->orientation_changed : transform->orientation_changed;
    if (entered || p != position) p = position, sent("position_changed");
    if (entered || o != orientation) o = orientation, sent("orientation_changed");
  }
  if (!inside && run.inside) {
    sensor.isActive = false;
    sensor.exitTime = now;
    sent("isActive");
    sent("exitTime");
  }
  run.inside = inside;
}

}  // namespace scene
