#include "gpu/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "gpu/swapchain.h"
#include "gpu/window_input.h"
#include "image/png.h"
#include "scene/camera.h"
#include "scene/navigation.h"
#include "scene/raycast.h"

namespace gpu {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kWatchInterval = 0.25;  // seconds between looks at the file while idle

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

const char* shadingName(Shading s) {
  return s == Shading::Flat ? "flat" : s == Shading::Gouraud ? "Gouraud" : "Phong";
}

struct Glfw {
  Glfw() {
    if (!glfwInit())
      throw Error("cannot open a window: GLFW found no display (use --offscreen, or run under "
                  "xvfb-run -a)");
  }
  ~Glfw() { glfwTerminate(); }
};

// Commands that change nothing on screen.
bool quietCommand(const ScriptCommand& c) {
  return c.kind == ScriptCommand::Kind::Wait || c.kind == ScriptCommand::Kind::Cpu;
}

// Owns every object of the window, so that an exception anywhere, the constructor included,
// releases them all: release() frees the Vulkan objects, then the device, then the window;
// GLFW itself goes last, as the first member.
// One frame in flight: the device is idle at the top of the loop, so an animated frame or a
// reload can update the GpuScene in place, and one acquire semaphore and one fence suffice.
class Window {
 public:
  Window(const scene::DrawList& drawList, const WindowSettings& settings,
         std::atomic<uint32_t>* messages);
  ~Window() { release(); }
  void run();
  void followViewer();

 private:
  void init(const scene::DrawList& drawList, std::atomic<uint32_t>* messages);
  void release();
  void recreateSwapchain();
  void recreateTarget();
  void setScene(const scene::DrawList& drawList, bool keepCamera);
  void drawFrame(bool capture = false);
  void drawFrame(const Buffer* capture);
  void ensureTargetCurrent();
  void saveScreenshot(const std::string& path);
  void writeScreenshot(const std::string& path, const image::Image& picture, const char* source);
  void handleKey(const std::string& key);
  bool pointSensors(const std::vector<Input::PointerEvent>& events);
  void followLink();
  void lookAtClicked(const std::vector<Input::PointerEvent>& events);
  std::optional<glm::vec2> pictureXY(const Input::PointerEvent& e) const;
  void navigate(Input& in);
  void reload();
  bool applyInput();
  void runCommand(const ScriptCommand& c);
  void updateTitle();

  const WindowSettings& settings_;
  Glfw glfw_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<Device> device_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  std::unique_ptr<Pipelines> pipelines_;
  GpuScene scene_;
  Swapchain swapchain_;
  RenderTarget target_;
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  VkFence frameDone_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  Input input_;

  VkSampleCountFlagBits maxSamples_ = VK_SAMPLE_COUNT_1_BIT, samples_ = VK_SAMPLE_COUNT_1_BIT;
  FrameParams frame_;
  scene::Camera boundCamera_;                 // the scene's own camera (Home)
  std::vector<scene::Camera> viewpoints_;
  std::vector<std::string> viewpointNames_;  // their DEF names
  const scene::DrawList* shown_ = nullptr;   // the list drawn now (the World owns it), for LOOKAT's picks
  size_t viewpoint_ = 0;
  scene::ExamineTarget examine_;
  scene::NavigationType navigation_ = scene::NavigationType::Examine;
  float navigationSpeed_ = 1.0f;
  bool userCamera_ = false;   // navigated: the scene's (animated) camera no longer applies
  // The DrawList holds for one viewer (LOD, Billboard), or senses where it is (ProximitySensor).
  bool viewDependent_ = false;
  bool sensorDrag_ = false;  // the left button went down over a pointing sensor's geometry
  bool leftDown_ = false;    // the left button is down
  std::optional<scene::Camera> flattenedFor_;  // that viewer; nullopt: the bound camera
  bool headlightSet_ = false; // H was pressed: the scene's headlight no longer applies
  bool needsDraw_ = true, targetCurrent_ = false, paused_ = false, quit_ = false;
  double animationTime_ = 0, frameMs_ = 0;
  uint32_t frames_ = 0;
  size_t scriptNext_ = 0;
  Clock::time_point scriptResume_{};
  std::vector<uint32_t> rebuiltMeshes_;
  std::optional<image::Image> presented_;  // the last frame of a scripted run, as presented
};

Window::Window(const scene::DrawList& drawList, const WindowSettings& settings,
               std::atomic<uint32_t>* messages)
    : settings_(settings) {
  try {
    init(drawList, messages);
  } catch (...) {
    release();  // the destructor does not run when a constructor throws
    throw;
  }
}

void Window::init(const scene::DrawList& drawList, std::atomic<uint32_t>* messages) {
  const WindowSettings& settings = settings_;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(settings.width), int(settings.height), settings.title.c_str(),
                             nullptr, nullptr);
  if (!window_) throw Error("cannot create a GLFW window");
  installCallbacks(window_, &input_);

