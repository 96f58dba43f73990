// Projection for the bound Viewpoint, in Vulkan's clip conventions.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>

#include "scene/drawlist.h"

namespace scene {

// fieldOfView spans the smaller side of the viewport (X3D 23.4.5). Clip space is Vulkan's:
// y points down (flipped here so the picture is upright) and depth is reversed (near = 1,
// far = 0) for float-depth precision, so the depth test is GREATER and depth clears to 0.
glm::mat4 clipFromView(const Camera& camera, uint32_t width, uint32_t height);

// Vertical field of view for a viewport of width x height.
float verticalFieldOfView(float fieldOfView, uint32_t width, uint32_t height);

}  // namespace scene
