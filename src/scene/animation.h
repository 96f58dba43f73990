// The animation runtime (ISO/IEC 19775-1, 4.4.8, 8, 30 and 39): TimeSensors, interpolators, the
// event utilities, the followers and the ROUTE event cascade, run on the node graph. animate() sets the
// graph's fields to their values at simulation time t; flatten() then turns the graph into a
// DrawList as for a still.
//
// Two ways to t, chosen per scene by prepareAnimation():
//
// Stepped, for a scene with state that builds up over events (a Script, a follower, a BooleanToggle or
// TimeTrigger that receives events, a sequencer's next or previous routed, a ROUTE into a
// TimeSensor, from an environmental or pointing device sensor, or from BooleanFilter's inputTrue or inputFalse,
// which send for one value only):
// the world runs from time 0 in steps of Animation::step (1/60 s by default), one cascade per
// timestamp, each TimeSensor sending what changed since the last step as 8.4.1 says (isActive
// at its start and end, fraction_changed and time while active, cycleTime at each cycle), then
// one more timestamp at t itself when t is between steps. The steps are always the multiples
// of the step, whichever times were asked for before, so the same scene, t and step give the
// same state; going back in time runs again from 0 (event_stepping.cpp).
//
// Closed form, for every other scene: the state at t is computed directly, not by stepping
// from 0: every TimeSensor's outputs at t come from closed forms (timeSensorAt), and one
// cascade at timestamp t carries them through the ROUTEs. Before that cascade every field a
// ROUTE writes is reset to its value in the file, so the result does not depend on earlier
// calls. Without state both ways give the same picture (events_test shows it on every
// animated scene of scenes/ and the course's). What X3D would make depend on history is decided so:
//   - a TimeSensor that has not started by t (t < startTime, or enabled FALSE), or whose run
//     ended by time 0 (before the world began), sends nothing: the fields it drives keep
//     their values from the file;
//   - a TimeSensor that has stopped by t sends, at t, what it sent when it stopped (its final
//     fraction_changed, time = the stop time, isActive FALSE): a chain it drove stays where it
//     was left;
//   - all sensors fire in one cascade at t, in document order; each field sends at most one
//     event per timestamp (4.4.8.3), which breaks loops; an event reaching a field twice
//     (fan-in) leaves the later value, in breadth-first order of the cascade;
//   - isActive and cycleTime are sent at t too, as the state they hold, not only when they
//     change; pauseTime and resumeTime are read but not run.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "scene/environment_sensors.h"
#include "scene/followers.h"
#include "scene/key_sensors.h"
#include "scene/pointing_sensors.h"
#include "scene/script_runtime.h"
#include "x3d/diagnostics.h"
#include "x3d/node_types.h"
#include "x3d/nodes_animation.h"

