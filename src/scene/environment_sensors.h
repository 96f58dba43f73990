// The environmental sensors (ISO/IEC 19775-1, 22.4): ProximitySensor, TransformSensor and
// VisibilitySensor, run by the stepped event runtime (animation.h) at each timestamp from the
// viewer's camera: the window's moved camera when there is one, else the bound Viewpoint's (so
// offscreen pictures and sequences see them too). Pure CPU, tested without a device.
//
// What is decided where the spec leaves room:
//   - a sensor USEd several times is one sensor with several boxes: the viewer is inside when it
//     is inside any of them, and its position and orientation are given in the first box it is
//     in (22.4.1 leaves overlapping instances undefined);
//   - a box with a size of 0 or less on any axis senses nothing (22.4.1), and a size of -1 -1 -1
//     is space without bounds (X3D 4);
//   - VisibilitySensor: the box is visible when some of it is inside the view frustum of the
//     picture's size; what hides it behind other geometry is not looked at (as X_ITE and
//     view3dscene do);
//   - TransformSensor senses where the targetObject's origin is (as X_ITE does), in each place
//     of the target and of the sensor;
//   - centerOfRotation_changed is not sent (vkx3d's Viewpoint has no centerOfRotation).
#pragma once
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "scene/drawlist.h"
#include "x3d/nodes_sensors.h"

namespace scene {

// Where the environmental sensors, and the TransformSensors' targets, are in the world.
struct SensorPlaces {
  // Each instance's worldFromLocal, by node (a USEd node has several, in document order).
  std::vector<std::pair<const x3d::Node*, glm::mat4>> instances;
  std::optional<Camera> boundCamera;  // the first Viewpoint met, as flatten() binds it
  std::vector<glm::mat4> placesOf(const x3d::Node* node) const;
};

// Walks the scene's grouping nodes as flatten() does (a Switch's choice, an LOD's level and a
// Billboard's rotation for `viewer`, or for the bound Viewpoint when there is none) and notes
// where each environmental sensor and each node of `targets` is.
SensorPlaces placeSensors(const std::vector<x3d::NodePtr>& roots,
                          const std::unordered_set<const x3d::Node*>& targets,
                          const std::optional<Camera>& viewer);

// What the runtime remembers of a sensor between timestamps, besides its fields.
struct EnvironmentRun {
  bool inside = false;  // the viewer (or the target) was in the box at the last timestamp
};

// The viewport the VisibilitySensors see through.
struct Viewport {
  uint32_t width = 800, height = 600;
};

// One sensor at timestamp `now`: sets its outputs and calls `sent` with each output that sends
// an event (isActive and enterTime on entering, position_changed and orientation_changed while
// inside when they change, isActive and exitTime on leaving or when disabled while active).
void stepEnvironmentSensor(x3d::EnvironmentSensor& sensor, EnvironmentRun& run, const SensorPlaces& places,
                           const Camera& viewer, Viewport viewport, double now,
                           const std::function<void(std::string_view)>& sent);

}  // namespace scene