  uint32_t extensionCount = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
  if (!extensions) throw Error("this Vulkan loader cannot present to a window");
  device_ = std::make_unique<Device>(DeviceOptions{
      .nameFilter = settings.deviceName,
      .validation = settings.validation,
      .onMessage = printToStderr,
      .alsoCount = messages,
      .instanceExtensions = {extensions, extensions + extensionCount},
      .swapchain = true,
      .canPresent = [](VkInstance instance, VkPhysicalDevice physical, uint32_t family) {
        return glfwGetPhysicalDevicePresentationSupport(instance, physical, family) == GLFW_TRUE;
      }});
  const Device& device = *device_;
  VK_CHECK(glfwCreateWindowSurface(device.instance, window_, nullptr, &surface_));
  VkBool32 canPresent = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical, device.queueFamily, surface_, &canPresent));
  if (!canPresent)
    throw Error(device.name() + ": its graphics queue cannot present to this window (a separate "
                                "present queue is not supported)");

  maxSamples_ = device.supportedSamples(settings.msaa == 1 ? 4 : settings.msaa);
  samples_ = device.supportedSamples(settings.msaa);
  if (std::string note = samplesNote(device, settings.msaa); !note.empty() && !settings.quiet)
    std::cerr << "vkx3d: warning: " << note << "\n";
  pipelines_ = std::make_unique<Pipelines>(device);
  frame_ = {.camera = drawList.camera,
            .headlight = drawList.headlight,
            .shading = settings.shading,
            .toneMapping = settings.toneMapping,
            .exposure = settings.exposure,
            .oit = settings.oit};
  setScene(drawList, false);
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  swapchain_ = createSwapchain(device, surface_, uint32_t(w), uint32_t(h), VK_NULL_HANDLE);
  target_ = createRenderTarget(device, swapchain_.extent, samples_, false, frame_.oit);

  VkSemaphoreCreateInfo semInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VK_CHECK(vkCreateSemaphore(device.device, &semInfo, nullptr, &acquired_));
  VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device.device, &fenceInfo, nullptr, &frameDone_));
  VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                    .commandPool = device.commandPool,
                                    .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                    .commandBufferCount = 1};
  VK_CHECK(vkAllocateCommandBuffers(device.device, &alloc, &cmd_));
}

void Window::release() {
  if (device_) {
    const Device& device = *device_;
    vkDeviceWaitIdle(device.device);
    if (cmd_) vkFreeCommandBuffers(device.device, device.commandPool, 1, &cmd_);
    if (frameDone_) vkDestroyFence(device.device, frameDone_, nullptr);
    if (acquired_) vkDestroySemaphore(device.device, acquired_, nullptr);
    destroyRenderTarget(device, target_);
    destroySwapchain(device, swapchain_);
    destroyGpuScene(device, scene_);
    pipelines_.reset();
    if (surface_) vkDestroySurfaceKHR(device.instance, surface_, nullptr);
    cmd_ = VK_NULL_HANDLE, frameDone_ = VK_NULL_HANDLE, acquired_ = VK_NULL_HANDLE;
    surface_ = VK_NULL_HANDLE;
    device_.reset();
  }
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
}