namespace scene {

// What a TimeSensor sends at time t; nullopt when it sends nothing (not started, disabled).
struct TimeSensorState {
  bool isActive = false;
  float fraction = 0.0f;
  double time = 0.0, cycleTime = 0.0, elapsedTime = 0.0;
};
std::optional<TimeSensorState> timeSensorAt(const x3d::TimeSensor& sensor, double t);
// The same with the startTime and cycleInterval of a run that began at `begun` (0 is the
// world's start). A run sends fraction 1 at the end of a cycle it ran in; one that begins on a
// cycle's boundary begins with 0, the new cycle's start (as X_ITE's started timers do).
std::optional<TimeSensorState> timeSensorAt(const x3d::TimeSensor& sensor, double t, double startTime,
                                            double cycleInterval, double begun);

// A TimeSensor's run in the stepped runtime: active since `start`, with the startTime and
// cycleInterval it had then (8.4.1: set_startTime and set_cycleInterval wait while active).
struct SensorRun {
  bool active = false;
  double start = 0.0, interval = 1.0, cycleTime = 0.0, begun = 0.0;
};

struct Route {
  x3d::Node* from;
  const x3d::FieldBinding* fromField;
  x3d::Node* to;
  const x3d::FieldBinding* toField;
  bool added = false;  // by a script's Browser.addRoute, not in the file
};

// The scene's ROUTEs resolved against its DEF map, its TimeSensors, and the file's values of
// every field a ROUTE writes. Holds raw pointers into the Scene, which must outlive it.
struct Animation {
  std::vector<Route> routes;  // document order
  std::map<std::pair<const x3d::Node*, const x3d::FieldBinding*>, std::vector<size_t>> routesFrom;
  std::vector<x3d::TimeSensor*> sensors;  // document order
  struct Saved {
    x3d::Node* node;
    const x3d::FieldBinding* field;
    x3d::FieldValue value;
  };
  // The reset list: each routed-to field once, and every field of every event utility (their
  // outputs and BooleanToggle's toggle are state too), with their values in the file.
  std::vector<Saved> initial;
  std::vector<x3d::SequencerNode*> sequencers;  // their positions are state as well
  std::vector<x3d::Node*> followers;            // dampers and chasers, document order
  std::map<const x3d::Node*, size_t> followerIndex;
  // The environmental sensors (environment_sensors.h), document order, and what they see from:
  // the scene's roots, the TransformSensors' targets, the window's camera (none: the bound
  // Viewpoint) and the picture's size.
  std::vector<x3d::EnvironmentSensor*> environmentSensors;
  std::vector<EnvironmentRun> environmentRuns;  // parallel to environmentSensors
  std::vector<x3d::NodePtr> roots;
  std::unordered_set<const x3d::Node*> sensorTargets;
  std::optional<Camera> viewer;
  Viewport viewport;
  // The pointing device sensors, and the pointer's inputs in time order (World::pointer logs them), of
  // which the first `pointerDone` were delivered (pointing_sensors.h).
  std::vector<x3d::PointingSensor*> pointingSensors;
  std::vector<PointerInput> pointerInputs;
  size_t pointerDone = 0;
  PointerState pointer;
  // The KeySensors and StringSensors, and the keys' inputs in time order (World::key), of which
  // the first `keyDone` were delivered (key_sensors.h).
  std::vector<x3d::Node*> keySensors;
  std::vector<KeyInput> keyInputs;
  size_t keyDone = 0;
  KeyState keys;
  // The Scripts with code, run in the stepped runtime (script_runtime.h); null: none.
  std::unique_ptr<ScriptRuntime> scripts;
  size_t fileRoutes = 0;  // routes[0, fileRoutes) are the file's; scripts add after them
  // Something moves over time: a TimeSensor, a follower or an environmental sensor (the viewer
  // moves), with a ROUTE to carry it, or a Script (its prepareEvents() runs at every timestamp, and it may set nodes directly).
  bool animates() const {
    return ((!sensors.empty() || !followers.empty() || !environmentSensors.empty() || !pointingSensors.empty() ||
             !keySensors.empty()) &&
            !routes.empty()) ||
           scripts;
  }

  // Stepped or closed form (above); `steppedBecause` names the first node or ROUTE that made
  // the scene stepped (empty: closed form).
  bool stepped = false;
  std::string steppedBecause;
  double step = 1.0 / 60.0;  // seconds; kMaxSteps per call at most
  struct Snapshot {
    std::vector<x3d::FieldValue> fields;   // parallel to initial
    std::vector<TimeSensorState> outputs;  // parallel to sensors
    std::vector<SensorRun> runs;
    std::vector<int64_t> indices;          // parallel to sequencers
    std::vector<FollowerRun> followerRuns;  // parallel to followers; empty buffers: not started
    std::vector<EnvironmentRun> environmentRuns;
    size_t pointerDone = 0;
    PointerState pointer;
    size_t keyDone = 0;
    KeyState keys;
    int64_t tick = -1;                     // the last step run: time tick * step
  };
  // The stepped runtime's state: the file's (to start again from), the current, and the last
  // step's when the current state is at a time between steps.
  Snapshot fileState;
  std::vector<SensorRun> runs;  // parallel to sensors
  std::vector<FollowerRun> followerRuns;  // parallel to followers
  int64_t tick = -1;
  double tickStep = 0.0;  // the step `tick` counts in
  std::optional<Snapshot> lastStep;
};

// Steps one animate() call may run: beyond that the step is made longer for that call, with
// a warning (AnimateResult::warning).
inline constexpr int64_t kMaxSteps = 2'000'000;

// Resolves the ROUTEs: one warning with the ROUTE's file:line for a missing node or field, a
// field that cannot send or receive, or differing field types; those ROUTEs are dropped.
Animation prepareAnimation(x3d::Scene& scene, x3d::Diagnostics& diagnostics);

struct AnimateResult {
  std::unordered_set<const x3d::Node*> changed;  // nodes with a field now unlike before the call
  size_t events = 0;                             // events delivered
  size_t dropped = 0;                            // events not sent: a field's second this timestamp
  size_t steps = 0;                              // timestamps run (closed form: 1)
  std::string warning;                           // the step was made longer (kMaxSteps)
  std::vector<x3d::Diagnostic> messages;         // what went wrong in scripts (script_runtime.h)
};
AnimateResult animate(Animation& animation, double t);

// One call for a scene at one time: prepare, then animate.
void animate(x3d::Scene& scene, double t, x3d::Diagnostics& diagnostics);

// Every node of the graph once, parents before children, in document order.
std::vector<x3d::Node*> allNodes(const x3d::Scene& scene);

}  // namespace scene
