// --stats: where a run's time goes, phase by phase, printed to stderr. Each phase is timed
// once around its whole step (a few clock reads per scene or frame), never inside a loop.
//
// Format, one line per phase (README "Phase times"):
//   vkx3d: stats: PHASE MILLISECONDS ms SCOPE
// PHASE is one of parse, flatten, device, pipelines, upload, first-frame, later-frames,
// readback, png, gpu-shadow-maps, gpu-cube-captures, gpu-main-pass, wall; SCOPE is the scene's path, or `total` for the sums over a run (a batch's
// scenes plus its one device start; `wall` is the whole process, start to end).
#pragma once
#include <chrono>
#include <ostream>
#include <string>

struct PhaseTimes {
  double parse = 0, flatten = 0;  // seconds
  double device = 0;              // Vulkan instance and device
  double pipelines = 0;           // layouts, the pipeline cache, and each pipeline made
  double upload = 0;              // GpuScene: buffers, textures, descriptors
  double firstFrame = 0;          // recording, drawing and copying out the first frame
  double laterFrames = 0;         // the frames after it (animate, flatten, update, render)
  double readback = 0;            // the mapped picture to an RGB image, every frame
  double png = 0;                 // encoding and writing, on the writer's thread(s)
  // GPU time of every frame's passes, by timestamps (gpu::OffscreenContext::RenderTimes).
  double gpuShadowMaps = 0, gpuEnvironmentFilter = 0, gpuCubeCaptures = 0, gpuMainPass = 0;
  PhaseTimes& operator+=(const PhaseTimes& o);
};

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The phase lines for one scope (not `wall`).
void printPhaseTimes(std::ostream& out, const PhaseTimes& times, const std::string& scope);
// vkx3d: stats: wall MILLISECONDS ms total
void printWallTime(std::ostream& out, double seconds);
