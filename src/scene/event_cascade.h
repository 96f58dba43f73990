// One event cascade (ISO/IEC 19775-1, 4.4.8.3): the events of one timestamp carried through the
// ROUTEs breadth first, each field sending at most one event per timestamp (which breaks
// loops). Interpolators and event utilities react to what they receive. Shared by the closed
// form (animation.cpp) and the stepped runtime (event_stepping.cpp); not part of the interface.
#pragma once
#include <deque>
#include <set>

#include "scene/animation.h"
#include "scene/event_utilities.h"
#include "scene/followers.h"
#include "scene/interpolators.h"

namespace scene::detail {

// Browser.addRoute (add) or deleteRoute from a script: "" or why not (event_stepping.cpp).
std::string scriptRoute(Animation& a, x3d::Node& from, const std::string& fromField, x3d::Node& to,
                        const std::string& toField, bool add);

struct Cascade {
  Animation& animation;
  AnimateResult& result;
  double now;  // the timestamp
  std::set<std::pair<const x3d::Node*, const x3d::FieldBinding*>> sent;
  struct Delivery {
    x3d::Node* node;
    const x3d::FieldBinding* field;
    x3d::FieldValue value;
  };
  std::deque<Delivery> queue;

  void send(x3d::Node* node, const x3d::FieldBinding* field, const x3d::FieldValue& value) {
    if (!sent.insert({node, field}).second) {
      ++result.dropped;  // 4.4.8.3: one event per field per timestamp
      return;
    }
    auto it = animation.routesFrom.find({node, field});
    if (it == animation.routesFrom.end()) return;
    for (size_t r : it->second) {
      const Route& route = animation.routes[r];
      queue.push_back({route.to, route.toField, value});
      if (route.added) result.changed.insert(route.to);  // not in the reset list
    }
  }

  void sendField(x3d::Node* node, std::string_view name) {
    const x3d::NodeType* type = node->type;
    if (const x3d::FieldBinding* f = type ? x3d::findField(*type, name) : nullptr)
      send(node, f, f->get(*node));
  }

  // What a Script's calls send: its outputs on their ROUTEs, its sets of other nodes' fields
  // as events to them.
  ScriptRuntime::Events scriptEvents() {
    return {.sent = [this](x3d::Node& node, const x3d::FieldBinding& field) { send(&node, &field, field.get(node)); },
            .deliver = [this](x3d::Node& node, const x3d::FieldBinding& field, const x3d::FieldValue& value) {
              queue.push_back({&node, &field, value});
              result.changed.insert(&node);
            },
            .reshaped = [this](x3d::Node& node) { result.changed.insert(&node); },
            .route = [this](x3d::Node& from, const std::string& fromField, x3d::Node& to, const std::string& toField,
                            bool add) { return scriptRoute(animation, from, fromField, to, toField, add); }};
  }

  void run() {
    while (!queue.empty()) {
      Delivery d = std::move(queue.front());
      queue.pop_front();
      ++result.events;
      d.field->set(*d.node, d.value);
      if (d.field->access == x3d::Access::InputOutput) send(d.node, d.field, d.value);
      if (d.field->name == "set_fraction" && interpolate(*d.node)) sendField(d.node, "value_changed");
      else if (x3d::isEventUtility(d.node->kind))
        reactToEvent(*d.node, d.field->name, now, [&](std::string_view output) { sendField(d.node, output); });
      else if (d.node->kind == x3d::NodeKind::Script && animation.scripts)
        animation.scripts->input(static_cast<x3d::Script&>(*d.node), *d.field, now, scriptEvents());
      else if (x3d::isFollower(d.node->kind))
        followerInput(*d.node, animation.followerRuns[animation.followerIndex.at(d.node)], d.field->name, now,
                      [&](std::string_view output) { sendField(d.node, output); });
    }
  }
};

// The runtime's whole state, to go back to (the file's state, the last step).
Animation::Snapshot take(const Animation& a);
void restore(Animation& a, const Animation::Snapshot& s);

// The stepped runtime (event_stepping.cpp): from the last step (or from 0) to t.
void stepTo(Animation& a, double t, AnimateResult& result);

}  // namespace scene::detail
