// Offscreen rendering of one picture or a sequence of frames of an animated scene, in one
// process: one device, one OffscreenContext (pipelines, target, readback), one GpuScene
// updated in place from frame to frame.
#pragma once
#include "app/frame_writer.h"
#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "app/options.h"
#include "app/stats.h"
#include "scene/world.h"

#include <cstdint>
#include <future>
#include <memory>

// The device, the OffscreenContext, and the pipeline the first picture draws its triangles
// with (lavapipe takes 15-20 ms to make it): started on a thread while the scene is parsed
// and flattened. The device needs no scene; the pipeline is specialized to the scene's shader
// features (gpu/shader_features.h), so the thread waits for them once the device is up.
// Members in this order, so the context goes first.
struct OffscreenGpu {
  std::unique_ptr<gpu::Device> device;
  std::unique_ptr<gpu::OffscreenContext> context;
  double deviceSeconds = 0, pipelineSeconds = 0;
};
// `features`: the scene's FEATURE_* bits, or kNoFeatures (no pipeline made: the scene failed).
// Without it (a batch) the pipeline made is the one for Material-only scenes. Throws
// gpu::Error.
constexpr uint32_t kNoFeatures = UINT32_MAX;
OffscreenGpu startOffscreen(const Options& o, std::shared_future<uint32_t> features = {});

// `world` holds the first frame (at o.time); for one picture without probes its meshes'
// vertices and indices are freed once they are on the device. Returns the exit code. With
// o.stats, prints the phase times (`times` holds parse and flatten already).
int renderOffscreen(const Options& o, OffscreenGpu gpu, scene::World& world, PhaseTimes& times);

// The frames of one scene on a device and context that outlive it (one picture, a sequence, or
// one scene of a batch), each pushed to `writer`. Returns kExitOk, or an exit code with its
// message printed (a later frame past a limit is a scene error); throws gpu::Error when Vulkan
// fails. Adds its phases to `times`.
int renderFrames(const Options& o, const gpu::Device& device, gpu::OffscreenContext& context,
                 scene::World& world, FrameWriter& writer, PhaseTimes& times, bool progress);