// LOD levels and Billboard rotations follow the camera: a view-dependent list is made again
// whenever the navigated camera moved from the one it was made for (a still scene never is).
// The World's environmental sensors see the camera handed over here too.
void Window::followViewer() {
  if (!viewDependent_ || !settings_.reflattenFor) return;
  std::optional<scene::Camera> viewer;
  if (userCamera_) viewer = frame_.camera;
  bool same = viewer.has_value() == flattenedFor_.has_value() &&
              (!viewer || viewer->worldFromView == flattenedFor_->worldFromView);
  if (same) return;
  flattenedFor_ = viewer;
  if (const scene::DrawList* next = settings_.reflattenFor(viewer, &rebuiltMeshes_)) {
    updateGpuScene(*device_, *pipelines_, scene_, *next, rebuiltMeshes_);
    viewDependent_ = next->viewDependent || next->sensesViewer;
    needsDraw_ = true;
    targetCurrent_ = false;
  }
}

void Window::setScene(const scene::DrawList& drawList, bool keepCamera) {
  const Device& device = *device_;
  vkDeviceWaitIdle(device.device);
  destroyGpuScene(device, scene_);
  scene_ = createGpuScene(device, *pipelines_, drawList, settings_.sceneOptions);
  boundCamera_ = drawList.camera;
  viewDependent_ = drawList.viewDependent || drawList.sensesViewer;
  flattenedFor_.reset();
  viewpoints_ = drawList.viewpoints;
  viewpointNames_ = drawList.viewpointNames;
  shown_ = &drawList;
  viewpoint_ = std::min(viewpoint_, viewpoints_.empty() ? 0 : viewpoints_.size() - 1);
  examine_ = scene::examineTarget(drawList);
  navigation_ = drawList.navigation;
  navigationSpeed_ = drawList.navigationSpeed;
  if (!keepCamera || !userCamera_) frame_.camera = drawList.camera;
  if (!headlightSet_) frame_.headlight = drawList.headlight;
  needsDraw_ = true;
  targetCurrent_ = false;
}

void Window::recreateSwapchain() {
  const Device& device = *device_;
  vkDeviceWaitIdle(device.device);
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  Swapchain fresh = createSwapchain(device, surface_, uint32_t(w), uint32_t(h), swapchain_.swapchain);
  destroySwapchain(device, swapchain_);
  swapchain_ = fresh;
  recreateTarget();
}

void Window::recreateTarget() {
  const Device& device = *device_;
  vkDeviceWaitIdle(device.device);
  destroyRenderTarget(device, target_);
  target_ = createRenderTarget(device, swapchain_.extent, samples_, false, frame_.oit);
  needsDraw_ = true;
  targetCurrent_ = false;
}

void Window::drawFrame(bool capture) {
  const Device& device = *device_;
  Buffer captureBuffer;
  if (capture && swapchain_.readable && (swapchain_.format == VK_FORMAT_B8G8R8A8_UNORM ||
                                         swapchain_.format == VK_FORMAT_R8G8B8A8_UNORM))
    captureBuffer = createHostBuffer(device, VkDeviceSize(swapchain_.extent.width) * swapchain_.extent.height * 4,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, /*cached=*/true);
  try {
    drawFrame(captureBuffer.buffer ? &captureBuffer : nullptr);
  } catch (...) {
    destroyBuffer(device, captureBuffer);
    throw;
  }
  destroyBuffer(device, captureBuffer);
}

