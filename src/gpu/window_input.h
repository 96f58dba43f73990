// The window's GLFW callbacks: they only collect input (keys by name, drags, the wheel), which
// the loop turns into camera moves and actions once per look, so that a burst of cursor events
// costs one redraw.
#pragma once
#include <string>
#include <vector>

struct GLFWwindow;

namespace gpu {

// What the GLFW callbacks collect between two looks of the loop.
struct Input {
  std::vector<std::string> keys;  // names as in script.h
  int dragButton = -1;
  double lastX = 0, lastY = 0;
  double rotateX = 0, rotateY = 0, panX = 0, panY = 0, wheel = 0;
  bool exposed = false;  // the window system asks for a redraw (expose, focus...)
  // The left button going down or up, where (in window coordinates; `pixels`: in the
  // picture's pixels, as a script's click gives them).
  struct Click {
    double x, y;
    bool pressed, pixels = false;
  };
  std::vector<Click> clicks;
};

// Installs the callbacks; `input` must outlive the window.
void installCallbacks(GLFWwindow* window, Input* input);

}  // namespace gpu
