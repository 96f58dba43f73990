// Buffers, images and barriers: plain structs with create/destroy functions.
#pragma once
#include <vulkan/vulkan.h>

#include <cstddef>
#include <vector>

#include "gpu/device.h"

namespace gpu {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host-visible buffers stay mapped
};

// A host-visible, coherent buffer, mapped: staging, and readback (`cached`: HOST_CACHED where
// the device has it, since the host reads every byte of a readback).
Buffer createHostBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                        bool cached = false);
// A device-local buffer, filled by uploadBuffers (TRANSFER_DST is added to `usage`). On a
// unified-memory device (a CPU device such as lavapipe, or an integrated GPU) whose
// device-local memory is also host-visible it is mapped, and uploadBuffers writes it directly.
Buffer createDeviceBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);
// Whether device-local memory is the host's own: then staging only adds a copy.
bool unifiedMemory(const Device& device);
void destroyBuffer(const Device& device, Buffer& buffer);

// One copy into a device-local buffer.
struct BufferUpload {
  const Buffer* destination;
  const void* data;
  VkDeviceSize size;
  VkDeviceSize offset = 0;  // into the destination (a changed part of a buffer)
  // Set: the destination's bytes are made by write(out, data, first, size), which fills `size`
  // bytes of the converted data from byte `first` on (`first` a multiple of kUploadAlignment,
  // `size` of the element size):
  // a conversion streamed into mapped memory or the staging buffer, with no host copy between.
  void (*write)(void* out, const void* data, VkDeviceSize first, VkDeviceSize size) = nullptr;
};
// Where the pieces of an upload start and end in the staging buffer: a multiple of 16 and of
// every written upload's element size (gpu::GpuVertex: 36 bytes).
inline constexpr VkDeviceSize kUploadAlignment = 144;
// Writes every upload and waits: a mapped destination (unified memory) by memcpy, the others
// through a staging buffer of at most kStagingBytes, copied by the device each time it fills,
// so a mesh of a million triangles needs no second host copy of its size. On a discrete GPU
// host-visible vertex memory would be read over the bus every frame, hence the staging.
inline constexpr VkDeviceSize kStagingBytes = 32ull << 20;
void uploadBuffers(const Device& device, const std::vector<BufferUpload>& uploads);

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
};

// layers > 0: an array of that many layers, with a 2D_ARRAY view of them all; cube: six
// layers with a CUBE view.
Image createImage(const Device& device, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkSampleCountFlagBits samples, uint32_t mipLevels = 1,
                  uint32_t layers = 0, bool cube = false);
void destroyImage(const Device& device, Image& image);
// A 2D view of one mip level and layer of `image` (a cube face or array layer to draw into).
VkImageView createLayerView(const Device& device, const Image& image, uint32_t level, uint32_t layer);

// A descriptor pool that holds one set of `layout` (`count` descriptors of `type`), and that set.
VkDescriptorSet allocateSingleSet(const Device& device, VkDescriptorSetLayout layout, VkDescriptorType type,
                                  uint32_t count, VkDescriptorPool* pool);

// A layout transition with synchronization2 stage/access masks.
// A global memory dependency with synchronization2 stage/access masks.
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, uint32_t baseMip = 0, uint32_t mipCount = 1);

}  // namespace gpu