void Window::drawFrame(const Buffer* capture) {
  const Device& device = *device_;
  auto start = Clock::now();
  uint32_t imageIndex;
  VkResult acquire = vkAcquireNextImageKHR(device.device, swapchain_.swapchain, UINT64_MAX,
                                           acquired_, VK_NULL_HANDLE, &imageIndex);
  if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
    recreateSwapchain();  // needsDraw_ stays set: the next look draws
    return;
  }
  if (acquire != VK_SUBOPTIMAL_KHR) VK_CHECK(acquire);  // suboptimal: draw, then recreate

  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                 .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  record(cmd_, target_, *pipelines_, scene_, frame_);
  recordBlit(cmd_, target_, swapchain_.images[imageIndex], capture);
  VK_CHECK(vkEndCommandBuffer(cmd_));

  VkSemaphore presentReady = swapchain_.presentReady[imageIndex];
  VkSemaphoreSubmitInfo waitInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                 .semaphore = acquired_,
                                 .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
  VkSemaphoreSubmitInfo signalInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                                   .semaphore = presentReady,
                                   .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
  VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                    .commandBuffer = cmd_};
  VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                       .waitSemaphoreInfoCount = 1,
                       .pWaitSemaphoreInfos = &waitInfo,
                       .commandBufferInfoCount = 1,
                       .pCommandBufferInfos = &cmdInfo,
                       .signalSemaphoreInfoCount = 1,
                       .pSignalSemaphoreInfos = &signalInfo};
  VK_CHECK(vkQueueSubmit2(device.queue, 1, &submit, frameDone_));
  VkPresentInfoKHR present{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                           .waitSemaphoreCount = 1,
                           .pWaitSemaphores = &presentReady,
                           .swapchainCount = 1,
                           .pSwapchains = &swapchain_.swapchain,
                           .pImageIndices = &imageIndex};
  VkResult presented = vkQueuePresentKHR(device.queue, &present);
  VK_CHECK(vkWaitForFences(device.device, 1, &frameDone_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device.device, 1, &frameDone_));
  frameMs_ = seconds(Clock::now() - start) * 1e3;
  if (capture) presented_ = imageFromCapture(*capture, swapchain_.extent, swapchain_.format);
  needsDraw_ = false;
  targetCurrent_ = true;
  ++frames_;
  updateTitle();
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR ||
      acquire == VK_SUBOPTIMAL_KHR)
    recreateSwapchain();
  else
    VK_CHECK(presented);
}

void Window::updateTitle() {
  char text[64];
  std::snprintf(text, sizeof text, " - %s - %.1f ms%s", shadingName(frame_.shading), frameMs_,
                paused_ ? " - paused" : "");
  glfwSetWindowTitle(window_, (settings_.title + text).c_str());
}

// The target holds the last presented picture unless it was made again since (resize, MSAA,
// reload): then it is drawn once more, without presenting.
void Window::ensureTargetCurrent() {
  if (targetCurrent_) return;
  device_->submitAndWait([&](VkCommandBuffer cmd) { record(cmd, target_, *pipelines_, scene_, frame_); });
  targetCurrent_ = true;
}

void Window::saveScreenshot(const std::string& path) {
  ensureTargetCurrent();
  writeScreenshot(path, readTarget(*device_, target_), "the render target");
}

void Window::writeScreenshot(const std::string& path, const image::Image& picture,
                             const char* source) {
  if (!image::writePng(path, picture))
    std::cerr << "vkx3d: error: cannot write the screenshot " << path << "\n";
  else if (!settings_.quiet)
    std::cout << "vkx3d: screenshot saved to " << path << " (" << source << ")" << std::endl;
}

void Window::reload() {
  if (!settings_.reload) return;
  if (const scene::DrawList* next = settings_.reload()) {
    setScene(*next, true);
    if (!settings_.quiet) std::cout << "vkx3d: reloaded the scene" << std::endl;
  }
  // On failure the reload callback printed why; the last good scene stays on screen.
}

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

