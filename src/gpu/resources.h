// Buffers, images and barriers: plain structs with create/destroy functions.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>

#include "gpu/device.h"

namespace gpu {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped
};

// A host-visible, coherent buffer (vertex and storage data is written once per scene, and
// readback needs the host to see it anyway).
Buffer createHostBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);
Buffer createHostBuffer(const Device& device, const void* data, VkDeviceSize size,
                        VkBufferUsageFlags usage);
void destroyBuffer(const Device& device, Buffer& buffer);

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
};

Image createImage(const Device& device, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkSampleCountFlagBits samples);
void destroyImage(const Device& device, Image& image);

// A layout transition with synchronization2 stage/access masks.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

}  // namespace gpu
