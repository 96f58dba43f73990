// GeneratedCubeMapTexture (scene::GeneratedCube): the scene seen from the cube's centre in six
// views of 90 degrees, drawn into the faces of a cube image before the main pass, as X_ITE
// draws them: the shapes that use the cube left out, the viewer's headlight, the scene's
// Background and near and far planes, one sample a pixel, transparency sorted. Update NONE
// never draws (the cube stays transparent black), NEXT_FRAME_ONLY draws in the first frame of
// a GpuScene, ALWAYS in every frame.
#pragma once
#include <vulkan/vulkan.h>

#include <vector>

#include "gpu/device.h"
#include "gpu/gpu_scene.h"
#include "gpu/pipelines.h"
#include "scene/drawlist.h"

namespace gpu {

struct FrameParams;

// The cube image of a generated texture (`texture.width` square faces, one level), to draw
// into and to sample, cleared to transparent black and left SHADER_READ_ONLY_OPTIMAL.
void createGeneratedCubeImage(const Device& device, const scene::Texture& texture, GpuTexture& out);

// One capture per list.generatedCubes entry, for the images in `textures` (GpuScene's).
std::vector<CubeCapture> createCubeCaptures(const Device& device, const scene::DrawList& list,
                                            const std::vector<GpuTexture>& textures);
void destroyCubeCaptures(const Device& device, std::vector<CubeCapture>& captures);

// The camera that draws face `layer` (Vulkan's order +X, -X, +Y, -Y, +Z, -Z) of a cube at
// `worldFromCube`: looking along that axis, up as OpenGL's cube-map faces want it (-Y; +Z for
// +Y, -Z for -Y), since the picture is drawn in OpenGL's orientation (record()).
glm::mat4 worldFromFaceView(const glm::mat4& worldFromCube, uint32_t layer);

// Records the captures this frame draws; each leaves its cube SHADER_READ_ONLY_OPTIMAL.
void recordCubeCaptures(VkCommandBuffer cmd, Pipelines& pipelines, const GpuScene& scene,
                        const FrameParams& params);

}  // namespace gpu