void Window::run() {
  auto lastTick = Clock::now();
  while (!glfwWindowShouldClose(window_) && !quit_) {
    auto now = Clock::now();
    bool scriptWaiting = now < scriptResume_;
    bool commandDue = !scriptWaiting && scriptNext_ < settings_.script.size();
    bool framesLeft = settings_.maxFrames && frames_ < settings_.maxFrames;
    bool animating = settings_.animate && !paused_ && (!settings_.animated || settings_.animated());
    // A scripted run draws a frame after each command and until it has drawn --frames, except
    // while a `wait` lets it behave as a user's window would: then, as for any still scene, it
    // sleeps until something happens. `wait` and `cpu` draw nothing themselves, so that `cpu`
    // measures the idle time alone.
    bool forcesFrame = !scriptWaiting && (framesLeft || (commandDue && !quietCommand(settings_.script[scriptNext_])));
    if (commandDue || forcesFrame || needsDraw_) {
      glfwPollEvents();
    } else {
      double timeout = animating ? 1.0 / 60 : 1e9;
      if (settings_.fileChanged) timeout = std::min(timeout, kWatchInterval);
      if (scriptWaiting) timeout = std::min(timeout, seconds(scriptResume_ - now));
      if (timeout >= 1e9) glfwWaitEvents();
      else glfwWaitEventsTimeout(std::max(timeout, 1e-3));
    }
    now = Clock::now();
    if (!paused_) animationTime_ += seconds(now - lastTick);
    lastTick = now;

    if (commandDue) runCommand(settings_.script[scriptNext_++]);
    if (settings_.fileChanged && settings_.fileChanged()) reload();
    applyInput();
    if (quit_) break;
    if (animating) {
      if (const scene::DrawList* next = settings_.animate(animationTime_, &rebuiltMeshes_)) {
        updateGpuScene(*device_, *pipelines_, scene_, *next, rebuiltMeshes_);
        if (!userCamera_) frame_.camera = next->camera;
        if (!headlightSet_) frame_.headlight = next->headlight;
        boundCamera_ = next->camera;
        viewDependent_ = next->viewDependent || next->sensesViewer;
        needsDraw_ = true;
        targetCurrent_ = false;
      }
    }
    followViewer();
    int w, h;
    glfwGetFramebufferSize(window_, &w, &h);
    if (w == 0 || h == 0) {  // minimized: nothing to show until an event (a restore) comes
      glfwWaitEvents();
      continue;
    }
    if (uint32_t(w) != swapchain_.extent.width || uint32_t(h) != swapchain_.extent.height)
      recreateSwapchain();
    if (forcesFrame) needsDraw_ = true;
    // The last frame of a scripted run is read back from the swapchain for --screenshot.
    bool last = settings_.maxFrames && frames_ + 1 >= settings_.maxFrames &&
                scriptNext_ >= settings_.script.size() && Clock::now() >= scriptResume_;
    presented_.reset();  // what --screenshot writes must be the picture on screen now
    if (needsDraw_) drawFrame(last && !settings_.screenshot.empty());
    if (settings_.maxFrames && frames_ >= settings_.maxFrames &&
        scriptNext_ >= settings_.script.size() && Clock::now() >= scriptResume_)
      break;
  }
  if (settings_.screenshot.empty()) return;
  if (presented_) writeScreenshot(settings_.screenshot, *presented_, "the presented image");
  else saveScreenshot(settings_.screenshot);  // the target: the same picture, before the blit
}

}  // namespace

const char* windowKeyHelp() {
  return R"(vkx3d window:
  left drag          rotate about the centre of the scene (on a sensor's geometry: the sensor's)
  wheel              zoom
  right/middle drag  pan
  Home               back to the bound Viewpoint
  PageUp/PageDown    previous/next Viewpoint
  1 2 3              flat, Gouraud, Phong shading
  H                  headlight on/off
  M                  MSAA on/off
  Space              pause/resume the animation
  R                  reload the scene (also automatic when the file changes)
  S                  save a screenshot (vkx3d-screenshot-N.png in the current folder)
  F1 or ?            this list
  Esc or Q           quit
)";
}

int runWindow(const scene::DrawList& drawList, const WindowSettings& settings) {
  // Counted outside the Device, so that what its destruction reports (leaks) counts too.
  std::atomic<uint32_t> messages{0};
  {
    Window window(drawList, settings, &messages);
    window.run();
  }
  if (settings.validation && messages.load() > 0) {
    std::cerr << "vkx3d: error: " << messages.load() << " Vulkan validation message(s)\n";
    return 3;
  }
  return 0;
}

}  // namespace gpu
