#include "scene/drag_sensors.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <optional>

#include "scene/flatten.h"
#include "scene/interpolators.h"

namespace scene {
namespace {

constexpr float kPi = 3.14159265358979f;

float wrapAngle(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

// The turn about +Y that takes direction (x, z) = (0, 1) to the point's: a turn by b about Y
// takes atan2(x, z) to atan2(x, z) + b.
float angleAboutY(const glm::vec3& p) { return std::atan2(p.x, p.z); }

// The nearer of the ray's crossings with x^2 + z^2 = r^2 in front of its origin; where it
// misses, the point of the ray nearest the axis pushed out onto the cylinder. None when the
// ray runs along the axis.
std::optional<glm::vec3> ontoCylinder(const glm::vec3& o, const glm::vec3& d, float r) {
  const float a = d.x * d.x + d.z * d.z, b = 2 * (o.x * d.x + o.z * d.z), c = o.x * o.x + o.z * o.z - r * r;
  if (a < 1e-12f) return std::nullopt;
  const float disc = b * b - 4 * a * c;
  if (disc >= 0) {
    const float root = std::sqrt(disc);
    float t = (-b - root) / (2 * a);
    if (t < 0) t = (-b + root) / (2 * a);
    if (t < 0) return std::nullopt;
    return o + t * d;
  }
  glm::vec3 q = o + (-b / (2 * a)) * d;
  const float out = std::hypot(q.x, q.z);
  if (out < 1e-9f) return std::nullopt;  // a miss cannot pass through the axis; kept safe
  return glm::vec3(q.x * r / out, q.y, q.z * r / out);
}

// The same for the sphere |p| = r about the origin (d unit length).
std::optional<glm::vec3> ontoSphere(const glm::vec3& o, const glm::vec3& d, float r) {
  const float b = glm::dot(o, d), c = glm::dot(o, o) - r * r;
  const float disc = b * b - c;
  if (disc >= 0) {
    const float root = std::sqrt(disc);
    float t = -b - root;
    if (t < 0) t = -b + root;
    if (t < 0) return std::nullopt;
    return o + t * d;
  }
  const glm::vec3 q = o - b * d;
  if (glm::length(q) < 1e-9f) return std::nullopt;
  return glm::normalize(q) * r;
}

// The plane z = zPlane in front of the ray's origin.
std::optional<glm::vec3> ontoPlaneZ(const glm::vec3& o, const glm::vec3& d, float zPlane) {
  if (std::abs(d.z) < 1e-9f) return std::nullopt;
  const float t = (zPlane - o.z) / d.z;
  if (t < 0) return std::nullopt;
  return o + t * d;
}

template <class T>
void set(T& output, const T& value, std::string_view name, const SendOutput& send) {
  if (output == value) return;
  output = value;
  send(name);
}

void trackPlane(x3d::PlaneSensor& s, DragTrack& drag, const glm::vec3& o, const glm::vec3& d, const SendOutput& send) {
  std::optional<glm::vec3> p = ontoPlaneZ(o, d, drag.start.z);
  if (!p) return;
  glm::vec3 moved = glm::transpose(drag.sensorFromTrack) * s.offset + (*p - drag.start);
  for (int i = 0; i < 2; ++i)
    if (s.minPosition[i] <= s.maxPosition[i]) moved[i] = std::clamp(moved[i], s.minPosition[i], s.maxPosition[i]);
  set(s.trackPoint_changed, drag.sensorFromTrack * *p, "trackPoint_changed", send);
  set(s.translation_changed, drag.sensorFromTrack * moved, "translation_changed", send);
  drag.sent = true;
}

void trackCylinder(x3d::CylinderSensor& s, DragTrack& drag, const glm::vec3& o, const glm::vec3& d,
                   const SendOutput& send) {
  std::optional<glm::vec3> p;
  if (drag.disk) {
    if (std::abs(d.y) > 1e-9f && (drag.start.y - o.y) / d.y >= 0) p = o + ((drag.start.y - o.y) / d.y) * d;
  } else {
    p = ontoCylinder(o, d, std::hypot(drag.start.x, drag.start.z));
  }
  if (!p) return;
  const float raw = angleAboutY(*p) - angleAboutY(drag.start);
  drag.angle += wrapAngle(raw - drag.lastRawAngle);
  drag.lastRawAngle = raw;
  float angle = drag.angle + s.offset;
  if (s.minAngle <= s.maxAngle) angle = std::clamp(angle, s.minAngle, s.maxAngle);
  set(s.trackPoint_changed, drag.sensorFromTrack * *p, "trackPoint_changed", send);
  set(s.rotation_changed, glm::vec4(drag.sensorFromTrack * glm::vec3(0, 1, 0), angle), "rotation_changed", send);
  drag.sent = true;
}

void trackSphere(x3d::SphereSensor& s, DragTrack& drag, const glm::vec3& o, const glm::vec3& d, const SendOutput& send) {
  const float r = glm::length(drag.start);
  if (r < 1e-6f) return;
  std::optional<glm::vec3> p = ontoSphere(o, d, r);
  if (!p) return;
  const glm::vec3 axis = glm::cross(drag.start, *p);
  const float across = glm::length(axis);
  const glm::quat turn = across < 1e-9f ? glm::quat(1, 0, 0, 0)
                                         : glm::angleAxis(std::atan2(across, glm::dot(drag.start, *p)), axis / across);
  set(s.trackPoint_changed, *p, "trackPoint_changed", send);
  set(s.rotation_changed, axisAngleOf(turn * quatOf(s.offset), glm::vec3(s.offset)), "rotation_changed", send);
  drag.sent = true;
}

}  // namespace

DragTrack startDrag(x3d::DragSensor& sensor, const glm::mat4& worldFromSensor, const glm::vec3& hit,
                    const glm::vec3& rayDirection) {
  DragTrack drag{.sensor = &sensor};
  glm::vec4 axisRotation{0, 0, 1, 0};
  if (sensor.kind == x3d::NodeKind::PlaneSensor) axisRotation = static_cast<x3d::PlaneSensor&>(sensor).axisRotation;
  if (sensor.kind == x3d::NodeKind::CylinderSensor)
    axisRotation = static_cast<x3d::CylinderSensor&>(sensor).axisRotation;
  const glm::mat4 sensorFromTrack = rotationMatrix(axisRotation);
  drag.sensorFromTrack = glm::mat3(sensorFromTrack);
  drag.trackFromWorld = glm::inverse(worldFromSensor * sensorFromTrack);
  drag.start = glm::transpose(drag.sensorFromTrack) * hit;
  if (sensor.kind == x3d::NodeKind::CylinderSensor) {
    const auto& cylinder = static_cast<const x3d::CylinderSensor&>(sensor);
    const glm::vec3 bearing = glm::normalize(glm::mat3(drag.trackFromWorld) * rayDirection);
    // The bearing's angle with the axis as a line: looking down it or up it is a disk.
    const float fromAxis = std::acos(std::min(1.0f, std::abs(bearing.y)));
    drag.disk = fromAxis < cylinder.diskAngle || std::hypot(drag.start.x, drag.start.z) < 1e-6f;
  }
  return drag;
}

void trackDrag(DragTrack& drag, const glm::vec3& rayOrigin, const glm::vec3& rayDirection, const SendOutput& send) {
  const glm::vec3 o = glm::vec3(drag.trackFromWorld * glm::vec4(rayOrigin, 1.0f));
  const glm::vec3 along = glm::mat3(drag.trackFromWorld) * rayDirection;
  if (glm::length(along) == 0.0f) return;
  const glm::vec3 d = glm::normalize(along);
  switch (drag.sensor->kind) {
    case x3d::NodeKind::PlaneSensor: trackPlane(static_cast<x3d::PlaneSensor&>(*drag.sensor), drag, o, d, send); break;
    case x3d::NodeKind::CylinderSensor:
      trackCylinder(static_cast<x3d::CylinderSensor&>(*drag.sensor), drag, o, d, send);
      break;
    case x3d::NodeKind::SphereSensor: trackSphere(static_cast<x3d::SphereSensor&>(*drag.sensor), drag, o, d, send); break;
    default: break;  // startDrag is given drag sensors only
  }
}

void endDrag(DragTrack& drag, const SendOutput& send) {
  if (!drag.sensor->autoOffset || !drag.sent) return;
  switch (drag.sensor->kind) {
    case x3d::NodeKind::PlaneSensor: {
      auto& s = static_cast<x3d::PlaneSensor&>(*drag.sensor);
      set(s.offset, s.translation_changed, "offset", send);
      break;
    }
    case x3d::NodeKind::CylinderSensor: {
      auto& s = static_cast<x3d::CylinderSensor&>(*drag.sensor);
      set(s.offset, s.rotation_changed.w, "offset", send);
      break;
    }
    case x3d::NodeKind::SphereSensor: {
      auto& s = static_cast<x3d::SphereSensor&>(*drag.sensor);
      set(s.offset, s.rotation_changed, "offset", send);
      break;
    }
    default: break;
  }
}

}  // namespace scene
