#include "gpu/device.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace gpu {

const char* resultString(VkResult result) {
  switch (result) {
#define CASE(r) case r: return #r;
    CASE(VK_SUCCESS) CASE(VK_NOT_READY) CASE(VK_TIMEOUT) CASE(VK_INCOMPLETE)
    CASE(VK_SUBOPTIMAL_KHR) CASE(VK_ERROR_OUT_OF_HOST_MEMORY) CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    CASE(VK_ERROR_INITIALIZATION_FAILED) CASE(VK_ERROR_DEVICE_LOST) CASE(VK_ERROR_MEMORY_MAP_FAILED)
    CASE(VK_ERROR_LAYER_NOT_PRESENT) CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    CASE(VK_ERROR_FEATURE_NOT_PRESENT) CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    CASE(VK_ERROR_TOO_MANY_OBJECTS) CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    CASE(VK_ERROR_SURFACE_LOST_KHR) CASE(VK_ERROR_OUT_OF_DATE_KHR)
    CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR) CASE(VK_ERROR_UNKNOWN)
#undef CASE
    default: return "VK_ERROR_(unlisted)";
  }
}

void throwVkError(VkResult result, const char* call, const char* file, int line) {
  const char* base = std::strrchr(file, '/');
  throw Error(std::string(base ? base + 1 : file) + ":" + std::to_string(line) + ": " + call +
              " failed: " + resultString(result));
}

namespace {

bool hasLayer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
  return devices;
}

// Real GPUs first; the CPU rasterizer (lavapipe) last.
int preference(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The first family with graphics (and, for a window, presentation); -1 when none has both.
int graphicsQueueFamily(VkInstance instance, VkPhysicalDevice device, const DeviceOptions& options) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) &&
        (!options.canPresent || options.canPresent(instance, device, i)))
      return static_cast<int>(i);
  return -1;
}

VkInstance createInstance(const DeviceOptions& options, const VkDebugUtilsMessengerCreateInfoEXT* debug) {
  VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                        .pApplicationName = "vkx3d",
                        .apiVersion = VK_API_VERSION_1_3};
  std::vector<const char*> extensions = options.instanceExtensions;
  std::vector<const char*> layers;
  if (options.validation) {
    if (!hasLayer("VK_LAYER_KHRONOS_validation"))
      throw Error("validation requested but VK_LAYER_KHRONOS_validation is not installed "
                  "(Debian: vulkan-validationlayers)");
    layers.push_back("VK_LAYER_KHRONOS_validation");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  // Synchronization validation too: missing barriers are the bugs that pass on one driver.
  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                   .pNext = debug,
                                   .enabledValidationFeatureCount = 1,
                                   .pEnabledValidationFeatures = enables};
  VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                            .pNext = options.validation ? &features : nullptr,
                            .pApplicationInfo = &app,
                            .enabledLayerCount = static_cast<uint32_t>(layers.size()),
                            .ppEnabledLayerNames = layers.data(),
                            .enabledExtensionCount = static_cast<uint32_t>(extensions.size()),
                            .ppEnabledExtensionNames = extensions.data()};
  VkInstance instance = VK_NULL_HANDLE;
  VkResult result = vkCreateInstance(&info, nullptr, &instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw Error("no Vulkan 1.3 driver found; for software rendering install lavapipe: "
                "apt-get install mesa-vulkan-drivers");
  VK_CHECK(result);
  return instance;
}

}  // namespace

Device::Device(const DeviceOptions& options)
    : onMessage_(options.onMessage), alsoCount_(options.alsoCount),
      verbose_(options.verbose) {
  try {
    init(options);
  } catch (...) {
    release();  // the destructor does not run when a constructor throws
    throw;
  }
}

