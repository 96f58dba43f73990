// The Vulkan instance, the chosen physical device, the logical device and its one queue.
#pragma once
#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "gpu/check.h"

namespace gpu {

struct DeviceOptions {
  std::string nameFilter;        // substring of the device name; empty: prefer a real GPU
  bool validation = false;       // enable VK_LAYER_KHRONOS_validation and count its messages
  // Each validation message (and with `verbose` each performance or loader note) as one line,
  // "vulkan error: ...", "vulkan note, warning: ...". gpu/ prints nothing itself: the command
  // line passes a printer (printToStderr), the library none (it counts only). May be called
  // from the driver's threads.
  std::function<void(const std::string&)> onMessage;
  // Also counts messages here: it outlives the Device, so what vkDestroyDevice reports (leaked
  // objects) is counted too.
  std::atomic<uint32_t>* alsoCount = nullptr;
  bool verbose = false;          // also print performance and loader (general) messages
  std::vector<const char*> instanceExtensions;  // e.g. what GLFW needs for a window
  bool swapchain = false;        // enable VK_KHR_swapchain on the device
  // A window's test of whether a queue family can present (glfwGetPhysicalDevicePresentationSupport).
  // When set, the queue is the first family that has graphics and can present; a device with
  // none is skipped, and when no device has one the error says so. Presenting from a family
  // other than the graphics one (two queues, image ownership transfers) is not supported.
  std::function<bool(VkInstance, VkPhysicalDevice, uint32_t family)> canPresent;
};

class Device {
 public:
  explicit Device(const DeviceOptions& options);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  uint32_t timestampBits = 0;  // the queue's timestampValidBits: 0, no GPU pass times
  VkCommandPool commandPool = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  // samplerAnisotropy, enabled where the device has it (TextureProperties anisotropicDegree).
  bool anisotropy = false;

  std::string name() const { return properties.deviceName; }
  // Validation warnings and errors seen so far (0 when validation is off).
  uint32_t validationMessages() const { return validationMessages_.load(); }
  // The largest of 1 and 4 that colour and depth attachments both support, at most `wanted`.
  VkSampleCountFlagBits supportedSamples(uint32_t wanted) const;

  // Records with `record` into a one-time command buffer, submits it and waits.
  template <class F>
  void submitAndWait(F&& record) const;

 private:
  void init(const DeviceOptions& options);
  void release();
  VkCommandBuffer beginOneTime() const;
  void endOneTimeAndWait(VkCommandBuffer cmd) const;
  static VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(
      VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
      const VkDebugUtilsMessengerCallbackDataEXT*, void*);

  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::atomic<uint32_t> validationMessages_{0};
  std::function<void(const std::string&)> onMessage_;
  std::atomic<uint32_t>* alsoCount_ = nullptr;
  bool verbose_ = false;
};

template <class F>
void Device::submitAndWait(F&& record) const {
  VkCommandBuffer cmd = beginOneTime();
  try {
    record(cmd);
  } catch (...) {  // a throw while recording must not leave the command buffer behind
    vkFreeCommandBuffers(device, commandPool, 1, &cmd);
    throw;
  }
  endOneTimeAndWait(cmd);
}

// What supportedSamples(wanted) changed, for the caller to report ("" when it is `wanted`):
// "NAME offers no 8x MSAA; using 4x".
std::string samplesNote(const Device& device, uint32_t wanted);

// A DeviceOptions::onMessage that writes each message to stderr.
void printToStderr(const std::string& message);

}  // namespace gpu
