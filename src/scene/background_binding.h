// The Background or TextureBackground a flatten binds (the first one met), as
// DrawList::background holds it.
#pragma once
#include <glm/glm.hpp>

#include "scene/drawlist.h"
#include "scene/flatten_textures.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// Its colours and angles (a list that breaks X3D 24.4.1's rules cut to its valid part, with a
// warning), the rotation of its coordinate system `worldFromLocal`, and its faces' textures.
Background boundBackground(const x3d::Background& b, const glm::mat4& worldFromLocal,
                           TextureGatherer& textures, x3d::Diagnostics& diag);

}  // namespace scene
