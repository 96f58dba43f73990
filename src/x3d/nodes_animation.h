// The nodes that animate a scene from outside the drawn graph: time, interpolators, event
// utilities and followers. Their inputs and outputs are members, set and read by the animation
// and event runtimes (scene/animation.cpp, event_utilities.cpp, followers.cpp). Kept apart from
// nodes.h, as nodes_sensors.h is, so that node families grow without touching one file.
#pragma once
#include "x3d/nodes.h"

namespace x3d {

// --- Time and interpolation (ISO/IEC 19775-1, 8.4.1 and 19) ------------------------------------
// Inputs (set_fraction) and outputs (fraction_changed, value_changed...) are members too: the
// animation runtime (scene/animation.cpp) sets and reads them by name, like every field.
struct TimeSensor : Node {
  double cycleInterval = 1.0;
  bool enabled = true;
  bool loop = false;
  double startTime = 0.0;
  double stopTime = 0.0;
  double pauseTime = 0.0;
  double resumeTime = 0.0;
  // outputs
  double cycleTime = 0.0;
  double elapsedTime = 0.0;
  float fraction_changed = 0.0f;
  bool isActive = false;
  bool isPaused = false;
  double time = 0.0;
};

struct InterpolatorNode : Node {
  std::vector<float> key;
  float set_fraction = 0.0f;
};
// One keyValue per key, one value out.
template <class T>
struct KeyedInterpolator : InterpolatorNode {
  std::vector<T> keyValue;
  T value_changed{};
};
struct ScalarInterpolator : KeyedInterpolator<float> {};
struct PositionInterpolator : KeyedInterpolator<glm::vec3> {};
struct PositionInterpolator2D : KeyedInterpolator<glm::vec2> {};
struct ColorInterpolator : KeyedInterpolator<glm::vec3> {};  // in HSV (19.4.2)
struct OrientationInterpolator : KeyedInterpolator<glm::vec4> {
  OrientationInterpolator() { value_changed = {0, 0, 1, 0}; }
};
// keyValue holds key.size() arrays of equal length, one after another; the output is one array.
template <class T>
struct ArrayInterpolator : InterpolatorNode {
  std::vector<T> keyValue;
  std::vector<T> value_changed;
};
struct CoordinateInterpolator : ArrayInterpolator<glm::vec3> {};
struct CoordinateInterpolator2D : ArrayInterpolator<glm::vec2> {};
struct NormalInterpolator : ArrayInterpolator<glm::vec3> {};  // along great circles
// The Hermite splines of 19.2.4 (non-uniform Catmull-Rom by default).
template <class T>
struct SplineInterpolator : KeyedInterpolator<T> {
  bool closed = false;
  std::vector<T> keyVelocity;
  bool normalizeVelocity = false;
};
struct SplinePositionInterpolator : SplineInterpolator<glm::vec3> {};
struct SplinePositionInterpolator2D : SplineInterpolator<glm::vec2> {};
struct SplineScalarInterpolator : SplineInterpolator<float> {};

// --- Event utilities (ISO/IEC 19775-1, 30) ----------------------------------------------------
// Inputs and outputs are members, as the interpolators'; what each does on an event is in
// scene/event_utilities.cpp. MFBool is held as int32_t 0 or 1 (FieldType::MFBool).
struct BooleanFilter : Node {
  bool set_boolean = false;
  bool inputFalse = false, inputTrue = true, inputNegate = false;
};
struct BooleanToggle : Node {
  bool set_boolean = false;
  bool toggle = false;
};
struct BooleanTrigger : Node {
  double set_triggerTime = 0.0;
  bool triggerTrue = true;
};
struct IntegerTrigger : Node {
  bool set_boolean = false;
  int32_t integerKey = -1;
  int32_t triggerValue = 0;
};
struct TimeTrigger : Node {
  bool set_boolean = false;
  double triggerTime = 0.0;
};
struct SequencerNode : Node {
  std::vector<float> key;
  std::vector<int32_t> keyValue;  // MFBool (0 or 1) or MFInt32
  float set_fraction = 0.0f;
  bool next = false, previous = false;
  // Which keyValue was sent last; -1 none yet. Not a field: state of the event runtime, which
  // resets it with the fields.
  int64_t index = -1;
};
struct BooleanSequencer : SequencerNode {
  bool value_changed = false;
};
struct IntegerSequencer : SequencerNode {
  int32_t value_changed = 0;
};

// --- Followers (ISO/IEC 19775-1, 39) ----------------------------------------------------------
// The value chases or is damped towards its destination over time (scene/followers.cpp; their
// buffers are state of the event runtime, not fields).
template <class T>
struct FollowerNode : Node {
  T initialDestination{}, initialValue{};
  T set_destination{}, set_value{};
  T value_changed{};
  bool isActive = false;
};
template <class T>
struct DamperNode : FollowerNode<T> {
  int32_t order = 3;   // 0 to 5 filters in a row
  double tau = 0.3;    // seconds; 0: the destination at once
  float tolerance = -1.0f;  // below 0: the browser's (1e-4)
};
template <class T>
struct ChaserNode : FollowerNode<T> {
  double duration = 1.0;
};
template <class T, class Base>
struct WithDefault : Base {
  explicit WithDefault(T v) { this->initialDestination = this->initialValue = this->set_destination = this->set_value = this->value_changed = v; }
};
struct ColorDamper : WithDefault<glm::vec3, DamperNode<glm::vec3>> { ColorDamper() : WithDefault(glm::vec3(0.8f)) {} };
struct CoordinateDamper : DamperNode<std::vector<glm::vec3>> {};
struct OrientationDamper : WithDefault<glm::vec4, DamperNode<glm::vec4>> { OrientationDamper() : WithDefault({0, 1, 0, 0}) {} };
struct PositionDamper : DamperNode<glm::vec3> {};
struct PositionDamper2D : DamperNode<glm::vec2> {};
struct ScalarDamper : DamperNode<float> {};
struct TexCoordDamper2D : DamperNode<std::vector<glm::vec2>> {};
struct ColorChaser : WithDefault<glm::vec3, ChaserNode<glm::vec3>> { ColorChaser() : WithDefault(glm::vec3(0.8f)) {} };
struct CoordinateChaser : ChaserNode<std::vector<glm::vec3>> {};
struct OrientationChaser : WithDefault<glm::vec4, ChaserNode<glm::vec4>> { OrientationChaser() : WithDefault({0, 1, 0, 0}) {} };
struct PositionChaser : ChaserNode<glm::vec3> {};
struct PositionChaser2D : ChaserNode<glm::vec2> {};
struct ScalarChaser : ChaserNode<float> {};
struct TexCoordChaser2D : ChaserNode<std::vector<glm::vec2>> {};

}  // namespace x3d
