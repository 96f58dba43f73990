#include "app/sequence.h"

#include "app/process_exit.h"

#include <unistd.h>

#include <cstring>
#include <iostream>

#include "app/frame_writer.h"
#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "image/sheet.h"
#include "scene/probe.h"

namespace {

int fail(int code, const std::string& message) {
  std::cerr << "vkx3d: error: " << message << "\n";
  return code;
}

// The probes of the first frame, on stdout (stderr when stdout carries the PNG).
void printProbes(const Options& o, const scene::DrawList& drawList, const image::Image& picture,
                 gpu::Shading shading) {
  std::vector<probe::Result> results;
  for (auto [x, y] : o.probes) results.push_back(probe::probe(drawList, picture, shading, x, y));
  std::ostream& out = o.output == "-" ? std::cerr : std::cout;
  if (o.probeJson) {
    out << probe::formatJson(results);
  } else {
    for (const probe::Result& r : results) out << probe::formatText(r, o.scene);
  }
  out.flush();
}

}  // namespace

// Per frame: animate() at the frame's time; when no field changed, the frame re-renders the
// GpuScene as it is. Otherwise flatten() again with the cache, so only meshes whose geometry
// (or Coordinate, Normal...) changed are rebuilt, and updateGpuScene() uploads those meshes
// in place plus whichever of the draw (transforms, materials), light and background buffers
// changed; the camera and headlight go in the frame's push constants. The PNG (or the ffmpeg
// pipe) of frame k is written by FrameWriter's thread while frame k+1 renders.
int renderFrames(const Options& o, const gpu::Device& device, gpu::OffscreenContext& context,
                 scene::World& world, FrameWriter& writer, PhaseTimes& times, bool progress) {
  const uint32_t frames = std::max(o.frames, 1u);
  if (o.width > device.properties.limits.maxImageDimension2D ||
      o.height > device.properties.limits.maxImageDimension2D)
    return fail(kExitDeviceError, "image size exceeds the device's limit of " +
                                      std::to_string(device.properties.limits.maxImageDimension2D));
  if (std::string note = gpu::samplesNote(device, o.msaa); !note.empty() && !o.quiet)
    std::cerr << "vkx3d: warning: " << note << "\n";
  gpu::RenderSettings settings{.width = o.width,
                               .height = o.height,
                               .shading = o.shading,
                               .samples = device.supportedSamples(o.msaa),
                               .textureFilter = o.textureFilter,
                               .toneMapping = o.toneMapping,
                               .exposure = o.exposure,
                               .keepAlpha = o.transparentBackground,
                               .oit = o.oit};
  const auto start = Clock::now();
  auto phase = Clock::now();
  gpu::GpuScene gpuScene =
      gpu::createGpuScene(device, context.pipelines(), world.drawList(), {.textureFilter = o.textureFilter});
  times.upload += secondsSince(phase);
  // One picture without probes needs no mesh on the host once it is on the device: freeing
  // the vertices there keeps a million-triangle scene from holding them twice.
  if (frames == 1 && o.probes.empty())
    for (scene::Mesh& mesh : world.drawList().meshes) mesh.releaseVertices();
  const scene::DrawList* drawList = &world.drawList();
  uint32_t rebuiltMeshes = 0, reflattened = 0;
  try {
    for (uint32_t k = 0; k < frames; ++k) {
      phase = Clock::now();
      double inRender = 0;  // this frame's renders, split into their phases below
      if (k > 0) {
        scene::WorldUpdate update = world.goTo(o.time + k / o.fps);
        if (update.error) {
          gpu::destroyGpuScene(device, gpuScene);
          if (progress) std::cerr << "\n";
          std::cerr << update.error->format() << " (frame " << k << ")\n";
          return kExitSceneError;
        }
        if (update.changed) {
          gpu::updateGpuScene(device, context.pipelines(), gpuScene, *drawList, update.rebuilt);
          rebuiltMeshes += static_cast<uint32_t>(update.rebuilt.size());
          ++reflattened;
        }
      }
      auto renderIn = [&](gpu::Shading shading) {
        settings.shading = shading;
        image::Image picture = context.render(gpuScene, {.camera = drawList->camera,
                                                         .headlight = drawList->headlight,
                                                         .shading = shading,
                                                         .noBackground = o.transparentBackground,
                                                         .toneMapping = o.toneMapping,
                                                         .exposure = o.exposure,
                                                         .oit = o.oit},
                                              settings);
        const gpu::OffscreenContext::RenderTimes& t = context.lastTimes();
        times.pipelines += t.pipelines;
        times.readback += t.readback;
        times.gpuShadowMaps += t.gpuShadowMaps;
        times.gpuEnvironmentFilter += t.gpuEnvironmentFilter;
        times.gpuCubeCaptures += t.gpuCubeCaptures;
        times.gpuMainPass += t.gpuMainPass;
        inRender += t.pipelines + t.readback;
        return picture;
      };
      image::Image picture;
      if (o.shadingAll) {
        // The sheet: the same frame in the three modes; probes read the Phong panel.
        std::vector<image::Image> panels{renderIn(gpu::Shading::Flat), renderIn(gpu::Shading::Gouraud),
                                         renderIn(gpu::Shading::Phong)};
        if (k == 0 && !o.probes.empty()) printProbes(o, *drawList, panels[2], gpu::Shading::Phong);
        picture = image::sideBySide(panels, {"flat", "Gouraud", "Phong"});
      } else {
        picture = renderIn(o.shading);
        if (k == 0 && !o.probes.empty()) printProbes(o, *drawList, picture, o.shading);
      }
      (k == 0 ? times.firstFrame : times.laterFrames) += secondsSince(phase) - inRender;
      writer.push(std::move(picture), k);
      if (progress) std::cerr << "\rvkx3d: frame " << k + 1 << "/" << frames << std::flush;
    }
  } catch (...) {
    gpu::destroyGpuScene(device, gpuScene);
    throw;
  }
  gpu::destroyGpuScene(device, gpuScene);
  if (progress) {
    double seconds = secondsSince(start);
    std::cerr << "\rvkx3d: " << frames << " frames in " << seconds << " s (" << frames / seconds
              << " fps); " << reflattened << " re-flattened, " << rebuiltMeshes
              << " meshes rebuilt\n";
  }
  return kExitOk;
}

