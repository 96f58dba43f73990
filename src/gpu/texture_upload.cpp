#include "gpu/texture_upload.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "gpu/check.h"
#include "gpu/resources.h"
#include "image/mipmaps.h"

namespace gpu {
namespace {

VkDeviceSize bytes(const std::vector<uint8_t>& v) { return v.size(); }

}  // namespace

VkSampler createSampler(const Device& device, const scene::TextureSampling& sampling,
                        uint32_t mipLevels, TextureFilter filter) {
  using scene::TextureWrap;
  auto mode = [](TextureWrap wrap) {
    switch (wrap) {
      case TextureWrap::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
      case TextureWrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
      case TextureWrap::ClampToBorder: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
      default: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    }
  };
  constexpr VkBorderColor kBorders[] = {VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK,
                                        VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK,
                                        VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE};
  const bool anisotropic = device.anisotropy && sampling.anisotropy > 1.0f;
  VkSamplerCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
      .magFilter = sampling.nearestMagnification ? VK_FILTER_NEAREST : VK_FILTER_LINEAR,
      .minFilter = sampling.nearestMinification ||
                           (filter == TextureFilter::Reference && sampling.mipmaps != scene::MipmapMode::None)
                       ? VK_FILTER_NEAREST
                       : VK_FILTER_LINEAR,
      .mipmapMode = sampling.mipmaps == scene::MipmapMode::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                                  : VK_SAMPLER_MIPMAP_MODE_NEAREST,
      .addressModeU = mode(sampling.wrapS),
      .addressModeV = mode(sampling.wrapT),
      .addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT,
      .anisotropyEnable = anisotropic ? VK_TRUE : VK_FALSE,
      .maxAnisotropy = anisotropic ? std::min(sampling.anisotropy, device.properties.limits.maxSamplerAnisotropy) : 1.0f,
      // No mipmaps (TextureProperties generateMipMaps FALSE, a small texture): level 0 only.
      // Vulkan picks magFilter or minFilter by the lod after clamping, so a maxLod of 0 would
      // always magnify; 0.25 with NEAREST mipmaps keeps minFilter and level 0 (the spec's
      // way of emulating OpenGL without mipmaps).
      .maxLod = sampling.mipmaps == scene::MipmapMode::None ? 0.25f : float(mipLevels),
      .borderColor = kBorders[static_cast<int>(sampling.border)]};
  VkSampler sampler;
  VK_CHECK(vkCreateSampler(device.device, &info, nullptr, &sampler));
  return sampler;
}

void uploadTexture(const Device& device, const scene::Texture& tex, TextureFilter filter,
                   GpuTexture& out) {
  // A cube map's faces each get their own chain (layer = face, Vulkan's order).
  const uint32_t faces = tex.cube ? 6 : 1;
  const size_t faceBytes = size_t(tex.width) * tex.height * 4;
  std::vector<std::vector<image::MipLevel>> chains;
  for (uint32_t f = 0; f < faces; ++f)
    chains.push_back(image::mipChain(
        tex.rgba.data() + f * faceBytes, tex.width, tex.height,
        filter == TextureFilter::Reference ? image::MipFilter::Nearest : image::MipFilter::Box));
  const uint32_t levels = 1 + static_cast<uint32_t>(chains[0].size());
  out.image = createImage(device, {tex.width, tex.height}, VK_FORMAT_R8G8B8A8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                          VK_SAMPLE_COUNT_1_BIT, levels, 0, tex.cube);
  out.sampler = createSampler(device, tex.sampling, levels, filter);
  VkDeviceSize total = bytes(tex.rgba);
  for (const auto& chain : chains)
    for (const image::MipLevel& l : chain) total += bytes(l.rgba);
  Buffer staging = createHostBuffer(device, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize offset = 0;
  auto add = [&](const uint8_t* data, size_t size, uint32_t w, uint32_t h, uint32_t level,
                 uint32_t layer) {
    // A cube map's faces go in upside down, bottom row first (scene::Texture::cube); each
    // level's mipmap is made from the upright face first, as X_ITE's are.
    char* to = static_cast<char*>(staging.mapped) + offset;
    if (tex.cube) {
      for (uint32_t y = 0; y < h; ++y) std::memcpy(to + size_t(y) * w * 4, data + size_t(h - 1 - y) * w * 4, size_t(w) * 4);
    } else {
      std::memcpy(to, data, size);
    }
    regions.push_back({.bufferOffset = offset,
                       .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, layer, 1},
                       .imageExtent = {w, h, 1}});
    offset += size;
  };
  for (uint32_t f = 0; f < faces; ++f) {
    add(tex.rgba.data() + f * faceBytes, faceBytes, tex.width, tex.height, 0, f);
    for (size_t l = 0; l < chains[f].size(); ++l)
      add(chains[f][l].rgba.data(), chains[f][l].rgba.size(), chains[f][l].width,
          chains[f][l].height, static_cast<uint32_t>(l + 1), f);
  }
  try {
    device.submitAndWait([&](VkCommandBuffer cmd) {
      imageBarrier(cmd, out.image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                   VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, levels);
      vkCmdCopyBufferToImage(cmd, staging.buffer, out.image.image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             static_cast<uint32_t>(regions.size()), regions.data());
      imageBarrier(cmd, out.image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
                   VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, levels);
    });
  } catch (...) {
    destroyBuffer(device, staging);
    throw;
  }
  destroyBuffer(device, staging);
}

}  // namespace gpu
