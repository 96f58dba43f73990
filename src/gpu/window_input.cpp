#include "gpu/window_input.h"

#include <GLFW/glfw3.h>

namespace gpu {

namespace {

std::string keyName(int key) {
  switch (key) {
    case GLFW_KEY_1: case GLFW_KEY_KP_1: return "1";
    case GLFW_KEY_2: case GLFW_KEY_KP_2: return "2";
    case GLFW_KEY_3: case GLFW_KEY_KP_3: return "3";
    case GLFW_KEY_H: return "h";
    case GLFW_KEY_M: return "m";
    case GLFW_KEY_SPACE: return "space";
    case GLFW_KEY_R: return "r";
    case GLFW_KEY_S: return "s";
    case GLFW_KEY_HOME: return "home";
    case GLFW_KEY_PAGE_UP: return "pageup";
    case GLFW_KEY_PAGE_DOWN: return "pagedown";
    case GLFW_KEY_F1: return "f1";
    case GLFW_KEY_Q: return "q";
    case GLFW_KEY_ESCAPE: return "escape";
    default: return "";
  }
}

// 21.4.1's action keys and the modifiers; false for any other key.
bool sensorKeyOf(int key, scene::KeyInput& k) {
  using M = scene::KeyInput::Modifier;
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return k.actionKey = scene::kF1 + (key - GLFW_KEY_F1), true;
  switch (key) {
    case GLFW_KEY_HOME: return k.actionKey = scene::kHome, true;
    case GLFW_KEY_END: return k.actionKey = scene::kEnd, true;
    case GLFW_KEY_PAGE_UP: return k.actionKey = scene::kPageUp, true;
    case GLFW_KEY_PAGE_DOWN: return k.actionKey = scene::kPageDown, true;
    case GLFW_KEY_UP: return k.actionKey = scene::kUp, true;
    case GLFW_KEY_DOWN: return k.actionKey = scene::kDown, true;
    case GLFW_KEY_LEFT: return k.actionKey = scene::kLeft, true;
    case GLFW_KEY_RIGHT: return k.actionKey = scene::kRight, true;
    case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT: return k.modifier = M::Shift, true;
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: return k.modifier = M::Control, true;
    case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT: return k.modifier = M::Alt, true;
    case GLFW_KEY_ENTER: case GLFW_KEY_KP_ENTER: return k.text = "\n", true;
    case GLFW_KEY_BACKSPACE: return k.text = "\b", true;
    default: return false;
  }
}

std::string utf8(unsigned int c) {
  std::string out;
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6)), out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12)), out += char(0x80 | ((c >> 6) & 0x3F)), out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18)), out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F)), out += char(0x80 | (c & 0x3F));
  }
  return out;
}

void downAndUp(std::vector<scene::KeyInput>& out, scene::KeyInput k) {
  k.pressed = true;
  out.push_back(k);
  k.pressed = false;
  out.push_back(k);
}

}  // namespace

std::vector<scene::KeyInput> sensorKeysOf(const std::string& name) {
  std::vector<scene::KeyInput> out;
  scene::KeyInput k;
  if (name == "home") k.actionKey = scene::kHome;
  else if (name == "pageup") k.actionKey = scene::kPageUp;
  else if (name == "pagedown") k.actionKey = scene::kPageDown;
  else if (name == "f1") k.actionKey = scene::kF1;
  else if (name == "enter") k.text = "\n";
  else if (name == "backspace") k.text = "\b";
  else if (name == "space") k.text = " ";
  else if (name.size() == 1) k.text = name;
  else return out;
  downAndUp(out, k);
  return out;
}

std::vector<scene::KeyInput> sensorKeysTyping(const std::string& text) {
  std::vector<scene::KeyInput> out;
  for (size_t i = 0; i < text.size();) {
    size_t n = 1;
    while (i + n < text.size() && (static_cast<unsigned char>(text[i + n]) & 0xC0) == 0x80) ++n;
    downAndUp(out, {.text = text.substr(i, n)});
    i += n;
  }
  return out;
}

void installCallbacks(GLFWwindow* window, Input* input) {
  glfwSetWindowUserPointer(window, input);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_REPEAT) return;
    Input* input = static_cast<Input*>(glfwGetWindowUserPointer(w));
    const bool pressed = action == GLFW_PRESS;
    if (pressed)
      if (std::string name = keyName(key); !name.empty()) input->keys.push_back(name);
    scene::KeyInput k{.pressed = pressed};
    if (sensorKeyOf(key, k)) {
      input->sensorKeys.push_back(k);
    } else if (pressed) {
      input->lastKey = key;  // a character key: the character callback brings its press
    } else if (auto it = input->typed.find(key); it != input->typed.end()) {
      k.text = it->second;
      input->typed.erase(it);
      input->sensorKeys.push_back(k);
    }
  });
  // '?' is a character, not a key: where it sits depends on the keyboard layout.
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int c) {
    Input* input = static_cast<Input*>(glfwGetWindowUserPointer(w));
    if (c == '?') input->keys.push_back("f1");
    const std::string text = utf8(c);
    input->sensorKeys.push_back({.pressed = true, .text = text});
    if (input->lastKey >= 0) input->typed[input->lastKey] = text, input->lastKey = -1;
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    Input* input = static_cast<Input*>(glfwGetWindowUserPointer(w));
    if (button == GLFW_MOUSE_BUTTON_LEFT && (action == GLFW_PRESS || action == GLFW_RELEASE)) {
      double x, y;
      glfwGetCursorPos(w, &x, &y);
      using Kind = Input::PointerEvent::Kind;
      input->pointer.push_back({action == GLFW_PRESS ? Kind::Press : Kind::Release, x, y});
    }
    if (action == GLFW_PRESS && input->dragButton < 0) {
      input->dragButton = button;
      glfwGetCursorPos(w, &input->lastX, &input->lastY);
    } else if (action == GLFW_RELEASE && button == input->dragButton) {
      input->dragButton = -1;
    }
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    Input* input = static_cast<Input*>(glfwGetWindowUserPointer(w));
    input->moveTo(x, y);
    if (input->dragButton < 0) return;
    double dx = x - input->lastX, dy = y - input->lastY;
    input->lastX = x, input->lastY = y;
    if (input->dragButton == GLFW_MOUSE_BUTTON_LEFT) input->rotateX += dx, input->rotateY += dy;
    else input->panX += dx, input->panY += dy;
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double y) {
    static_cast<Input*>(glfwGetWindowUserPointer(w))->wheel += y;
  });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) {
    static_cast<Input*>(glfwGetWindowUserPointer(w))->exposed = true;
  });
}

}  // namespace gpu
