#include "gpu/shader_features.h"

#include "scene/shadows.h"
#include "shared.h"

namespace gpu {

uint32_t shaderFeatures(const scene::DrawList& list) {
  uint32_t features = 0;
  for (const scene::Draw& d : list.draws) {
    if (d.material && d.material->model != scene::MaterialModel::Unlit) features |= FEATURE_LIT;
    if (d.material && d.material->model == scene::MaterialModel::Physical)
      features |= FEATURE_PHYSICAL;
    if (d.texture >= 0) features |= FEATURE_TEXTURE;
    if (d.emissiveTexture >= 0) features |= FEATURE_EMISSIVE_TEXTURE;
    if (d.metallicRoughnessTexture >= 0) features |= FEATURE_METALLIC_ROUGHNESS_TEXTURE;
    if (d.normalTexture >= 0) features |= FEATURE_NORMAL_TEXTURE;
    if (!d.lights.empty()) features |= FEATURE_LIGHTS;
    for (uint32_t l : d.lights)
      if (scene::castsShadows(list.lights[l])) features |= FEATURE_SHADOWS | FEATURE_POSITION;
    if (d.alphaMode != scene::AlphaMode::Auto) features |= FEATURE_ALPHA_MODE;
    if (d.environmentLit && d.material && d.material->model == scene::MaterialModel::Physical)
      features |= FEATURE_ENVIRONMENT_LIGHT;
    if (d.multiTexture) {
      features |= FEATURE_MULTI_TEXTURE;
      if (!d.transparent) features |= FEATURE_ALPHA_MODE;  // DRAW_ALPHA_OPAQUE (gpu_scene.cpp)
      for (const scene::TextureStage& stage : d.multiTexture->stages)
        if (stage.texGen != scene::TextureGeneration::None)
          features |= FEATURE_TEXTURE_GENERATION | FEATURE_POSITION;
    }
    if (d.texGen != scene::TextureGeneration::None)
      features |= FEATURE_TEXTURE_GENERATION | FEATURE_POSITION;
    if (!d.clipPlanes.empty()) features |= FEATURE_CLIP_PLANES | FEATURE_POSITION;
    if (d.pointSize && d.mesh < list.meshes.size() && list.meshes[d.mesh].topology == scene::Topology::Points)
      features |= FEATURE_POINT_SIZE;
    if (d.mesh < list.meshes.size() && list.meshes[d.mesh].hasColor)
      features |= FEATURE_VERTEX_COLOR;
    // lightSurface() needs the eye vector only for a specular colour; lights beyond the
    // headlight may be points or spots, which need the position too.
    const bool lit = d.material && d.material->model != scene::MaterialModel::Unlit;
    if (lit && (d.material->model == scene::MaterialModel::Physical ||
                d.material->specularColor != glm::vec3(0.0f) || !d.lights.empty() ||
                d.normalTexture >= 0))
      features |= FEATURE_POSITION;
  }
  // As applyFog() reads it: a fog without range changes nothing.
  if (list.fog.type != scene::FogType::None && list.fog.visibilityRange > 0.0f)
    features |= FEATURE_FOG | FEATURE_POSITION;
  return features;
}

}  // namespace gpu
