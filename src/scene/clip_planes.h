// ClipPlane (X3D 11.4.1) in the world: where flatten places one, and which of a draw's planes
// cut a point away (the probe's ray casts; the GPU does the same per fragment, bindings.glsl).
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// The node's plane in world space, or none: disabled, without a normal, or one more than
// kMaxClipPlanes with `planesInForce` already cutting the same geometry. The last two warn
// into `warnings` when it is given (flatten gives it the first time it meets the node).
std::optional<ClipPlaneInstance> clipPlaneInWorld(const x3d::ClipPlane& node, const glm::mat4& worldFromLocal,
                                                  size_t planesInForce, x3d::Diagnostics* warnings);

// The first of a draw's ClipPlanes that cuts world point p away, or none.
std::optional<uint32_t> clippingPlane(const DrawList& list, const Draw& draw, glm::vec3 p);

}  // namespace scene
