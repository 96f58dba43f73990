// Projection for the bound Viewpoint, in Vulkan's clip conventions.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

#include "scene/drawlist.h"

namespace scene {

// fieldOfView spans the smaller side of the viewport (X3D 23.4.5). Clip space is Vulkan's:
// y points down (flipped here so the picture is upright) and depth is reversed (near = 1,
// far = 0) for float-depth precision, so the depth test is GREATER and depth clears to 0.
glm::mat4 clipFromView(const Camera& camera, uint32_t width, uint32_t height);

// Vertical field of view for a viewport of width x height.
float verticalFieldOfView(float fieldOfView, uint32_t width, uint32_t height);

// The world-space box around every draw (each mesh's box through its transform); nullopt
// when nothing is drawn.
std::optional<Bounds> drawBounds(const DrawList& list);

// `camera` moved along its own viewing direction until the sphere around `box` fits its
// fieldOfView (an orthographic one: its box grown to the sphere), looking at the box's
// centre, with the near and far planes around the sphere. The orientation is kept.
Camera framedToBounds(const Camera& camera, const Bounds& box);

}  // namespace scene
