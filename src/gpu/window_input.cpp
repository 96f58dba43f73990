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
    case GLFW_KEY_ESCAPE: case GLFW_KEY_Q: return "q";
    default: return "";
  }
}

}  // namespace

void installCallbacks(GLFWwindow* window, Input* input) {
  glfwSetWindowUserPointer(window, input);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    std::string name = keyName(key);
    if (!name.empty()) static_cast<Input*>(glfwGetWindowUserPointer(w))->keys.push_back(name);
  });
  // '?' is a character, not a key: where it sits depends on the keyboard layout.
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int c) {
    if (c == '?') static_cast<Input*>(glfwGetWindowUserPointer(w))->keys.push_back("f1");
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    Input* input = static_cast<Input*>(glfwGetWindowUserPointer(w));
    if (button == GLFW_MOUSE_BUTTON_LEFT && (action == GLFW_PRESS || action == GLFW_RELEASE)) {
      double x, y;
      glfwGetCursorPos(w, &x, &y);
      input->clicks.push_back({x, y, action == GLFW_PRESS});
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
