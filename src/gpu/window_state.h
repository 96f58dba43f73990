// The preview window's one class, shared by the two files that define it: window.cpp (set-up,
// the frame loop, drawing, screenshots) and window_controls.cpp (keys, the pointer, navigation
// and the commands of a --script). Only they include it; window.h is the interface.
#pragma once

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "gpu/swapchain.h"
#include "gpu/window.h"
#include "gpu/window_input.h"
#include "image/png.h"
#include "scene/camera.h"
#include "scene/navigation.h"

namespace gpu {

using Clock = std::chrono::steady_clock;

struct Glfw {
  Glfw() {
    if (!glfwInit())
      throw Error("cannot open a window: GLFW found no display (use --offscreen, or run under "
                  "xvfb-run -a)");
  }
  ~Glfw() { glfwTerminate(); }
};

// Commands that change nothing on screen.
inline bool quietCommand(const ScriptCommand& c) {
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

}  // namespace gpu
