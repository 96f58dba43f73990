// A DrawList on the device: vertex and index buffers in device-local memory (filled through
// staging), the draw, light and background buffers, the textures with their mipmaps, and the
// descriptor sets that bind them. Created once per scene; the camera, headlight and time are
// per frame (see renderer.h), so nothing here changes while a window navigates.
#pragma once
#include <vulkan/vulkan.h>

#include <array>
#include <vector>

#include "base/render_modes.h"
#include "gpu/device.h"
#include "gpu/environment_maps.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "gpu/shadow_maps.h"
#include "image/mipmaps.h"
#include "scene/drawlist.h"
#include "shared.h"

namespace gpu {

// One vkCmdDrawIndexed (or vkCmdDraw for lines) of instanceCount instances of one mesh, with
// the state they share. Instance k draws instanceDraws[firstInstance + k] (bindings.glsl).
// Opaque draws that follow one another in scene order with the same mesh and state become one
// instanced call, which keeps their order (and so the picture) while a scene of 20,000 USEs of
// one Box costs a handful of commands; transparent draws stay one call each, sorted per frame.
struct DrawCall {
  uint32_t draw;  // the first instance's index into the draw buffer (and DrawList::draws)
  uint32_t firstInstance, instanceCount;
  uint32_t firstIndex, indexCount;
  int32_t vertexOffset;
  scene::Topology topology;
  VkCullModeFlags cullMode;
  VkFrontFace frontFace;
  bool transparent;
  uint32_t textureSet;      // into GpuScene::textureSets
  int32_t generatedTexture = -1;  // into GpuScene::textures: the GeneratedCubeMapTexture it samples
  bool castsShadow;         // some instance has castShadow TRUE (shadow.vert sorts out which)
  glm::vec3 worldCenter;    // the centre of its bounds, for back-to-front sorting
  uint32_t layer = 0;       // scene::Draw::layer: drawn in that layer's pass only
};

struct GpuTexture {
  Image image;
  VkSampler sampler = VK_NULL_HANDLE;
};

// A GeneratedCubeMapTexture's cube (scene::GeneratedCube) and what drawing its six faces takes
// (cube_captures.h).
struct CubeCapture {
  uint32_t texture = 0;  // into GpuScene::textures
  uint32_t size = 0;
  std::array<VkImageView, 6> faceViews{};  // one 2D view per layer, to draw into
  Image depth;
  glm::mat4 worldFromCube{1.0f};
  scene::CubeUpdate update = scene::CubeUpdate::None;
  // NEXT_FRAME_ONLY: drawn once for this GpuScene (record() sets it; the scene is otherwise
  // read-only while recording).
  mutable bool captured = false;
};

// Where one DrawList mesh lies in the shared vertex and index buffers.
struct MeshRange {
  uint32_t firstVertex, vertexCount, firstIndex, indexCount;
};

using vkx3d::TextureFilter;  // base/render_modes.h

struct GpuSceneOptions {
  TextureFilter textureFilter = TextureFilter::Trilinear;
};

struct GpuScene {
  Buffer vertices, indices, draws, lights, lightIndices, clipPlanes, multiTextures, backgroundColors,
      instances;
  Buffer view;  // GpuView, written by record() for each frame (vkCmdUpdateBuffer)
  std::vector<MeshRange> meshes;
  // What the draw, light and background buffers hold, to upload only what a frame changes.
  std::vector<GpuDraw> drawData;
  std::vector<GpuLight> lightData;
  std::vector<uint32_t> lightIndexData;
  std::vector<glm::vec4> clipPlaneData;
  std::vector<GpuMultiTexture> multiTextureData;
  std::vector<glm::vec4> backgroundData;
  std::vector<uint32_t> instanceData;  // instance slot -> draw, one slot per draw
  std::vector<GpuTexture> textures;  // 0: one white texel, for bindings a draw does not use
  // A draw's texture set binds its surface, emissive, metallic-roughness and normal textures
  // (indices into `textures`); one set per distinct combination.
  std::vector<std::array<uint32_t, 9>> textureSetKeys;  // ... its cube map, occlusion, stages 1-3
  std::vector<VkDescriptorSet> textureSets;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet sceneSet = VK_NULL_HANDLE;
  VkDescriptorSet backgroundSet = VK_NULL_HANDLE;  // the panorama's faces (white where none)
  std::vector<DrawCall> calls;
  ShadowMaps shadowMaps;
  std::vector<CubeCapture> captures;  // one per DrawList::generatedCubes
  EnvironmentMaps environment;        // DrawList::environment's, if any
  scene::Background background;
  scene::Fog fog;
  // DrawList::layers, layerOrder and activeLayer: the passes record() draws (renderer.h).
  std::vector<scene::Layer> layers;
  std::vector<uint32_t> layerOrder;
  uint32_t activeLayer = 0;
  uint32_t features = FEATURES_ALL;  // the shader features its draws need (shader_features.h)
  GpuSceneOptions options;  // kept for a re-creation by updateGpuScene
};

GpuScene createGpuScene(const Device& device, const Pipelines& pipelines,
                        const scene::DrawList& drawList, const GpuSceneOptions& options = {});
void destroyGpuScene(const Device& device, GpuScene& scene);

// What updateGpuScene sent to the device.
struct GpuUpdate {
  bool recreated = false;  // the layout changed: everything made again
  uint32_t meshes = 0;     // meshes re-uploaded in place
  bool draws = false, lights = false, lightIndices = false, clipPlanes = false,
       multiTextures = false, background = false, instances = false;
  VkDeviceSize bytes = 0;  // uploaded in place
};

// Brings a GpuScene made from an earlier DrawList of the same scene up to `drawList`, for the
// frames of an animation. When the mesh sizes and the draw, light and texture counts are
// unchanged it uploads, in place, only the meshes in `rebuiltMeshes` and those of the draw,
// light and background buffers whose bytes differ; the textures and descriptor sets stay.
// Otherwise (or when DrawList::texelsChanged) it makes the GpuScene again. The device must be idle (no frame in flight).
GpuUpdate updateGpuScene(const Device& device, const Pipelines& pipelines, GpuScene& scene,
                         const scene::DrawList& drawList, const std::vector<uint32_t>& rebuiltMeshes);

}  // namespace gpu
