// vkx3d: X3D scene -> Vulkan -> PNG or a preview window. Wiring only.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <future>
#include <system_error>
#include <iostream>

#include "app/batch.h"
#include "app/frame_writer.h"
#include "app/diff_command.h"
#include "app/options.h"
#include "app/preview.h"
#include "app/process_exit.h"
#include "app/process_memory.h"
#include "app/sequence.h"
#include "app/stats.h"
#include "gpu/device.h"
#include "gpu/offscreen.h"
#include "gpu/shader_features.h"
#include "gpu/window.h"
#include "scene/world.h"

namespace {

void report(const x3d::Diagnostics& diagnostics, bool quiet) {
  for (const x3d::Diagnostic& d : diagnostics.items)
    if (!quiet || d.severity == x3d::Severity::Error) std::cerr << d.format() << "\n";
}

int fail(int code, const std::string& message) {
  std::cerr << "vkx3d: error: " << message << "\n";
  return code;
}

}  // namespace

// main() without the last-resort catch below.
static int run(int argc, char** argv, bool& stats) {
  // `vkx3d diff A.png B.png`: a subcommand with its own options and exit codes.
  if (argc > 1 && std::strcmp(argv[1], "diff") == 0) return runDiff(argc - 1, argv + 1);
  ParsedOptions parsed = parseOptions(argc, argv);
  if (!parsed.error.empty()) {
    std::cerr << "vkx3d: error: " << parsed.error << "\nTry 'vkx3d --help'.\n";
    return kExitUsage;
  }
  const Options& o = parsed.options;
  stats = o.stats;
  if (o.help) return std::cout << helpText(), kExitOk;
  if (o.version) return std::cout << "vkx3d " VKX3D_VERSION "\n", kExitOk;
  if (o.batch()) return runBatch(o);
  if (o.skipExisting && outputComplete(o.output, o.frames)) {
    if (!o.quiet) std::cerr << "vkx3d: " << o.output << " exists, not rendered (--skip-existing)\n";
    return kExitOk;
  }

  // The device starts on a thread while the scene is read; a scene error still comes first
  // (the future's destructor waits for the thread, and drops what it threw).
  std::promise<uint32_t> featuresPromise;
  std::shared_future<uint32_t> features = featuresPromise.get_future().share();
  std::future<OffscreenGpu> gpuStart;
  if (o.offscreen) {
    try {
      gpuStart = std::async(std::launch::async, [&o, features] { return startOffscreen(o, features); });
    } catch (const std::system_error&) {  // no thread to spare: start it when it is needed
    }
  }
  // Declared after gpuStart, so it is destroyed first: a return before the features are known
  // releases the thread (which makes no pipeline) before gpuStart's destructor waits for it.
  struct FeaturesGuard {
    std::promise<uint32_t>& promise;
    bool set = false;
    void operator()(uint32_t value) { promise.set_value(value), set = true; }
    ~FeaturesGuard() {
      if (!set) promise.set_value(kNoFeatures);
    }
  } setFeatures{featuresPromise};

  // The scene at --time (animation.h says how a time is evaluated without stepping from 0).
  // One offscreen picture flattens once and keeps no copy of its meshes.
  std::unique_ptr<scene::World> world = scene::World::loadFile(o.scene, worldSettings(o));
  PhaseTimes times{.parse = world->parseSeconds(), .flatten = world->flattenSeconds()};
  report(world->diagnostics(), o.quiet);
  if (!world->ok()) return kExitSceneError;  // unreadable, or a limit was exceeded
  setFeatures(gpu::shaderFeatures(world->drawList()));

  try {
    if (o.offscreen)
      return renderOffscreen(o, gpuStart.valid() ? gpuStart.get() : startOffscreen(o, features), *world,
                             times);
    return runPreview(o, *world);
  } catch (const gpu::Error& e) {
    return fail(kExitDeviceError, e.what());
  } catch (const std::bad_alloc&) {
    return fail(kExitDeviceError, "out of memory while rendering");
  } catch (const std::exception& e) {
    return fail(kExitDeviceError, std::string("internal error: ") + e.what());
  }
}

// Every exception ends in a documented exit code with one line (README, --help): running out
// of memory before the GPU step is the scene's doing (2), anything else uncaught is a bug (5).
int main(int argc, char** argv) {
  const auto start = Clock::now();
  noteProcessStart();
  keepFreedMemory();
  try {
    bool stats = false;
    int code = run(argc, argv, stats);
    if (stats) printWallTime(std::cerr, secondsSince(start));
    return code;
  } catch (const std::bad_alloc&) {
    return fail(kExitSceneError, "out of memory while reading the scene (see --max-triangles "
                                 "and --max-instances)");
  } catch (const std::exception& e) {
    return fail(kExitInternal, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(kExitInternal, "internal error: an unknown exception");
  }
}
