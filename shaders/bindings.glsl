// Descriptor bindings and push constants of the mesh pipelines (see gpu/pipelines.cpp).
#include "shared.h"

layout(constant_id = 0) const int SHADING = SHADING_PHONG;
// The FEATURE_* bits of shared.h, one constant each (ids 1 + the bit's position); all on by
// default, as a pipeline for any scene.
layout(constant_id = 1) const bool HAS_LIT = true;
layout(constant_id = 2) const bool HAS_PHYSICAL = true;
layout(constant_id = 3) const bool HAS_TEXTURE = true;
layout(constant_id = 4) const bool HAS_EMISSIVE_TEXTURE = true;
layout(constant_id = 5) const bool HAS_METALLIC_ROUGHNESS_TEXTURE = true;
layout(constant_id = 6) const bool HAS_NORMAL_TEXTURE = true;
layout(constant_id = 7) const bool HAS_LIGHTS = true;
layout(constant_id = 8) const bool HAS_FOG = true;
layout(constant_id = 9) const bool HAS_ALPHA_MODE = true;
layout(constant_id = 10) const bool HAS_VERTEX_COLOR = true;
layout(constant_id = 11) const bool HAS_POSITION = true;
layout(constant_id = 12) const bool HAS_TONE_MAPPING = true;
layout(constant_id = 13) const bool HAS_SHADOWS = true;
layout(constant_id = 14) const bool HAS_TEXTURE_GENERATION = true;
layout(constant_id = 15) const bool HAS_ENVIRONMENT_LIGHT = true;
layout(constant_id = 16) const bool HAS_CLIP_PLANES = true;
layout(constant_id = 17) const bool HAS_POINT_SIZE = true;
layout(constant_id = 18) const bool HAS_MULTI_TEXTURE = true;

layout(std430, set = 0, binding = 0) readonly buffer DrawBlock { GpuDraw draws[]; };
layout(std430, set = 0, binding = 1) readonly buffer LightBlock { GpuLight lights[]; };
layout(std430, set = 0, binding = 2) readonly buffer LightIndexBlock { uint lightIndices[]; };
// Instanced draws: instance slot -> draw. A draw call of N instances of one mesh starts at
// firstInstance, and gl_InstanceIndex (which includes it in Vulkan) picks each one's draw.
layout(std430, set = 0, binding = 6) readonly buffer InstanceBlock { uint instanceDraws[]; };
// One depth layer per light with shadows (GpuLight::shadowMap), drawn by the shadow pass.
layout(set = 0, binding = 7) uniform sampler2DArray shadowMaps;
layout(std140, set = 0, binding = 8) uniform ViewBlock { GpuView view; };
// The EnvironmentLight's prefiltered light and BRDF table (gpu/environment_maps.h); white
// where the scene has none.
layout(set = 0, binding = 9) uniform samplerCube environmentDiffuse;
layout(set = 0, binding = 10) uniform samplerCube environmentSpecular;
layout(set = 0, binding = 11) uniform sampler2D brdfTable;
// World-space ClipPlanes (GpuDraw::firstClipPlane): a point p with dot(plane, (p, 1)) < 0 is cut.
layout(std430, set = 0, binding = 12) readonly buffer ClipPlaneBlock { vec4 clipPlanes[]; };
// The MultiTextures' stages (GpuDraw::multiTexture, DRAW_MULTI_TEXTURE).
layout(std430, set = 0, binding = 13) readonly buffer MultiTextureBlock { GpuMultiTexture multiTextures[]; };

// Whether a ClipPlane of the draw cuts world point P away (X3D 11.4.1).
bool clippedAway(GpuDraw draw, vec3 P) {
  if (!HAS_CLIP_PLANES) return false;
  for (uint i = 0u; i < draw.clipPlaneCount; ++i)
    if (dot(clipPlanes[draw.firstClipPlane + i], vec4(P, 1.0)) < 0.0) return true;
  return false;
}
// The draw's texture set (gpu_scene.cpp); a white texel in each binding a draw does not use.
layout(set = 1, binding = 0) uniform sampler2D surfaceTexture;  // Appearance/diffuse/base
layout(set = 1, binding = 1) uniform sampler2D emissiveTexture;
layout(set = 1, binding = 2) uniform sampler2D metallicRoughnessTexture;
layout(set = 1, binding = 3) uniform sampler2D normalTexture;
layout(set = 1, binding = 4) uniform samplerCube surfaceCube;  // DRAW_CUBE_TEXTURE
layout(set = 1, binding = 5) uniform sampler2D occlusionTexture;  // DRAW_OCCLUSION_TEXTURE
// A MultiTexture's stages 1 to 3 (stage 0 is surfaceTexture).
layout(set = 1, binding = 6) uniform sampler2D stageTexture1;
layout(set = 1, binding = 7) uniform sampler2D stageTexture2;
layout(set = 1, binding = 8) uniform sampler2D stageTexture3;

layout(push_constant) uniform FrameBlock { GpuFrame frame; };
