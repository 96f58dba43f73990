// PlaneSensor, CylinderSensor and SphereSensor (ISO/IEC 19775-1, 20.4.1-3) while active: the
// press over their geometry fixes a virtual plane, disk, cylinder or sphere through the hit
// point, in the sensor's coordinate system as it was then (turned by axisRotation); each later
// pointer input casts its ray onto it and sends trackPoint_changed and the translation or
// rotation from the start, plus the offset, clamped. The release makes offset the last value
// sent (autoOffset).
//
// Where a ray misses the cylinder or the sphere, the point on the ray nearest the axis or the
// centre is pushed out onto it, so that the rotation goes on smoothly past the silhouette (the
// spec leaves this to the browser).
#pragma once
#include <functional>
#include <glm/glm.hpp>
#include <string_view>

#include "x3d/nodes_sensors.h"

namespace scene {

// One active drag: the tracking geometry chosen at the press.
struct DragTrack {
  x3d::DragSensor* sensor = nullptr;
  glm::mat4 trackFromWorld{1.0f};  // the sensor's coordinates, turned by its axisRotation
  glm::mat3 sensorFromTrack{1.0f};  // axisRotation itself
  glm::vec3 start{0.0f};           // the press's hit, in tracking coordinates
  bool disk = false;               // CylinderSensor: the press looked along the axis
  float lastRawAngle = 0.0f, angle = 0.0f;  // CylinderSensor: unwrapped turn since the press
  bool sent = false;               // any value sent yet (autoOffset keeps it)
};

using SendOutput = std::function<void(std::string_view output)>;

// The press: `worldFromSensor` is the sensor's coordinate system, `hit` the hit point in it,
// `rayDirection` the pointer's ray (world).
DragTrack startDrag(x3d::DragSensor& sensor, const glm::mat4& worldFromSensor, const glm::vec3& hit,
                    const glm::vec3& rayDirection);
// A pointer input while active: the ray in world coordinates.
void trackDrag(DragTrack& drag, const glm::vec3& rayOrigin, const glm::vec3& rayDirection, const SendOutput& send);
// The release: offset takes the last value sent when autoOffset is TRUE.
void endDrag(DragTrack& drag, const SendOutput& send);

}  // namespace scene
