#include "app/stats.h"

#include <cstdio>

PhaseTimes& PhaseTimes::operator+=(const PhaseTimes& o) {
  parse += o.parse;
  flatten += o.flatten;
  device += o.device;
  pipelines += o.pipelines;
  upload += o.upload;
  firstFrame += o.firstFrame;
  laterFrames += o.laterFrames;
  readback += o.readback;
  png += o.png;
  gpuShadowMaps += o.gpuShadowMaps;
  gpuEnvironmentFilter += o.gpuEnvironmentFilter;
  gpuCubeCaptures += o.gpuCubeCaptures;
  gpuMainPass += o.gpuMainPass;
  return *this;
}

namespace {
void printLine(std::ostream& out, const char* phase, double seconds, const std::string& scope) {
  char ms[32];
  std::snprintf(ms, sizeof ms, "%.3f", seconds * 1000.0);
  out << "vkx3d: stats: " << phase << " " << ms << " ms " << scope << "\n";
}
}  // namespace

void printPhaseTimes(std::ostream& out, const PhaseTimes& t, const std::string& scope) {
  printLine(out, "parse", t.parse, scope);
  printLine(out, "flatten", t.flatten, scope);
  printLine(out, "device", t.device, scope);
  printLine(out, "pipelines", t.pipelines, scope);
  printLine(out, "upload", t.upload, scope);
  printLine(out, "first-frame", t.firstFrame, scope);
  printLine(out, "later-frames", t.laterFrames, scope);
  printLine(out, "readback", t.readback, scope);
  printLine(out, "png", t.png, scope);
  printLine(out, "gpu-shadow-maps", t.gpuShadowMaps, scope);
  printLine(out, "gpu-environment-filter", t.gpuEnvironmentFilter, scope);
  printLine(out, "gpu-cube-captures", t.gpuCubeCaptures, scope);
  printLine(out, "gpu-main-pass", t.gpuMainPass, scope);
}

void printWallTime(std::ostream& out, double seconds) { printLine(out, "wall", seconds, "total"); }
