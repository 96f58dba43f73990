// The preview window's controls: keys, the pointer (pointing sensors, Anchors, LOOKAT's
// clicks), the mouse's navigation by NavigationInfo type, and the commands of a --script.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "gpu/window_state.h"
#include "scene/raycast.h"

namespace gpu {
namespace {

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

}  // namespace

void Window::handleKey(const std::string& key) {
  needsDraw_ = true;
  if (key == "1") frame_.shading = Shading::Flat;
  else if (key == "2") frame_.shading = Shading::Gouraud;
  else if (key == "3") frame_.shading = Shading::Phong;
  else if (key == "h") frame_.headlight = !frame_.headlight, headlightSet_ = true;
  else if (key == "m") {
    samples_ = samples_ == VK_SAMPLE_COUNT_1_BIT ? maxSamples_ : VK_SAMPLE_COUNT_1_BIT;
    recreateTarget();
    if (!settings_.quiet) std::cout << "vkx3d: MSAA " << uint32_t(samples_) << "x" << std::endl;
  } else if (key == "space") {
    paused_ = !paused_;
  } else if (key == "r") {
    reload();
  } else if (key == "s") {
    std::string path;
    for (int n = 1; path.empty() || std::filesystem::exists(path); ++n)
      path = "vkx3d-screenshot-" + std::to_string(n) + ".png";
    saveScreenshot(path);
    needsDraw_ = false;
  } else if (key == "home") {
    frame_.camera = boundCamera_;
    userCamera_ = false;
  } else if (key == "pageup" || key == "pagedown") {
    if (viewpoints_.empty()) return;
    size_t n = viewpoints_.size();
    viewpoint_ = key == "pagedown" ? (viewpoint_ + 1) % n : (viewpoint_ + n - 1) % n;
    frame_.camera = viewpoints_[viewpoint_];
    userCamera_ = true;
    if (!settings_.quiet) std::cout << "vkx3d: viewpoint " << viewpoint_ + 1 << " of " << n << std::endl;
  } else if (key == "f1") {
    std::cout << windowKeyHelp() << std::flush;
    needsDraw_ = false;
  } else if (key == "q" || key == "escape") {
    quit_ = true;
  }
}

// Where a pointer event is in the picture's pixels; none outside it.
std::optional<glm::vec2> Window::pictureXY(const Input::PointerEvent& e) const {
  int windowWidth = 1, windowHeight = 1;
  glfwGetWindowSize(window_, &windowWidth, &windowHeight);
  const uint32_t width = swapchain_.extent.width, height = swapchain_.extent.height;
  double x = e.pixels ? e.x : e.x * width / std::max(windowWidth, 1);
  double y = e.pixels ? e.y : e.y * height / std::max(windowHeight, 1);
  if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  return glm::vec2(float(x), float(y));
}

// Hands the left button's presses and releases and the pointer's moves to the scene's pointing
// device sensors, in the picture's pixels and through the camera shown. True when the left
// drag in them is a sensor's.
bool Window::pointSensors(const std::vector<Input::PointerEvent>& events) {
  if (!settings_.pointer) return false;
  bool sensors = sensorDrag_;
  using Kind = Input::PointerEvent::Kind;
  const uint32_t width = swapchain_.extent.width, height = swapchain_.extent.height;
  std::optional<scene::Camera> viewer;
  if (userCamera_) viewer = frame_.camera;
  for (const Input::PointerEvent& e : events) {
    if (e.kind != Kind::Move) leftDown_ = e.kind == Kind::Press;
    const std::optional<glm::vec2> at = pictureXY(e);
    if (!at) continue;
    bool over = settings_.pointer(uint32_t(at->x), uint32_t(at->y), width, height, leftDown_, viewer);
    if (e.kind == Kind::Press) sensorDrag_ = over, sensors = sensors || over;
    if (e.kind == Kind::Release) sensorDrag_ = false;
  }
  return sensors;
}

// An Anchor clicked: its scene replaces this one (the camera its own), and its Viewpoint, if it
// names one, is bound.
void Window::followLink() {
  if (!settings_.followLink) return;
  std::string viewpoint;
  if (const scene::DrawList* next = settings_.followLink(&viewpoint)) {
    userCamera_ = false;
    viewpoint_ = 0;
    setScene(*next, false);
  }
  if (viewpoint.empty()) return;
  // The DrawList the window shows lists its Viewpoints' names with them.
  for (size_t i = 0; i < viewpointNames_.size() && i < viewpoints_.size(); ++i)
    if (viewpointNames_[i] == viewpoint) {
      viewpoint_ = i;
      frame_.camera = viewpoints_[i];
      userCamera_ = true;
      needsDraw_ = true;
      return;
    }
  std::cerr << "vkx3d: warning: Anchor: no Viewpoint named '" << viewpoint << "'" << std::endl;
}

// Turns what the callbacks collected into camera moves and key actions; true when any.
bool Window::applyInput() {
  Input& in = input_;
  // A move alone changes nothing to draw: what the sensors make of it comes with the animation.
  const bool buttons = std::any_of(in.pointer.begin(), in.pointer.end(),
                                   [](const Input::PointerEvent& e) { return e.kind != Input::PointerEvent::Kind::Move; });
  // Keys for the scene's sensors first: a scene that listens has the character keys.
  bool sceneHasKeys = false;
  if (settings_.keyboard)
    for (const scene::KeyInput& k : in.sensorKeys) sceneHasKeys = settings_.keyboard(k) || sceneHasKeys;
  if (sceneHasKeys)
    std::erase_if(in.keys, [](const std::string& key) { return key.size() == 1 || key == "space"; });
  bool any = !in.keys.empty() || sceneHasKeys || in.rotateX || in.rotateY || in.panX || in.panY || in.wheel || in.exposed || buttons;
  if (pointSensors(in.pointer)) in.rotateX = in.rotateY = 0;  // the drag is the sensor's
  else if (navigation_ == scene::NavigationType::LookAt) lookAtClicked(in.pointer);
  if (buttons) followLink();
  navigate(in);
  std::vector<std::string> keys = std::move(in.keys);
  in = {.lastKey = in.lastKey, .typed = std::move(in.typed), .dragButton = in.dragButton, .lastX = in.lastX,
        .lastY = in.lastY};
  if (any) needsDraw_ = true;
  for (const std::string& key : keys) handleKey(key);
  return any;
}

// LOOKAT: a click (the left button down and up at one place) on a shape frames it.
void Window::lookAtClicked(const std::vector<Input::PointerEvent>& events) {
  using Kind = Input::PointerEvent::Kind;
  for (size_t i = 1; i < events.size(); ++i) {
    const Input::PointerEvent &down = events[i - 1], &up = events[i];
    if (down.kind != Kind::Press || up.kind != Kind::Release || down.x != up.x || down.y != up.y || !shown_) continue;
    const std::optional<glm::vec2> at = pictureXY(up);
    if (!at) continue;
    const uint32_t width = swapchain_.extent.width, height = swapchain_.extent.height;
    std::optional<scene::Hit> hit = scene::castRay(*shown_, frame_.camera, width, height, uint32_t(at->x), uint32_t(at->y));
    // Only a shape of the layer the camera belongs to (the active layer of a LayerSet).
    if (!hit || (!shown_->layers.empty() && shown_->draws[hit->draw].layer != shown_->activeLayer)) continue;
    const scene::Bounds box = scene::drawBounds(*shown_, hit->draw);
    scene::lookAt(frame_.camera, box, scene::verticalFieldOfView(frame_.camera.fieldOfView, width, height));
    examine_.center = box.center();
    userCamera_ = true;
  }
}

// The mouse's drags and wheel as the NavigationInfo type says: EXAMINE and LOOKAT turn about
// the centre, WALK and FLY turn where the camera stands and move it, NONE does nothing.
void Window::navigate(Input& in) {
  using N = scene::NavigationType;
  if (navigation_ == N::None) return;
  float height = float(swapchain_.extent.height);
  float k = scene::examineRadiansPerPixel(height);
  if (navigation_ == N::Walk || navigation_ == N::Fly) {
    // Left drag: right and left turn, up and down go forward and back; right drag: look
    // around; the wheel: a step forward or back per click.
    const bool fly = navigation_ == N::Fly;
    const float metres = scene::walkMetresPerPixel(navigationSpeed_);
    if (in.rotateX || in.rotateY) scene::walk(frame_.camera, fly, float(in.rotateX) * k, 0, float(-in.rotateY) * metres);
    if (in.panX || in.panY) scene::walk(frame_.camera, fly, float(in.panX) * k, float(-in.panY) * k, 0);
    if (in.wheel) scene::walk(frame_.camera, fly, 0, 0, float(in.wheel) * 10 * metres);
    if (in.rotateX || in.rotateY || in.panX || in.panY || in.wheel) userCamera_ = true;
    return;
  }
  if (in.rotateX || in.rotateY) {
    // The scene follows the drag, so the camera swings the other way horizontally.
    scene::examineRotate(frame_.camera, examine_, float(-in.rotateX) * k, float(in.rotateY) * k);
    userCamera_ = true;
  }
  if (in.panX || in.panY) {
    float vfov = scene::verticalFieldOfView(frame_.camera.fieldOfView, swapchain_.extent.width,
                                            swapchain_.extent.height);
    scene::examinePan(frame_.camera, examine_, float(in.panX), float(in.panY), vfov, height);
    userCamera_ = true;
  }
  if (in.wheel) {
    scene::examineZoom(frame_.camera, examine_, float(in.wheel));
    userCamera_ = true;
  }
}

void Window::runCommand(const ScriptCommand& c) {
  constexpr float kDegrees = 3.14159265f / 180;
  if (!quietCommand(c)) needsDraw_ = true;
  switch (c.kind) {
    case ScriptCommand::Kind::Rotate:
      scene::examineRotate(frame_.camera, examine_, c.a * kDegrees, c.b * kDegrees);
      userCamera_ = true;
      break;
    case ScriptCommand::Kind::Pan: input_.panX += c.a, input_.panY += c.b; break;
    case ScriptCommand::Kind::Zoom: input_.wheel += c.a; break;
    case ScriptCommand::Kind::Click:
      input_.pointer.push_back({Input::PointerEvent::Kind::Press, c.a, c.b, true});
      input_.pointer.push_back({Input::PointerEvent::Kind::Release, c.a, c.b, true});
      break;
    case ScriptCommand::Kind::Drag: {
      // Pressed at the start, moved there in steps a user's hand would make, released at the end.
      using Kind = Input::PointerEvent::Kind;
      input_.pointer.push_back({Kind::Press, c.a, c.b, true});
      constexpr int kSteps = 8;
      for (int i = 1; i <= kSteps; ++i) {
        const float t = float(i) / kSteps;
        input_.pointer.push_back({Kind::Move, c.a + t * (c.c - c.a), c.b + t * (c.d - c.b), true});
      }
      input_.pointer.push_back({Kind::Release, c.c, c.d, true});
      input_.rotateX += c.c - c.a, input_.rotateY += c.d - c.b;  // unless a sensor has it
      break;
    }
    case ScriptCommand::Kind::Key:
      input_.keys.push_back(c.key);
      for (const scene::KeyInput& k : sensorKeysOf(c.key)) input_.sensorKeys.push_back(k);
      break;
    case ScriptCommand::Kind::Type:
      for (const scene::KeyInput& k : sensorKeysTyping(c.text)) input_.sensorKeys.push_back(k);
      break;
    case ScriptCommand::Kind::Resize: glfwSetWindowSize(window_, int(c.a), int(c.b)); break;
    case ScriptCommand::Kind::Reload: reload(); break;
    case ScriptCommand::Kind::Wait:
      scriptResume_ = Clock::now() + std::chrono::microseconds(int64_t(c.a * 1e6));
      break;
    case ScriptCommand::Kind::Cpu: std::printf("vkx3d: cpu %.3f s\n", cpuSeconds()), std::fflush(stdout); break;
  }
}

}  // namespace gpu
