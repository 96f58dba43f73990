// The preview window: set-up, the frame loop, drawing, reloads and screenshots. Its controls
// (keys, pointer, navigation, --script commands) are in window_controls.cpp.
#include "gpu/window.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "gpu/window_state.h"

namespace gpu {
namespace {

constexpr double kWatchInterval = 0.25;  // seconds between looks at the file while idle

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

const char* shadingName(Shading s) {
  return s == Shading::Flat ? "flat" : s == Shading::Gouraud ? "Gouraud" : "Phong";
}

}  // namespace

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
