// The pointing device sensors (ISO/IEC 19775-1, 20) in the stepped event runtime (animation.h).
// What the pointer is over is picked when the input comes (pick(), on the DrawList shown then)
// and logged with its time; the runtime delivers the log's inputs one per timestamp, so the
// same inputs give the same events when the world is stepped again from 0.
//
// An input is the pointer at a place with the button up or down:
//   - a sensor the pointer comes over sends isOver TRUE, one it leaves isOver FALSE; while
//     over, each input sends a TouchSensor's hitPoint_changed, hitNormal_changed and
//     hitTexCoord_changed (in the sensor's coordinate system) when they change;
//   - the button going down over sensors makes them active (isActive TRUE); going up, they send
//     isActive FALSE, and a TouchSensor touchTime where the pointer is still over its geometry
//     (a click);
//   - while the button is down, each input moves the active drag sensors (drag_sensors.h),
//     over their geometry or not.
// A disabled sensor sends nothing; one disabled while active sends isActive FALSE at its next
// input.
#pragma once
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "scene/drag_sensors.h"
#include "scene/drawlist.h"
#include "x3d/nodes_sensors.h"

namespace scene {

struct PointerInput {
  double time = 0.0;
  bool pressed = false;
  std::vector<const x3d::Node*> over;  // the pointing sensors of what is under the pointer
  glm::mat4 worldFromSensor{1.0f};      // their coordinate system
  glm::vec3 hitPoint{0.0f}, hitNormal{0, 0, 1};  // in it
  glm::vec2 hitTexCoord{0.0f};
  glm::vec3 rayOrigin{0.0f}, rayDirection{0, 0, -1};  // the pointer's ray, in the world
};

// What is under pixel (x, y) of a width x height view through `camera`: its sensors and the
// hit in their coordinates (no sensors: over nothing that senses).
PointerInput pick(const DrawList& drawList, const Camera& camera, uint32_t width, uint32_t height, uint32_t x,
                  uint32_t y);

// The pointer as the sensors last saw it.
struct PointerState {
  bool pressed = false;
  std::vector<x3d::PointingSensor*> over, active;
  std::vector<DragTrack> drags;  // of the active drag sensors
};

// One input at timestamp `now`; `sent(sensor, output)` for each output that sends an event.
// `sensorOf` turns a DrawList's node into the graph's sensor (null: gone).
void deliverPointer(const PointerInput& input, PointerState& state,
                    const std::function<x3d::PointingSensor*(const x3d::Node*)>& sensorOf, double now,
                    const std::function<void(x3d::PointingSensor&, std::string_view)>& sent);

}  // namespace scene
