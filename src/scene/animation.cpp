#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/event_cascade.h"
#include "scene/interpolators.h"

namespace scene {
namespace {

const char* accessName(x3d::Access a) {
  switch (a) {
    case x3d::Access::InitializeOnly: return "initializeOnly";
    case x3d::Access::InputOnly: return "inputOnly";
    case x3d::Access::OutputOnly: return "outputOnly";
    default: return "inputOutput";
  }
}

// A field the type accepts without modelling it, by its own name or as set_x / x_changed.
bool isInertField(const x3d::NodeType& type, std::string_view name) {
  auto inert = [&](std::string_view n) {
    return std::find(type.inertFields.begin(), type.inertFields.end(), n) != type.inertFields.end();
  };
  if (inert(name)) return true;
  if (name.starts_with("set_") && inert(name.substr(4))) return true;
  return name.ends_with("_changed") && inert(name.substr(0, name.size() - 8));
}

void collect(x3d::Node* node, std::unordered_set<const x3d::Node*>& seen,
             std::vector<x3d::Node*>& out) {
  if (!node || !seen.insert(node).second) return;
  out.push_back(node);
  const x3d::NodeType* type = node->type;
  if (!type) return;
  for (const x3d::SlotBinding& slot : type->slots)
    if (slot.nodes)
      for (const x3d::NodePtr& child : slot.nodes(*node)) collect(child.get(), seen, out);
}

// An interpolator whose key and keyValue do not pair up animates with what pairs, and says so.
void checkInterpolator(const x3d::Node& node, x3d::Diagnostics& diag) {
  const x3d::NodeType* type = x3d::findNodeType(node.typeName);
  const x3d::FieldBinding* key = type ? x3d::findField(*type, "key") : nullptr;
  const x3d::FieldBinding* keyValue = type ? x3d::findField(*type, "keyValue") : nullptr;
  const x3d::FieldBinding* out = type ? x3d::findField(*type, "value_changed") : nullptr;
  if (!key || !keyValue || !out) return;
  size_t keys = std::get<std::vector<float>>(key->get(node)).size();
  size_t values = std::visit(
      [](const auto& v) -> size_t {
        if constexpr (requires { v.size(); } && !std::is_same_v<std::decay_t<decltype(v)>, std::string>)
          return v.size();
        else
          return 1;
      },
      keyValue->get(node));
  // Coordinate and Normal interpolators hold several values per key.
  bool perKeyArrays = keyValue->type == out->type;
  bool fits = perKeyArrays ? (keys == 0 ? values == 0 : values % keys == 0) : values == keys;
  if (!fits)
    diag.warning(node.loc, "<" + std::string(node.typeName) + "> has " + std::to_string(keys) +
                               " keys and " + std::to_string(values) + " keyValues" +
                               (perKeyArrays ? " (not a multiple)" : "") +
                               "; the keys without values are ignored");
}

}  // namespace

std::vector<x3d::Node*> allNodes(const x3d::Scene& scene) {
  std::unordered_set<const x3d::Node*> seen;
  std::vector<x3d::Node*> out;
  for (const x3d::NodePtr& root : scene.roots) collect(root.get(), seen, out);
  for (const x3d::NodePtr& node : scene.undrawn) collect(node.get(), seen, out);
  return out;
}

std::optional<TimeSensorState> timeSensorAt(const x3d::TimeSensor& s, double t) {
  return timeSensorAt(s, t, s.startTime, s.cycleInterval, 0.0);
}

std::optional<TimeSensorState> timeSensorAt(const x3d::TimeSensor& s, double t, double startTime,
                                            double cycleInterval, double begun) {
  if (!s.enabled || !(cycleInterval > 0.0) || t < startTime) return std::nullopt;
  // 8.4.1: a stopTime at or before startTime is ignored.
  const double inf = std::numeric_limits<double>::infinity();
  const double stop = s.stopTime > startTime ? s.stopTime : inf;
  const double end = s.loop ? stop : std::min(stop, startTime + cycleInterval);
  TimeSensorState state{.isActive = t < end};
  const double now = state.isActive ? t : end;
  const double cycles = (now - startTime) / cycleInterval;
  double whole = std::floor(cycles);
  double fraction = cycles - whole;
  // 8.4.1: at the end of a cycle fraction_changed is 1, not 0. A run without loop that ended
  // by itself ended at the end of its one cycle, whatever (now - startTime) / cycleInterval
  // rounds to (a startTime of 0.7333 and an interval of 0.2 give 1 + 2e-16).
  if (!state.isActive && !s.loop && end == startTime + cycleInterval) fraction = 1.0, whole = 0.0;
  else if (fraction == 0.0 && now > std::max(startTime, begun)) fraction = 1.0, whole -= 1.0;
  state.fraction = static_cast<float>(fraction);
  state.time = now;
  state.elapsedTime = now - startTime;
  state.cycleTime = startTime + whole * cycleInterval;
  return state;
}

Animation prepareAnimation(x3d::Scene& scene, x3d::Diagnostics& diag) {
  Animation a;
  std::vector<x3d::Node*> nodes = allNodes(scene);
  for (x3d::Node* node : nodes) {
    if (node->kind == x3d::NodeKind::TimeSensor) {
      auto* sensor = static_cast<x3d::TimeSensor*>(node);
      a.sensors.push_back(sensor);
      if (!(sensor->cycleInterval > 0.0))
        diag.warning(node->loc, "<TimeSensor> cycleInterval " + std::to_string(sensor->cycleInterval) +
                                    " is not above 0; the sensor sends nothing");
    }
    checkInterpolator(*node, diag);
  }
  std::set<std::pair<const x3d::Node*, const x3d::FieldBinding*>> saved;
  auto save = [&](x3d::Node* node, const x3d::FieldBinding* field) {
    if (saved.insert({node, field}).second) a.initial.push_back({node, field, field->get(*node)});
  };
  auto stepBecause = [&](const x3d::FileLoc& loc, const std::string& what) {
    if (!a.stepped) a.stepped = true, a.steppedBecause = what + " (" + loc.file + ":" + std::to_string(loc.line) + ")";
  };
  std::vector<x3d::Script*> scripts;
  for (x3d::Node* node : nodes) {
    if (node->kind == x3d::NodeKind::Script) {
      auto* script = static_cast<x3d::Script*>(node);
      if (script->sourceCode.empty()) continue;  // warned about by the builder
      scripts.push_back(script);
      stepBecause(node->loc, "a <Script>");
      for (const x3d::FieldBinding& f : node->type->fields)  // a Script's fields are its state
        if (f.get && f.set) save(node, &f);
      continue;
    }
    if (x3d::isEnvironmentSensor(node->kind)) {
      a.environmentSensors.push_back(static_cast<x3d::EnvironmentSensor*>(node));
      for (const x3d::FieldBinding& f : node->type->fields)  // their outputs are state
        if (f.get && f.set) save(node, &f);
      if (node->kind == x3d::NodeKind::TransformSensor)
        if (const x3d::NodePtr& target = static_cast<x3d::TransformSensor*>(node)->targetObject)
          a.sensorTargets.insert(target.get());
      continue;
    }
    if (x3d::isKeyDeviceSensor(node->kind)) {
      a.keySensors.push_back(node);
      for (const x3d::FieldBinding& f : node->type->fields)
        if (f.get && f.set) save(node, &f);
      continue;
    }
    if (x3d::isPointingSensor(node->kind)) {
      a.pointingSensors.push_back(static_cast<x3d::PointingSensor*>(node));
      for (const x3d::FieldBinding& f : node->type->fields)
        if (f.get && f.set) save(node, &f);
      continue;
    }
    if (!x3d::isEventUtility(node->kind) && !x3d::isFollower(node->kind)) continue;
    for (const x3d::FieldBinding& f : node->type->fields)
      if (f.get && f.set) save(node, &f);
    if (x3d::isFollower(node->kind)) {
      a.followerIndex[node] = a.followers.size();
      a.followers.push_back(node);
      stepBecause(node->loc, "a follower <" + std::string(node->typeName) + ">");
      if (std::string tooBig = followerTooBig(*node); !tooBig.empty()) diag.warning(node->loc, tooBig);
    }
    if (node->kind == x3d::NodeKind::BooleanSequencer || node->kind == x3d::NodeKind::IntegerSequencer)
      a.sequencers.push_back(static_cast<x3d::SequencerNode*>(node));
  }
  for (const x3d::Route& r : scene.routes) {
    auto endpoint = [&](const std::string& nodeName, const std::string& fieldName, bool output,
                        x3d::Node*& node, const x3d::FieldBinding*& field) {
      const char* side = output ? "fromNode" : "toNode";
      node = (output ? r.from : r.to).get();
      if (!node) {
        auto it = scene.defs.find(nodeName);
        if (it == scene.defs.end()) {
          diag.warning(r.loc, std::string("ROUTE ") + side + " '" + nodeName +
                                  "' names no DEF; ROUTE ignored");
          return false;
        }
        node = it->second.get();
      }
      const x3d::NodeType* type = node->type;
      // An unsupported node (warned about once by the parser) or one with no picture (a
      // TouchSensor): the ROUTE goes nowhere, silently.
      if (!type || type->noPicture) return false;
      field = type ? x3d::findField(*type, fieldName) : nullptr;
      // Valid X3D fields that change nothing in the picture (Viewpoint isBound, a bindable's
      // set_bind...): the ROUTE is valid and goes nowhere, silently.
      if (!field && isInertField(*type, fieldName)) return false;
      if (!field || !field->get || !field->set) {
        diag.warning(r.loc, "ROUTE: <" + std::string(node->typeName) + "> '" + nodeName +
                                "' has no field '" + fieldName + "'; ROUTE ignored");
        return false;
      }
      bool ok = output ? field->access == x3d::Access::OutputOnly ||
                             field->access == x3d::Access::InputOutput
                       : field->access == x3d::Access::InputOnly ||
                             field->access == x3d::Access::InputOutput;
      if (!ok) {
        diag.warning(r.loc, "ROUTE: field '" + fieldName + "' of '" + nodeName + "' is " +
                                accessName(field->access) + " and cannot " +
                                (output ? "send" : "receive") + " events; ROUTE ignored");
        return false;
      }
      return true;
    };
    Route route{};
    if (!endpoint(r.fromNode, r.fromField, true, route.from, route.fromField) ||
        !endpoint(r.toNode, r.toField, false, route.to, route.toField))
      continue;
    if (route.fromField->type != route.toField->type) {
      diag.warning(r.loc, "ROUTE from " + r.fromNode + "." + r.fromField + " (" +
                              std::string(x3d::fieldTypeName(route.fromField->type)) + ") to " +
                              r.toNode + "." + r.toField + " (" +
                              std::string(x3d::fieldTypeName(route.toField->type)) +
                              "): the types differ; ROUTE ignored");
      continue;
    }
    a.routesFrom[{route.from, route.fromField}].push_back(a.routes.size());
    a.routes.push_back(route);
    save(route.to, route.toField);
    // What makes state build up over events: a toggle's count of TRUEs, a trigger's time of
    // its event, a sequencer stepped by next/previous, a TimeSensor started or stopped by one,
    // an output that is sent for some inputs only.
    const x3d::NodeKind to = route.to->kind;
    std::string_view input = route.toField->name;
    if (to == x3d::NodeKind::BooleanToggle || to == x3d::NodeKind::TimeTrigger)
      stepBecause(r.loc, "a ROUTE into " + std::string(route.to->typeName));
    else if ((to == x3d::NodeKind::BooleanSequencer || to == x3d::NodeKind::IntegerSequencer) &&
             (input == "next" || input == "previous"))
      stepBecause(r.loc, "a ROUTE into " + std::string(route.to->typeName) + "." + std::string(input));
    else if (to == x3d::NodeKind::TimeSensor)
      stepBecause(r.loc, "a ROUTE into TimeSensor." + std::string(input));
    else if (x3d::isEnvironmentSensor(route.from->kind) || x3d::isPointingSensor(route.from->kind) ||
             x3d::isKeyDeviceSensor(route.from->kind))
      stepBecause(r.loc, "a ROUTE from " + std::string(route.from->typeName));
    // inputTrue and inputFalse send only for one value: what they drive holds the last one.
    else if (route.from->kind == x3d::NodeKind::BooleanFilter && route.fromField->name != "inputNegate")
      stepBecause(r.loc, "a ROUTE from BooleanFilter." + std::string(route.fromField->name));
  }
  if (!scripts.empty()) a.scripts = std::make_unique<ScriptRuntime>(std::move(scripts), scene);
  if (!a.environmentSensors.empty()) {
    a.roots = scene.roots;
    a.environmentRuns.assign(a.environmentSensors.size(), {});
  }
  a.runs.assign(a.sensors.size(), {});
  a.followerRuns.assign(a.followers.size(), {});
  a.keys = enableOneKeySensor(a.keySensors);
  a.fileRoutes = a.routes.size();
  a.fileState = detail::take(a);
  return a;
}

namespace detail {

Animation::Snapshot take(const Animation& a) {
  Animation::Snapshot s{
      .runs = a.runs,
      .followerRuns = a.followerRuns,
      .environmentRuns = a.environmentRuns,
      .pointerDone = a.pointerDone,
      .pointer = a.pointer,
      .keyDone = a.keyDone,
      .keys = a.keys,
      .tick = a.tick};
  s.fields.reserve(a.initial.size());
  for (const Animation::Saved& saved : a.initial) s.fields.push_back(saved.field->get(*saved.node));
  for (const x3d::TimeSensor* t : a.sensors)
    s.outputs.push_back({.isActive = t->isActive, .fraction = t->fraction_changed, .time = t->time,
                         .cycleTime = t->cycleTime, .elapsedTime = t->elapsedTime});
  for (const x3d::SequencerNode* q : a.sequencers) s.indices.push_back(q->index);
  return s;
}

void restore(Animation& a, const Animation::Snapshot& s) {
  for (size_t i = 0; i < a.initial.size(); ++i) a.initial[i].field->set(*a.initial[i].node, s.fields[i]);
  for (size_t i = 0; i < a.sensors.size(); ++i) {
    x3d::TimeSensor& t = *a.sensors[i];
    const TimeSensorState& o = s.outputs[i];
    t.isActive = o.isActive, t.fraction_changed = o.fraction, t.time = o.time;
    t.cycleTime = o.cycleTime, t.elapsedTime = o.elapsedTime;
  }
  for (size_t i = 0; i < a.sequencers.size(); ++i) a.sequencers[i]->index = s.indices[i];
  a.runs = s.runs;
  a.followerRuns = s.followerRuns;
  a.environmentRuns = s.environmentRuns;
  a.pointerDone = s.pointerDone;
  a.pointer = s.pointer;
  a.keyDone = s.keyDone;
  a.keys = s.keys;
  a.tick = s.tick;
}

}  // namespace detail

namespace {

// The closed form (animation.h): the file's values, then one cascade at t.
void animateClosedForm(Animation& a, double t, AnimateResult& result) {
  for (const Animation::Saved& s : a.initial) s.field->set(*s.node, s.value);
  for (x3d::SequencerNode* q : a.sequencers) q->index = -1;
  result.steps = 1;
  detail::Cascade cascade{a, result, t};
  for (x3d::TimeSensor* sensor : a.sensors) {
    std::optional<TimeSensorState> state = timeSensorAt(*sensor, t);
    // Not started, or its run ended by time 0, before the world began: it sends nothing.
    if (!state || (!state->isActive && state->time <= 0.0)) continue;
    sensor->isActive = state->isActive;
    sensor->fraction_changed = state->fraction;
    sensor->time = state->time;
    sensor->cycleTime = state->cycleTime;
    sensor->elapsedTime = state->elapsedTime;
    for (std::string_view name : {"isActive", "cycleTime", "fraction_changed", "time", "elapsedTime"})
      cascade.sendField(sensor, name);
    cascade.run();
  }
}

}  // namespace

AnimateResult animate(Animation& a, double t) {
  AnimateResult result;
  std::vector<x3d::FieldValue> before;
  before.reserve(a.initial.size());
  for (const Animation::Saved& s : a.initial) before.push_back(s.field->get(*s.node));
  if (a.stepped) detail::stepTo(a, t, result);
  else animateClosedForm(a, t, result);
  for (size_t i = 0; i < a.initial.size(); ++i)
    if (a.initial[i].field->get(*a.initial[i].node) != before[i]) result.changed.insert(a.initial[i].node);
  return result;
}

void animate(x3d::Scene& scene, double t, x3d::Diagnostics& diagnostics) {
  Animation a = prepareAnimation(scene, diagnostics);
  animate(a, t);
}

}  // namespace scene
