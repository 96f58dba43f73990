// EnvironmentLight nodes in a flatten: the one a scene is lit by (DrawList::environment) and
// which draws it reaches, with the scoping rules of the other lights (X3D 17.2.1).
#pragma once
#include <optional>
#include <vector>

#include "scene/drawlist.h"
#include "scene/flatten_textures.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// Stands for the environment light among a draw's light indices while the flatten gathers
// them; takeEnvironmentLight() turns it into Draw::environmentLit.
constexpr uint32_t kEnvironmentLightSlot = 0xffffffffu;

// The light an EnvironmentLight in the coordinate system `worldFromLocal` gives, or nullopt
// with one warning at its line: no specularTexture, an unreadable one, or a
// GeneratedCubeMapTexture (not drawn into an environment light yet).
std::optional<EnvironmentLighting> environmentLighting(const x3d::EnvironmentLight& node,
                                                       const glm::mat4& worldFromLocal,
                                                       TextureGatherer& textures,
                                                       x3d::Diagnostics& diag);

// Moves kEnvironmentLightSlot out of each draw's lights into Draw::environmentLit.
void takeEnvironmentLight(std::vector<Draw>& draws);

}  // namespace scene
