#include "scene/key_sensors.h"

#include <algorithm>

namespace scene {
namespace {

using SendTo = std::function<void(x3d::Node&, std::string_view)>;

template <class T>
void set(x3d::Node& sensor, T& output, const T& value, std::string_view name, const SendTo& sent) {
  output = value;  // a key sensor sends each key, the same one twice included
  sent(sensor, name);
}

void keySensor(x3d::KeySensor& s, const KeyInput& in, bool firstDown, bool lastUp, const SendTo& sent) {
  using M = KeyInput::Modifier;
  if (in.pressed && firstDown) set(s, s.isActive, true, "isActive", sent);
  if (in.modifier == M::Shift) set(s, s.shiftKey, in.pressed, "shiftKey", sent);
  else if (in.modifier == M::Control) set(s, s.controlKey, in.pressed, "controlKey", sent);
  else if (in.modifier == M::Alt) set(s, s.altKey, in.pressed, "altKey", sent);
  else if (in.actionKey != kNoAction && in.pressed) set(s, s.actionKeyPress, in.actionKey, "actionKeyPress", sent);
  else if (in.actionKey != kNoAction) set(s, s.actionKeyRelease, in.actionKey, "actionKeyRelease", sent);
  else if (!in.text.empty() && in.pressed) set(s, s.keyPress, in.text, "keyPress", sent);
  else if (!in.text.empty()) set(s, s.keyRelease, in.text, "keyRelease", sent);
  if (!in.pressed && lastUp) set(s, s.isActive, false, "isActive", sent);
}

// The last UTF-8 character of `text` taken off.
void dropLastCharacter(std::string& text) {
  size_t n = text.size();
  while (n > 0 && (static_cast<unsigned char>(text[n - 1]) & 0xC0) == 0x80) --n;  // continuation bytes
  text.resize(n > 0 ? n - 1 : 0);
}

void stringSensor(x3d::StringSensor& s, const KeyInput& in, const SendTo& sent) {
  if (!in.pressed || in.text.empty()) return;
  if (in.text == "\n") {
    if (!s.isActive) return;
    set(s, s.finalText, s.enteredText, "finalText", sent);
    set(s, s.isActive, false, "isActive", sent);
  } else if (in.text == "\b") {
    if (!s.isActive || !s.deletionAllowed || s.enteredText.empty()) return;
    dropLastCharacter(s.enteredText);
    sent(s, "enteredText");
  } else {
    if (!s.isActive) {
      s.enteredText.clear();
      set(s, s.isActive, true, "isActive", sent);
    }
    s.enteredText += in.text;
    sent(s, "enteredText");
  }
}

bool& enabledOf(x3d::Node& node) {
  // Only the two key device sensor kinds are in the list (animation.cpp).
  return node.kind == x3d::NodeKind::KeySensor ? static_cast<x3d::KeySensor&>(node).enabled
                                               : static_cast<x3d::StringSensor&>(node).enabled;
}

bool& isActiveOf(x3d::Node& node) {
  return node.kind == x3d::NodeKind::KeySensor ? static_cast<x3d::KeySensor&>(node).isActive
                                               : static_cast<x3d::StringSensor&>(node).isActive;
}

std::vector<char> enabledStates(const std::vector<x3d::Node*>& sensors) {
  std::vector<char> states;
  for (x3d::Node* node : sensors) states.push_back(enabledOf(*node));
  return states;
}

}  // namespace

KeyState enableOneKeySensor(const std::vector<x3d::Node*>& sensors) {
  bool later = false;
  for (auto it = sensors.rbegin(); it != sensors.rend(); ++it) {
    bool& enabled = enabledOf(**it);
    if (enabled && later) enabled = false;
    later = later || enabled;
  }
  return KeyState{.enabled = enabledStates(sensors)};
}

void deliverKey(const KeyInput& input, KeyState& state, const std::vector<x3d::Node*>& sensors,
                const std::function<void(x3d::Node&, std::string_view)>& sent) {
  const int before = state.held;
  state.held = input.pressed ? before + 1 : std::max(0, before - 1);
  const bool firstDown = input.pressed && before == 0, lastUp = !input.pressed && before == 1;
  // A sensor enabled since the last key takes over (the last such in document order): the
  // others that are enabled are sent enabled FALSE, and isActive FALSE if they were active.
  x3d::Node* taking = nullptr;
  for (size_t i = 0; i < sensors.size(); ++i)
    if (enabledOf(*sensors[i]) && (i >= state.enabled.size() || !state.enabled[i])) taking = sensors[i];
  if (taking)
    for (x3d::Node* node : sensors)
      if (node != taking && enabledOf(*node)) {
        set(*node, enabledOf(*node), false, "enabled", sent);
        if (isActiveOf(*node)) set(*node, isActiveOf(*node), false, "isActive", sent);
      }
  state.enabled = enabledStates(sensors);
  for (x3d::Node* node : sensors) {
    if (node->kind == x3d::NodeKind::KeySensor) {
      auto& s = static_cast<x3d::KeySensor&>(*node);
      if (s.enabled) keySensor(s, input, firstDown, lastUp, sent);
    } else if (node->kind == x3d::NodeKind::StringSensor) {
      auto& s = static_cast<x3d::StringSensor&>(*node);
      if (s.enabled) stringSensor(s, input, sent);
    }
  }
}

}  // namespace scene
