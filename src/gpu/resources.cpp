#include "gpu/resources.h"

#include <algorithm>
#include <cstring>

#include "base/huge_pages.h"
#include "base/parallel.h"

namespace gpu {
namespace {

uint32_t memoryType(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
  for (uint32_t i = 0; i < device.memory.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) &&
        (device.memory.memoryTypes[i].propertyFlags & wanted) == wanted)
      return i;
  throw Error("no Vulkan memory type with the properties needed");
}

VkDeviceMemory allocate(const Device& device, VkMemoryRequirements req,
                        VkMemoryPropertyFlags flags, VkMemoryPropertyFlags* chosen = nullptr) {
  const uint32_t type = memoryType(device, req.memoryTypeBits, flags);
  if (chosen) *chosen = device.memory.memoryTypes[type].propertyFlags;
  VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                            .allocationSize = req.size,
                            .memoryTypeIndex = type};
  VkDeviceMemory memory;
  VK_CHECK(vkAllocateMemory(device.device, &info, nullptr, &memory));
  return memory;
}

}  // namespace

namespace {

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                    VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
  Buffer b{.size = size};
  VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                          .size = size > 0 ? size : 16,  // empty scenes still bind something
                          .usage = usage,
                          .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  VK_CHECK(vkCreateBuffer(device.device, &info, nullptr, &b.buffer));
  try {
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device.device, b.buffer, &req);
    bool hasPreferred = false;
    for (uint32_t i = 0; i < device.memory.memoryTypeCount; ++i)
      hasPreferred |= (req.memoryTypeBits & (1u << i)) &&
                      (device.memory.memoryTypes[i].propertyFlags & (required | preferred)) ==
                          (required | preferred);
    VkMemoryPropertyFlags chosen = 0;
    b.memory = allocate(device, req, hasPreferred ? required | preferred : required, &chosen);
    VK_CHECK(vkBindBufferMemory(device.device, b.buffer, b.memory, 0));
    const VkMemoryPropertyFlags mappable =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    if ((chosen & mappable) == mappable)
      VK_CHECK(vkMapMemory(device.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  } catch (...) {
    destroyBuffer(device, b);
    throw;
  }
  return b;
}

}  // namespace

Buffer createHostBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage,
                        bool cached) {
  return createBuffer(device, size, usage,
                      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                      cached ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : 0);
}

bool unifiedMemory(const Device& device) {
  const VkPhysicalDeviceType type = device.properties.deviceType;
  return type == VK_PHYSICAL_DEVICE_TYPE_CPU || type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
}

Buffer createDeviceBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage) {
  // Host-visible device-local memory on a discrete GPU is a small window over the bus (BAR):
  // there the buffers stay device-only and are staged.
  const VkMemoryPropertyFlags hostWrite =
      unifiedMemory(device) ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                            : 0;
  return createBuffer(device, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, hostWrite);
}

namespace {

// Uploads at least this big into mapped memory are written in a piece per core: packing a
// 1M-triangle mesh's 3M vertices is 108 MB of output, coelho's 7.5 MB (4 ms saved of 9).
constexpr VkDeviceSize kParallelUpload = VkDeviceSize(2) << 20;

// Writes upload u into mapped memory (unified memory: coherent, seen by the next submission).
void writeMapped(const BufferUpload& u, char* mapped) {
  char* out = mapped + u.offset;
  // Host memory behind the mapping (lavapipe's) faults in 512 times less often in 2 MiB pages;
  // other mappings ignore the advice.
  adviseHugePages(out, u.size);
  const unsigned pieces = u.size >= kParallelUpload ? parallelPieces() : 1;
  const VkDeviceSize blocks = u.size / kUploadAlignment;  // pieces start on these
  runPieces(pieces, [&](unsigned i) {
    const VkDeviceSize first = blocks * i / pieces * kUploadAlignment;
    const VkDeviceSize end =
        i + 1 == pieces ? u.size : blocks * (i + 1) / pieces * kUploadAlignment;
    if (u.write) u.write(out + first, u.data, first, end - first);
    else std::memcpy(out + first, static_cast<const char*>(u.data) + first, end - first);
  });
}

}  // namespace

