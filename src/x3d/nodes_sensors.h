// The sensors the event runtime steps from outside the scene graph: environmental sensors (the
// viewer moves) and pointing device sensors (the user points). Kept apart from nodes.h so that
// node families can grow without touching one file.
#pragma once
#include "x3d/nodes.h"

namespace x3d {

// --- Environmental sensors (ISO/IEC 19775-1, 22) ----------------------------------------------
// A box in the sensor's coordinate system; the event runtime (scene/environment_sensors.cpp)
// sets the outputs as the viewer or a target moves through it.
struct EnvironmentSensor : Node {
  bool enabled = true;
  glm::vec3 center{0.0f}, size{0.0f};
  // outputs
  bool isActive = false;
  double enterTime = 0.0, exitTime = 0.0;
};
struct ProximitySensor : EnvironmentSensor {
  glm::vec3 position_changed{0.0f}, centerOfRotation_changed{0.0f};
  glm::vec4 orientation_changed{0, 0, 1, 0};
};
struct TransformSensor : EnvironmentSensor {
  NodePtr targetObject;
  glm::vec3 position_changed{0.0f};
  glm::vec4 orientation_changed{0, 0, 1, 0};
};
struct VisibilitySensor : EnvironmentSensor {};

// --- Pointing device sensors (ISO/IEC 19775-1, 20) ---------------------------------------------
// One senses the geometry of its parent group's descendants (scene/pointing_sensors.h).
struct PointingSensor : Node {
  bool enabled = true;
  // outputs
  bool isOver = false, isActive = false;
};
struct TouchSensor : PointingSensor {
  double touchTime = 0.0;
  glm::vec3 hitPoint_changed{0.0f}, hitNormal_changed{0, 0, 1};
  glm::vec2 hitTexCoord_changed{0.0f};
};

// While active, a drag sensor follows the pointer on a virtual plane, cylinder or sphere through
// the point where the press hit its geometry (20.2.2, scene/drag_sensors.h).
struct DragSensor : PointingSensor {
  bool autoOffset = true;  // on release, offset takes the last value sent
  glm::vec3 trackPoint_changed{0.0f};
};
// Tracks on the plane z = (the hit's z) of its coordinate system turned by axisRotation.
struct PlaneSensor : DragSensor {
  glm::vec4 axisRotation{0, 0, 1, 0};
  glm::vec2 minPosition{0.0f}, maxPosition{-1.0f};  // a component with min > max is not clamped
  glm::vec3 offset{0.0f};
  glm::vec3 translation_changed{0.0f};
};
// Turns about the Y axis of its coordinate system turned by axisRotation: on a disk when the
// press looks along the axis (within diskAngle), else on the cylinder through the hit.
struct CylinderSensor : DragSensor {
  glm::vec4 axisRotation{0, 0, 1, 0};
  float diskAngle = 0.26179167f;  // pi / 12
  float minAngle = 0.0f, maxAngle = -1.0f;  // min > max: not clamped
  float offset = 0.0f;
  glm::vec4 rotation_changed{0, 0, 1, 0};
};
// Turns about its origin, on the sphere through the hit.
struct SphereSensor : DragSensor {
  glm::vec4 offset{0, 1, 0, 0};
  glm::vec4 rotation_changed{0, 0, 1, 0};
};

// --- Key device sensors (ISO/IEC 19775-1, 21) --------------------------------------------------
// The keyboard, wherever the pointer is (scene/key_sensors.h).
struct KeySensor : Node {
  bool enabled = true;
  // outputs
  bool isActive = false;
  int32_t actionKeyPress = 0, actionKeyRelease = 0;  // 21.4.1's codes (scene::ActionKey)
  bool altKey = false, controlKey = false, shiftKey = false;
  std::string keyPress, keyRelease;  // the character, UTF-8
};
// The characters typed until Enter: enteredText grows (Backspace takes the last one back when
// deletionAllowed), Enter sends it as finalText.
struct StringSensor : Node {
  bool enabled = true, deletionAllowed = true;
  // outputs
  bool isActive = false;
  std::string enteredText, finalText;
};

}  // namespace x3d
