// The stepped runtime (animation.h): the world from time 0 in steps, one cascade per
// timestamp, the TimeSensors sending what changed since the last step (8.4.1).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "scene/event_cascade.h"

namespace scene::detail {
namespace {

void setOutputs(x3d::TimeSensor& s, const TimeSensorState& state) {
  s.isActive = state.isActive;
  s.fraction_changed = state.fraction;
  s.time = state.time;
  s.cycleTime = state.cycleTime;
  s.elapsedTime = state.elapsedTime;
}

// One TimeSensor at timestamp `now`, the previous step having been at `before` (-inf at the
// world's first timestamp).
void stepSensor(x3d::TimeSensor& sensor, SensorRun& run, double now, double before, Cascade& cascade) {
  auto send = [&](std::initializer_list<std::string_view> names) {
    for (std::string_view name : names) cascade.sendField(&sensor, name);
  };
  if (!run.active) {
    // A run active now began now (the world's start at the first timestamp).
    std::optional<TimeSensorState> state = timeSensorAt(sensor, now, sensor.startTime, sensor.cycleInterval, now);
    if (!state) return;
    if (state->isActive) {  // started since the last step
      run = {.active = true, .start = sensor.startTime, .interval = sensor.cycleInterval, .cycleTime = state->cycleTime,
             .begun = now};
      setOutputs(sensor, *state);
      send({"isActive", "cycleTime", "fraction_changed", "time", "elapsedTime"});
    } else if (state->time > before && state->time > 0.0) {
      // Its whole run lay between the last step and this one: it starts now, with what it sent
      // when it stopped (a run that began at its startTime), and stops at the next step (as a
      // browser drawing frames sees it).
      state = timeSensorAt(sensor, now, sensor.startTime, sensor.cycleInterval, sensor.startTime);
      run = {.active = true, .start = sensor.startTime, .interval = sensor.cycleInterval, .cycleTime = state->cycleTime,
             .begun = sensor.startTime};
      setOutputs(sensor, *state);
      sensor.isActive = true;
      send({"isActive", "cycleTime", "fraction_changed", "time", "elapsedTime"});
    }
    // (A run that ended by time 0 lay before the world began: it sends nothing.)
    return;
  }
  if (!sensor.enabled) {  // 8.4.1: disabled while active, it stops where it is
    run.active = false;
    sensor.isActive = false;
    send({"isActive"});
    return;
  }
  // While active, a new startTime or cycleInterval waits for the next run (8.4.1).
  std::optional<TimeSensorState> state = timeSensorAt(sensor, now, run.start, run.interval, run.begun);
  if (!state) return;
  bool newCycle = state->cycleTime != run.cycleTime;
  run.cycleTime = state->cycleTime;
  setOutputs(sensor, *state);
  if (newCycle) send({"cycleTime"});
  send({"fraction_changed", "time", "elapsedTime"});
  if (!state->isActive) {
    run.active = false;
    send({"isActive"});
  }
}

void runTimestamp(Animation& a, double now, double before, AnimateResult& result) {
  Cascade cascade{a, result, now};
  // The Scripts' initialize() at the first timestamp, then their prepareEvents().
  if (a.scripts) a.scripts->beginTimestamp(now, 1.0 / a.step, cascade.scriptEvents());
  // The followers first (a browser's prepareEvents): started with the world, then stepped.
  for (size_t i = 0; i < a.followers.size(); ++i) {
    x3d::Node* node = a.followers[i];
    auto sent = [&](std::string_view output) { cascade.sendField(node, output); };
    FollowerRun& run = a.followerRuns[i];
    if (run.buffer.empty()) run = startFollower(*node, sent);
    else stepFollower(*node, run, now, now - before, sent);
  }
  cascade.run();
  // The pointer's next input, if it came by now.
  if (a.pointerDone < a.pointerInputs.size() && a.pointerInputs[a.pointerDone].time <= now + 1e-9) {
    auto sensorOf = [&](const x3d::Node* node) -> x3d::PointingSensor* {
      for (x3d::PointingSensor* s : a.pointingSensors)
        if (s == node) return s;
      return nullptr;
    };
    deliverPointer(a.pointerInputs[a.pointerDone++], a.pointer, sensorOf, now,
                   [&](x3d::PointingSensor& sensor, std::string_view output) { cascade.sendField(&sensor, output); });
    cascade.run();
  }
  // The keyboard's next input, if it came by now.
  if (a.keyDone < a.keyInputs.size() && a.keyInputs[a.keyDone].time <= now + 1e-9) {
    deliverKey(a.keyInputs[a.keyDone++], a.keys, a.keySensors,
               [&](x3d::Node& sensor, std::string_view output) { cascade.sendField(&sensor, output); });
    cascade.run();
  }
  // The environmental sensors, from where the viewer is now.
  if (!a.environmentSensors.empty()) {
    SensorPlaces places = placeSensors(a.roots, a.sensorTargets, a.viewer);
    const Camera viewer = a.viewer.value_or(places.boundCamera.value_or(Camera{}));
    for (size_t i = 0; i < a.environmentSensors.size(); ++i) {
      x3d::EnvironmentSensor* sensor = a.environmentSensors[i];
      stepEnvironmentSensor(*sensor, a.environmentRuns[i], places, viewer, a.viewport, now,
                            [&](std::string_view output) { cascade.sendField(sensor, output); });
      cascade.run();
    }
  }
  // The TimeSensors in the file's order. Then again each one that was idle and still is, until
  // none starts: an event of this cascade (set_loop, startTime, enabled) may have started one
  // stepped before the event came. It starts at this timestamp wherever it stands in the file,
  // as X_ITE's does; each starts at most once, so this ends.
  std::vector<bool> idle(a.sensors.size());
  for (size_t i = 0; i < a.sensors.size(); ++i) {
    idle[i] = !a.runs[i].active;
    stepSensor(*a.sensors[i], a.runs[i], now, before, cascade);
    cascade.run();
  }
  for (bool started = true; started;) {
    started = false;
    for (size_t i = 0; i < a.sensors.size(); ++i) {
      if (!idle[i] || a.runs[i].active) continue;
      stepSensor(*a.sensors[i], a.runs[i], now, before, cascade);
      cascade.run();
      started = started || a.runs[i].active;
    }
  }
  // eventsProcessed() of the Scripts that received events; what they send goes on in this
  // cascade (each field still sends once per timestamp, so this ends).
  while (a.scripts && a.scripts->eventsProcessed(now, cascade.scriptEvents())) cascade.run();
  ++result.steps;
}

// Back to the file's scripts: the heaps, the fields scripts set, the ROUTEs they added.
void restartScripts(Animation& a) {
  if (!a.scripts) return;
  a.scripts->restart();
  if (a.routes.size() == a.fileRoutes) return;
  a.routes.resize(a.fileRoutes);
  a.routesFrom.clear();
  for (size_t r = 0; r < a.routes.size(); ++r) a.routesFrom[{a.routes[r].from, a.routes[r].fromField}].push_back(r);
}

bool canSend(const x3d::FieldBinding& f) { return f.access == x3d::Access::OutputOnly || f.access == x3d::Access::InputOutput; }
bool canReceive(const x3d::FieldBinding& f) { return f.access == x3d::Access::InputOnly || f.access == x3d::Access::InputOutput; }

}  // namespace

std::string scriptRoute(Animation& a, x3d::Node& from, const std::string& fromField, x3d::Node& to,
                        const std::string& toField, bool add) {
  const x3d::FieldBinding* out = from.type ? x3d::findField(*from.type, fromField) : nullptr;
  const x3d::FieldBinding* in = to.type ? x3d::findField(*to.type, toField) : nullptr;
  if (!out || !out->get || !canSend(*out))
    return "<" + std::string(from.typeName) + "> has no field '" + fromField + "' that sends events";
  if (!in || !in->set || !canReceive(*in))
    return "<" + std::string(to.typeName) + "> has no field '" + toField + "' that receives events";
  if (out->type != in->type)
    return "the types differ (" + std::string(x3d::fieldTypeName(out->type)) + " to " +
           std::string(x3d::fieldTypeName(in->type)) + ")";
  std::vector<size_t>& outgoing = a.routesFrom[{&from, out}];
  auto same = [&](size_t r) { return a.routes[r].to == &to && a.routes[r].toField == in; };
  auto existing = std::find_if(outgoing.begin(), outgoing.end(), same);
  if (!add) {
    if (existing != outgoing.end()) outgoing.erase(existing);
    return "";
  }
  if (existing != outgoing.end()) return "";  // 4.4.8.2: a ROUTE made twice is one
  a.scripts->noteOriginal(to, *in);
  outgoing.push_back(a.routes.size());
  a.routes.push_back({&from, out, &to, in, true});
  return "";
}

void stepTo(Animation& a, double t, AnimateResult& result) {
  const double inf = std::numeric_limits<double>::infinity();
  if (!std::isfinite(t)) {
    result.warning = "the time " + std::to_string(t) + " is not a finite number of seconds; the scene stays as it was";
    return;
  }
  if (a.lastStep) {  // the current state is between steps: back to the last step
    if (a.scripts) {  // a script's heap cannot be put back: from the start
      restore(a, a.fileState);
      restartScripts(a);
    } else {
      restore(a, *a.lastStep);
    }
    a.lastStep.reset();
  }
  double step = a.step;
  const double ticks = std::max(t, 0.0) / step;
  if (ticks > double(kMaxSteps)) {
    step = std::max(t, 0.0) / double(kMaxSteps);
    result.warning = "the time " + std::to_string(t) + " s is " + std::to_string(int64_t(ticks)) +
                     " steps of " + std::to_string(a.step) + " s from the start; stepped in " +
                     std::to_string(kMaxSteps) + " steps of " + std::to_string(step) + " s instead";
  }
  // The last step at or before t (a hair of tolerance, so that 2.0 with 1/60 s steps is a step).
  const int64_t last = t < 0 ? -1 : int64_t(std::floor(t / step + 1e-9));
  // Back in time, or steps of another length than the state's: from the start.
  if (last < a.tick || step != a.tickStep) {
    restore(a, a.fileState);
    restartScripts(a);
  }
  a.tickStep = step;
  for (int64_t k = a.tick + 1; k <= last; ++k) {
    runTimestamp(a, double(k) * step, k == 0 ? -inf : double(k - 1) * step, result);
    a.tick = k;
  }
  const double lastTime = last < 0 ? -inf : double(last) * step;
  if (t > lastTime + 1e-9 * std::max(1.0, std::abs(t))) {  // between steps: one more timestamp, at t
    a.lastStep = take(a);
    runTimestamp(a, t, lastTime, result);
  }
  if (a.scripts) result.messages = a.scripts->takeMessages();
}

}  // namespace scene::detail
