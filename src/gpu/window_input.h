// The window's GLFW callbacks: they only collect input (keys by name, drags, the wheel), which
// the loop turns into camera moves and actions once per look, so that a burst of cursor events
// costs one redraw.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "scene/key_sensors.h"

struct GLFWwindow;

namespace gpu {

// What the GLFW callbacks collect between two looks of the loop.
struct Input {
  std::vector<std::string> keys;  // names as in script.h ("escape": the Escape key)
  // Every key down and up with its character, for the scene's KeySensors and StringSensors.
  std::vector<scene::KeyInput> sensorKeys;
  int lastKey = -1;  // the key whose character the character callback brings next
  std::unordered_map<int, std::string> typed;  // key -> the character its press typed
  int dragButton = -1;
  double lastX = 0, lastY = 0;
  double rotateX = 0, rotateY = 0, panX = 0, panY = 0, wheel = 0;
  bool exposed = false;  // the window system asks for a redraw (expose, focus...)
  // The left button going down or up and the cursor moving, in order, where (in window
  // coordinates; `pixels`: in the picture's pixels, as a script gives them). Moves between two
  // button events are merged into the last one.
  struct PointerEvent {
    enum class Kind { Press, Release, Move } kind;
    double x, y;
    bool pixels = false;
  };
  std::vector<PointerEvent> pointer;
  void moveTo(double x, double y, bool pixels = false) {
    if (!pointer.empty() && pointer.back().kind == PointerEvent::Kind::Move) pointer.back() = {PointerEvent::Kind::Move, x, y, pixels};
    else pointer.push_back({PointerEvent::Kind::Move, x, y, pixels});
  }
};

// The key sensors' inputs for a key `name` of script.h pressed and released (none for a name
// that is no key, as "escape").
std::vector<scene::KeyInput> sensorKeysOf(const std::string& name);
// One key sensor input per character of UTF-8 `text`, down and up.
std::vector<scene::KeyInput> sensorKeysTyping(const std::string& text);

// Installs the callbacks; `input` must outlive the window.
void installCallbacks(GLFWwindow* window, Input* input);

}  // namespace gpu
