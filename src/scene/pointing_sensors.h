// TouchSensor (ISO/IEC 19775-1, 20.4.4) in the stepped event runtime (animation.h). What the
// pointer is over is picked when the input comes (pick(), on the DrawList shown then) and
// logged with its time; the runtime delivers the log's inputs one per timestamp, so the same
// inputs give the same events when the world is stepped again from 0.
//
// An input is the pointer at a place with the button up or down:
//   - a sensor the pointer comes over sends isOver TRUE, one it leaves isOver FALSE; while
//     over, each input sends hitPoint_changed, hitNormal_changed and hitTexCoord_changed (in the
//     sensor's coordinate system) when they change;
//   - the button going down over sensors makes them active (isActive TRUE); going up, they send
//     isActive FALSE, and touchTime where the pointer is still over their geometry (a click).
// A disabled sensor sends nothing; one disabled while active sends isActive FALSE at its next
// input.
#pragma once
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "scene/drawlist.h"
#include "x3d/nodes.h"

namespace scene {

struct PointerInput {
  double time = 0.0;
  bool pressed = false;
  std::vector<const x3d::Node*> over;  // the TouchSensors of what is under the pointer
  glm::vec3 hitPoint{0.0f}, hitNormal{0, 0, 1};  // in the sensors' coordinate system
  glm::vec2 hitTexCoord{0.0f};
};

// What is under pixel (x, y) of a width x height view through `camera`: its sensors and the
// hit in their coordinates (no sensors: over nothing that senses).
PointerInput pick(const DrawList& drawList, const Camera& camera, uint32_t width, uint32_t height, uint32_t x,
                  uint32_t y);

// The pointer as the sensors last saw it.
struct PointerState {
  bool pressed = false;
  std::vector<x3d::TouchSensor*> over, active;
};

// One input at timestamp `now`; `sent(sensor, output)` for each output that sends an event.
// `sensorOf` turns a DrawList's node into the graph's TouchSensor (null: gone).
void deliverPointer(const PointerInput& input, PointerState& state,
                    const std::function<x3d::TouchSensor*(const x3d::Node*)>& sensorOf, double now,
                    const std::function<void(x3d::TouchSensor&, std::string_view)>& sent);

}  // namespace scene
