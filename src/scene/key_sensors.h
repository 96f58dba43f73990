// KeySensor and StringSensor (ISO/IEC 19775-1, 21.4) in the stepped event runtime
// (animation.h). Key inputs are logged with their time as the pointer's are
// (pointing_sensors.h) and delivered one per timestamp, so that the same keys give the same
// events when the world is stepped again from 0.
//
// One key device sensor at a time (21.2): enabling one sends enabled FALSE to any other that
// is enabled. Of the file's, the last enabled one in document order is the one
// (enableOneKeySensor, as the file's sensors are enabled one after the other as it loads); one
// a ROUTE or script enables later takes over at the next key (deliverKey).
//
// KeySensor: isActive TRUE at a press while no other key is down, FALSE at the release of the
// last key down; a character key sends keyPress and keyRelease (the character), an action
// key actionKeyPress and actionKeyRelease, Shift, Control and Alt shiftKey, controlKey and
// altKey TRUE and FALSE.
// StringSensor: the first character typed makes it active and starts enteredText anew; each
// character is added, Backspace ("\b") takes the last one back when deletionAllowed, and
// Enter ("\n") sends finalText and isActive FALSE.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "x3d/nodes_sensors.h"

namespace scene {

// The action keys' codes (21.4.1).
enum ActionKey : int32_t {
  kNoAction = 0, kF1 = 1, kF12 = 12, kHome = 13, kEnd = 14, kPageUp = 15, kPageDown = 16,
  kUp = 17, kDown = 18, kLeft = 19, kRight = 20,
};

struct KeyInput {
  enum class Modifier { None, Shift, Control, Alt };
  double time = 0.0;  // set by World::key
  bool pressed = true;
  std::string text;                  // a character key's character (UTF-8); "\n" Enter, "\b" Backspace
  int32_t actionKey = kNoAction;     // an action key's code
  Modifier modifier = Modifier::None;
};

// What the sensors last saw.
struct KeyState {
  int held = 0;  // keys down
  std::vector<char> enabled;  // each sensor's `enabled` at the last key (or the start)
};

// The file's state: all but the last enabled sensor disabled. Returns the state to start from.
KeyState enableOneKeySensor(const std::vector<x3d::Node*>& sensors);

// One input at a timestamp; `sent(sensor, output)` for each output that sends an event.
void deliverKey(const KeyInput& input, KeyState& state, const std::vector<x3d::Node*>& sensors,
                const std::function<void(x3d::Node&, std::string_view)>& sent);

}  // namespace scene
