// Shading and TextureFilter are part of the public API (include/vkx3d/render_modes.h); the
// layers below the GPU name them through this header without including Vulkan.
#pragma once
#include "vkx3d/render_modes.h"
