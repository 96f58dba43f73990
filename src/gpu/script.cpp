#include "gpu/script.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gpu {

std::optional<std::vector<ScriptCommand>> parseScript(const std::string& text, std::string* error) {
  static const std::vector<std::string> kKeys = {"1", "2",        "3",        "h",  "m", "space", "r",     "s",
                                                 "home", "pageup", "pagedown", "f1", "q", "enter", "backspace"};
  std::vector<ScriptCommand> commands;
  std::stringstream all(text);
  std::string part;
  while (std::getline(all, part, ';')) {
    std::istringstream in(part);
    std::string name;
    if (!(in >> name)) continue;  // empty between two ';'
    auto fail = [&](const std::string& why) {
      *error = "--script: '" + part + "': " + why;
      return std::nullopt;
    };
    ScriptCommand c{};
    int numbers = 0;
    if (name == "rotate") c.kind = ScriptCommand::Kind::Rotate, numbers = 2;
    else if (name == "pan") c.kind = ScriptCommand::Kind::Pan, numbers = 2;
    else if (name == "zoom") c.kind = ScriptCommand::Kind::Zoom, numbers = 1;
    else if (name == "click") c.kind = ScriptCommand::Kind::Click, numbers = 2;
    else if (name == "drag") c.kind = ScriptCommand::Kind::Drag, numbers = 4;
    else if (name == "resize") c.kind = ScriptCommand::Kind::Resize, numbers = 2;
    else if (name == "wait") c.kind = ScriptCommand::Kind::Wait, numbers = 1;
    else if (name == "reload") c.kind = ScriptCommand::Kind::Reload;
    else if (name == "cpu") c.kind = ScriptCommand::Kind::Cpu;
    else if (name == "type") {
      // The rest of the command, less the one space after "type".
      c.kind = ScriptCommand::Kind::Type;
      std::getline(in, c.text);
      if (!c.text.empty() && c.text[0] == ' ') c.text.erase(0, 1);
      if (c.text.empty()) return fail("needs the text to type");
      commands.push_back(c);
      continue;
    }
    else if (name == "key") {
      c.kind = ScriptCommand::Kind::Key;
      if (!(in >> c.key)) return fail("needs a key name");
      std::transform(c.key.begin(), c.key.end(), c.key.begin(), ::tolower);
      if (std::find(kKeys.begin(), kKeys.end(), c.key) == kKeys.end())
        return fail("unknown key (1 2 3 h m space r s home pageup pagedown f1 q enter backspace)");
    } else {
      return fail("unknown command (rotate pan zoom click drag key type resize reload wait cpu)");
    }
    float* values[4] = {&c.a, &c.b, &c.c, &c.d};
    for (int i = 0; i < numbers; ++i)
      if (!(in >> *values[i]) || !std::isfinite(*values[i])) return fail("needs " + std::to_string(numbers) + " number(s)");
    if (c.kind == ScriptCommand::Kind::Resize && (c.a < 1 || c.b < 1 || c.a > 16384 || c.b > 16384))
      return fail("the size must be from 1 to 16384");
    if (c.kind == ScriptCommand::Kind::Wait && c.a < 0) return fail("cannot wait a negative time");
    if ((c.kind == ScriptCommand::Kind::Click || c.kind == ScriptCommand::Kind::Drag) &&
        (c.a < 0 || c.b < 0 || c.c < 0 || c.d < 0))
      return fail("the pixel cannot be negative");
    std::string extra;
    if (in >> extra) return fail("unexpected '" + extra + "'");
    commands.push_back(c);
  }
  return commands;
}

}  // namespace gpu