void uploadBuffers(const Device& device, const std::vector<BufferUpload>& uploads) {
  VkDeviceSize staged = 0;
  for (const BufferUpload& u : uploads) {
    if (!u.size) continue;
    if (char* mapped = static_cast<char*>(u.destination->mapped))
      writeMapped(u, mapped);
    else
      staged += (u.size + kUploadAlignment - 1) / kUploadAlignment * kUploadAlignment;
  }
  if (staged == 0) return;
  // Whole pieces of every upload fit it: its size is a multiple of the alignment too.
  Buffer staging = createHostBuffer(device, std::min(staged, kStagingBytes / kUploadAlignment * kUploadAlignment),
                                    VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  try {
    struct Copy {
      VkBuffer destination;
      VkBufferCopy region;
    };
    std::vector<Copy> copies;
    VkDeviceSize used = 0;
    auto flush = [&] {
      if (copies.empty()) return;
      device.submitAndWait([&](VkCommandBuffer cmd) {
        for (const Copy& c : copies) vkCmdCopyBuffer(cmd, staging.buffer, c.destination, 1, &c.region);
        // The fence wait makes the copies visible to every later submission's reads.
      });
      copies.clear();
      used = 0;
    };
    for (const BufferUpload& u : uploads) {
      if (!u.size || u.destination->mapped) continue;
      // A large upload goes in pieces of what the staging buffer has room for.
      for (VkDeviceSize done = 0; done < u.size;) {
        if (used == staging.size) flush();
        VkDeviceSize piece = std::min(u.size - done, staging.size - used);
        char* out = static_cast<char*>(staging.mapped) + used;
        if (u.write) u.write(out, u.data, done, piece);
        else std::memcpy(out, static_cast<const char*>(u.data) + done, piece);
        copies.push_back({u.destination->buffer,
                          {.srcOffset = used, .dstOffset = u.offset + done, .size = piece}});
        done += piece;
        used = std::min(staging.size,
                        (used + piece + kUploadAlignment - 1) / kUploadAlignment * kUploadAlignment);
      }
    }
    flush();
  } catch (...) {
    destroyBuffer(device, staging);
    throw;
  }
  destroyBuffer(device, staging);
}

void destroyBuffer(const Device& device, Buffer& b) {
  if (b.buffer) vkDestroyBuffer(device.device, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device.device, b.memory, nullptr);  // unmaps too
  b = {};
}

Image createImage(const Device& device, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkSampleCountFlagBits samples, uint32_t mipLevels,
                  uint32_t layers, bool cube) {
  Image img{.format = format};
  if (cube) layers = 6;
  VkImageCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                         .flags = cube ? VkImageCreateFlags(VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) : 0u,
                         .imageType = VK_IMAGE_TYPE_2D,
                         .format = format,
                         .extent = {extent.width, extent.height, 1},
                         .mipLevels = mipLevels,
                         .arrayLayers = std::max(layers, 1u),
                         .samples = samples,
                         .tiling = VK_IMAGE_TILING_OPTIMAL,
                         .usage = usage,
                         .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                         .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
  VK_CHECK(vkCreateImage(device.device, &info, nullptr, &img.image));
  try {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device.device, img.image, &req);
    img.memory = allocate(device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_CHECK(vkBindImageMemory(device.device, img.image, img.memory, 0));
    bool depth = format == VK_FORMAT_D32_SFLOAT;
    VkImageViewCreateInfo viewInfo{
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = img.image,
        .viewType = cube         ? VK_IMAGE_VIEW_TYPE_CUBE
                    : layers > 0 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                 : VK_IMAGE_VIEW_TYPE_2D,
        .format = format,
        .subresourceRange = {depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT, 0,
                             mipLevels, 0, std::max(layers, 1u)}};
    VK_CHECK(vkCreateImageView(device.device, &viewInfo, nullptr, &img.view));
  } catch (...) {
    destroyImage(device, img);
    throw;
  }
  return img;
}

VkImageView createLayerView(const Device& device, const Image& image, uint32_t level, uint32_t layer) {
  const VkImageAspectFlags aspect =
      image.format == VK_FORMAT_D32_SFLOAT ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                             .image = image.image,
                             .viewType = VK_IMAGE_VIEW_TYPE_2D,
                             .format = image.format,
                             .subresourceRange = {aspect, level, 1, layer, 1}};
  VkImageView view;
  VK_CHECK(vkCreateImageView(device.device, &info, nullptr, &view));
  return view;
}

VkDescriptorSet allocateSingleSet(const Device& device, VkDescriptorSetLayout layout, VkDescriptorType type,
                                  uint32_t count, VkDescriptorPool* pool) {
  VkDescriptorPoolSize size{type, count};
  VkDescriptorPoolCreateInfo poolInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                      .maxSets = 1,
                                      .poolSizeCount = 1,
                                      .pPoolSizes = &size};
  VK_CHECK(vkCreateDescriptorPool(device.device, &poolInfo, nullptr, pool));
  VkDescriptorSetAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                    .descriptorPool = *pool,
                                    .descriptorSetCount = 1,
                                    .pSetLayouts = &layout};
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(device.device, &alloc, &set));
  return set;
}

void destroyImage(const Device& device, Image& img) {
  if (img.view) vkDestroyImageView(device.device, img.view, nullptr);
  if (img.image) vkDestroyImage(device.device, img.image, nullptr);
  if (img.memory) vkFreeMemory(device.device, img.memory, nullptr);
  img = {};
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                           .srcStageMask = srcStage,
                           .srcAccessMask = srcAccess,
                           .dstStageMask = dstStage,
                           .dstAccessMask = dstAccess};
  VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                       .memoryBarrierCount = 1,
                       .pMemoryBarriers = &barrier};
  vkCmdPipelineBarrier2(cmd, &dep);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, uint32_t baseMip, uint32_t mipCount) {
  VkImageMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                .srcStageMask = srcStage,
                                .srcAccessMask = srcAccess,
                                .dstStageMask = dstStage,
                                .dstAccessMask = dstAccess,
                                .oldLayout = from,
                                .newLayout = to,
                                .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                .image = image,
                                .subresourceRange = {aspect, baseMip, mipCount, 0,
                                                     VK_REMAINING_ARRAY_LAYERS}};
  VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO,
                       .imageMemoryBarrierCount = 1,
                       .pImageMemoryBarriers = &barrier};
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace gpu
