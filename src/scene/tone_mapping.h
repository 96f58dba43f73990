// The CPU twin of shaders/tone_mapping.glsl (--tone-mapping, --exposure): the renderer's
// clear colour (a one-colour Background is the clear colour, not a pass) and the probe's
// explanation of a pixel use it. The two are tested against each other through X_ITE's
// pictures (scenes/tone_mapping.x3d) and against the operators' published values.
#pragma once
#include <glm/glm.hpp>

#include "base/render_modes.h"

namespace scene {

// `c` times `exposure`, then the operator, as X_ITE applies them to a fragment's colour.
glm::vec3 toneMapped(glm::vec3 c, vkx3d::ToneMapping op, float exposure);

}  // namespace scene