void Device::init(const DeviceOptions& options) {
  VkDebugUtilsMessengerCreateInfoEXT debugInfo{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
      .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
      .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
      .pfnUserCallback = &Device::onValidationMessage,
      .pUserData = this};
  instance = createInstance(options, &debugInfo);
  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    VK_CHECK(create(instance, &debugInfo, nullptr, &messenger_));
  }

  // Choose: devices with Vulkan 1.3 and a graphics queue, matching the filter, GPUs first.
  std::vector<std::pair<VkPhysicalDevice, VkPhysicalDeviceProperties>> candidates;
  std::string available, cannotPresent;
  for (VkPhysicalDevice d : physicalDevices(instance)) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    available += std::string(available.empty() ? "" : ", ") + "'" + p.deviceName + "'";
    if (p.apiVersion < VK_API_VERSION_1_3 || graphicsQueueFamily(instance, d, options) < 0) {
      if (options.canPresent && p.apiVersion >= VK_API_VERSION_1_3)
        cannotPresent += std::string(cannotPresent.empty() ? "" : ", ") + "'" + p.deviceName + "'";
      continue;
    }
    if (!options.nameFilter.empty() &&
        lower(p.deviceName).find(lower(options.nameFilter)) == std::string::npos)
      continue;
    candidates.push_back({d, p});
  }
  if (candidates.empty()) {
    std::string wanted = options.nameFilter.empty() ? "a Vulkan 1.3 device with graphics"
                                                    : "a Vulkan 1.3 device named like '" +
                                                          options.nameFilter + "'";
    if (available.empty())
      throw Error("no Vulkan device found; for software rendering install lavapipe: "
                  "apt-get install mesa-vulkan-drivers");
    throw Error("no " + wanted + " found; devices: " + available +
                (cannotPresent.empty() ? ""
                                       : "; no graphics queue of " + cannotPresent +
                                             " can present to this window (a separate present "
                                             "queue is not supported)"));
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return preference(a.second.deviceType) < preference(b.second.deviceType);
  });
  physical = candidates.front().first;
  properties = candidates.front().second;
  vkGetPhysicalDeviceMemoryProperties(physical, &memory);
  queueFamily = static_cast<uint32_t>(graphicsQueueFamily(instance, physical, options));
  {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
    timestampBits = families[queueFamily].timestampValidBits;
  }

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                    .queueFamilyIndex = queueFamily,
                                    .queueCount = 1,
                                    .pQueuePriorities = &priority};
  VkPhysicalDeviceVulkan13Features features13{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
      .synchronization2 = VK_TRUE,
      .dynamicRendering = VK_TRUE};
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physical, &supported);
  anisotropy = supported.samplerAnisotropy == VK_TRUE;
  const VkPhysicalDeviceFeatures enabled{.samplerAnisotropy = supported.samplerAnisotropy};
  const char* swapchainExtension = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  VkDeviceCreateInfo deviceInfo{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                                .pNext = &features13,
                                .queueCreateInfoCount = 1,
                                .pQueueCreateInfos = &queueInfo,
                                .enabledExtensionCount = options.swapchain ? 1u : 0u,
                                .ppEnabledExtensionNames = &swapchainExtension,
                                .pEnabledFeatures = &enabled};
  VK_CHECK(vkCreateDevice(physical, &deviceInfo, nullptr, &device));
  vkGetDeviceQueue(device, queueFamily, 0, &queue);

  VkCommandPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                   .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
                                   .queueFamilyIndex = queueFamily};
  VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &commandPool));
}

Device::~Device() { release(); }

void Device::release() {
  if (device) {
    vkDeviceWaitIdle(device);
    if (commandPool) vkDestroyCommandPool(device, commandPool, nullptr);
    vkDestroyDevice(device, nullptr);
    device = VK_NULL_HANDLE;
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance) {
    vkDestroyInstance(instance, nullptr);
    instance = VK_NULL_HANDLE;
  }
}

std::string samplesNote(const Device& device, uint32_t wanted) {
  const uint32_t samples = device.supportedSamples(wanted);
  if (samples == wanted) return "";
  return device.name() + " offers no " + std::to_string(wanted) + "x MSAA; using " + std::to_string(samples) + "x";
}

void printToStderr(const std::string& message) { std::fprintf(stderr, "%s\n", message.c_str()); }

VkSampleCountFlagBits Device::supportedSamples(uint32_t wanted) const {
  VkSampleCountFlags both = properties.limits.framebufferColorSampleCounts &
                            properties.limits.framebufferDepthSampleCounts;
  for (uint32_t s = wanted; s > 1; s /= 2)
    if (both & s) return static_cast<VkSampleCountFlagBits>(s);
  return VK_SAMPLE_COUNT_1_BIT;
}

VkCommandBuffer Device::beginOneTime() const {
  VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                    .commandPool = commandPool,
                                    .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                    .commandBufferCount = 1};
  VkCommandBuffer cmd;
  VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &cmd));
  VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                 .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  return cmd;
}

void Device::endOneTimeAndWait(VkCommandBuffer cmd) const {
  // Every failure path frees the command buffer (and the fence) before it throws.
  VkResult ended = vkEndCommandBuffer(cmd);
  VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VkResult created = ended == VK_SUCCESS ? vkCreateFence(device, &fenceInfo, nullptr, &fence) : ended;
  if (created != VK_SUCCESS) {
    vkFreeCommandBuffers(device, commandPool, 1, &cmd);
    VK_CHECK(created);
  }
  VkCommandBufferSubmitInfo cmdInfo{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                    .commandBuffer = cmd};
  VkSubmitInfo2 submit{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2,
                       .commandBufferInfoCount = 1,
                       .pCommandBufferInfos = &cmdInfo};
  VkResult result = vkQueueSubmit2(queue, 1, &submit, fence);
  if (result == VK_SUCCESS) result = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
  vkDestroyFence(device, fence, nullptr);
  vkFreeCommandBuffers(device, commandPool, 1, &cmd);
  VK_CHECK(result);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Device::onValidationMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<Device*>(user);
  // Validation (synchronization validation included) says the program is wrong; performance
  // hints and loader notes (GENERAL) come from the environment, so they neither count nor
  // print unless --verbose.
  const bool validation = types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  if (validation) {
    self->validationMessages_++;
    if (self->alsoCount_) (*self->alsoCount_)++;
  }
  if (self->onMessage_ && (validation || self->verbose_))
    self->onMessage_(std::string("vulkan ") + (validation ? "" : "note, ") +
                     (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning") +
                     ": " + data->pMessage);
  return VK_FALSE;
}

}  // namespace gpu
