// Which optional parts of the mesh shaders a DrawList needs (shaders/shared.h's FEATURE_*): the
// pipelines are specialized to them, so lavapipe's LLVM compiles (and every fragment runs) only
// the lighting model, textures, lights, fog and alpha handling the scene has.
#pragma once
#include <cstdint>

#include "scene/drawlist.h"

namespace gpu {

// A superset is always correct (the draw flags still choose per draw); FEATURES_ALL is the
// shader for any scene.
uint32_t shaderFeatures(const scene::DrawList& list);

}  // namespace gpu
