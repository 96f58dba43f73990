// Renders a DrawList into an image in memory: draw, resolve, copy to a host buffer, read.
#pragma once
#include "gpu/device.h"
#include "gpu/renderer.h"
#include "image/image.h"
#include "scene/drawlist.h"

namespace gpu {

struct RenderSettings {
  uint32_t width = 800, height = 600;
  Shading shading = Shading::Phong;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;  // must be supported (see Device)
};

image::Image renderOffscreen(const Device& device, const scene::DrawList& drawList,
                             const RenderSettings& settings);

}  // namespace gpu
