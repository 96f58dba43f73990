// The grouping nodes whose children depend on state: Switch's choice, and the two that depend
// on the viewer, LOD (its level) and Billboard (its rotation). Pure functions, tested alone.
#pragma once
#include <glm/glm.hpp>

#include "scene/drawlist.h"
#include "x3d/nodes_grouping.h"

namespace scene {

// The child drawn by a Switch, or -1 for none.
int switchChild(const x3d::Switch& node);

// The level an LOD draws for a viewer at `eyeWorld` (X3D 25.4.1), clamped to the children it
// has; -1 when it has none.
int lodLevel(const x3d::LOD& node, const glm::mat4& worldFromLocal, const glm::vec3& eyeWorld);

// The rotation a Billboard adds below its coordinate system (X3D 10.4.1): its local Z turned
// about axisOfRotation towards the viewer; axisOfRotation 0 0 0 aligns it with the screen, local
// Y along the viewer's up. Identity where the viewer is on the axis.
glm::mat4 billboardRotation(const x3d::Billboard& node, const glm::mat4& worldFromLocal,
                            const Camera& viewer);

}  // namespace scene