OffscreenGpu startOffscreen(const Options& o, std::shared_future<uint32_t> features) {
  OffscreenGpu gpu;
  auto phase = Clock::now();
  gpu.device = std::make_unique<gpu::Device>(
      gpu::DeviceOptions{.nameFilter = o.device,
                         .validation = o.validation,
                         .onMessage = gpu::printToStderr,
                         .verbose = o.verbose});
  gpu.deviceSeconds = secondsSince(phase);
  phase = Clock::now();
  gpu.context = std::make_unique<gpu::OffscreenContext>(*gpu.device);
  // A batch, which knows no scene yet: the pipeline of Material-only scenes (precompiled,
  // cheap), the most common kind. Each scene's own are made on first use and kept.
  uint32_t needed = FEATURE_LIT;
  if (features.valid()) {
    // The scene's, once it is flattened; the wait is the scene's time, not the pipelines'.
    gpu.pipelineSeconds = secondsSince(phase);
    needed = features.get();
    phase = Clock::now();
    if (needed == kNoFeatures) return gpu;
  }
  gpu.context->pipelines().get({.shading = o.shading,
                                .topology = scene::Topology::Triangles,
                                .samples = gpu.device->supportedSamples(o.msaa),
                                .features = needed});
  gpu.pipelineSeconds += secondsSince(phase);
  return gpu;
}

int renderOffscreen(const Options& o, OffscreenGpu gpu, scene::World& world, PhaseTimes& times) {
  std::string error;
  std::unique_ptr<FrameWriter> writer = FrameWriter::open(o.output, o.width * (o.shadingAll ? 3 : 1), o.height, o.fps, &error);
  if (!writer) return fail(kExitUsage, error);

  times.device += gpu.deviceSeconds;
  times.pipelines += gpu.pipelineSeconds;
  const bool progress = o.frames > 1 && !o.quiet && isatty(STDERR_FILENO);
  int code = renderFrames(o, *gpu.device, *gpu.context, world, *writer, times, progress);
  if (code != kExitOk) return code;
  const uint32_t validationMessages = gpu.device->validationMessages();
  // With the validation layer, which checks that everything is destroyed, the device is torn
  // down while the writer encodes the last picture; without it the process exits once the
  // picture is written, with no teardown at all (process_exit.h).
  const bool teardown = o.validation;
  if (teardown) {
    gpu.context.reset();
    gpu.device.reset();
  } else {
    gpu.context->pipelines().saveCache();
  }
  bool written = writer->finish(&error);
  times.png += writer->encodeSeconds();
  if (o.stats) printPhaseTimes(std::cerr, times, o.scene);
  if (!written) return fail(kExitOutputError, error);
  if (o.validation && validationMessages > 0)
    return fail(kExitDeviceError, std::to_string(validationMessages) + " Vulkan validation message(s)");
  if (!teardown) exitWithoutTeardown(kExitOk, o.stats);
  return kExitOk;
}
