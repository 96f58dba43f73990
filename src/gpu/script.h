// Scripted window input (--script), for tests and bug reports: what a user would do, one
// command before each frame, separated by ';':
//   rotate YAW PITCH   degrees, as an EXAMINE left drag whatever the NavigationInfo type
//                      (positive: the camera swings right, up)
//   pan DX DY          pixels, as a right drag (y down)
//   zoom STEPS         wheel clicks (positive: closer)
//   click X Y          the left button down and up at pixel (X, Y) of the picture (y down): a
//                      TouchSensor over what is there is clicked, else nothing happens
//   drag X1 Y1 X2 Y2   the left button down at (X1, Y1), moved in 8 steps to (X2, Y2) and up
//                      there: a drag sensor over the start follows it, else the camera turns
//                      as with a left drag
//   key NAME           a key press: 1 2 3 h m space r s home pageup pagedown f1 q enter
//                      backspace (the scene's KeySensors and StringSensors see it too)
//   type TEXT          each character of TEXT (to the end of the command) pressed and released,
//                      for the scene's KeySensors and StringSensors only
//   resize W H         set the window size
//   reload             as R
//   wait SECONDS       let the window run on its own that long (idle when still)
//   cpu                print the CPU time the process has used (getrusage user + sys)
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace gpu {

struct ScriptCommand {
  enum class Kind { Rotate, Pan, Zoom, Click, Drag, Key, Type, Resize, Reload, Wait, Cpu } kind;
  float a = 0, b = 0, c = 0, d = 0;
  std::string key;   // Key: the lower-case name
  std::string text;  // Type: the characters, UTF-8
};

// nullopt with `error` set when a command is unknown or its numbers are missing or malformed.
std::optional<std::vector<ScriptCommand>> parseScript(const std::string& text, std::string* error);

}  // namespace gpu
