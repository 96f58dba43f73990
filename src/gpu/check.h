// VK_CHECK: live in every build. A failed call throws gpu::Error naming the call, the result
// and the place, which the command line reports with exit code 3.
#pragma once
#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace gpu {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* resultString(VkResult result);

[[noreturn]] void throwVkError(VkResult result, const char* call, const char* file, int line);

}  // namespace gpu

#define VK_CHECK(call)                                                          \
  do {                                                                          \
    VkResult vkCheckResult_ = (call);                                           \
    if (vkCheckResult_ != VK_SUCCESS)                                           \
      ::gpu::throwVkError(vkCheckResult_, #call, __FILE__, __LINE__);           \
  } while (0)
