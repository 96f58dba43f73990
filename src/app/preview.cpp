#include "app/preview.h"

#include <iostream>
#include <memory>

#include "app/file_watch.h"
#include "gpu/window.h"

namespace {

void report(const x3d::Diagnostics& diagnostics, bool quiet) {
  for (const x3d::Diagnostic& d : diagnostics.items)
    if (!quiet || d.severity == x3d::Severity::Error) std::cerr << d.format() << "\n";
}

}  // namespace

int runPreview(const Options& o, scene::World& first) {
  scene::World* current = &first;
  std::string shownFile = o.scene;  // an Anchor may open another
  std::unique_ptr<scene::World> loaded;  // the last good reload, if any
  FileWatch watch(o.scene);
  // A flatten after the first that fails (a limit exceeded) says so once; the window keeps
  // showing the empty list it made until the next change.
  auto shown = [&](const scene::WorldUpdate& update) -> const scene::DrawList* {
    if (update.error) std::cerr << update.error->format() << "\n";
    return update.changed ? &current->drawList() : nullptr;
  };

  // Plays the animation in real time from --time: each frame animates the graph, and only a
  // frame where something changed flattens again (meshes from the cache).
  auto animate = [&](double seconds, std::vector<uint32_t>* rebuilt) -> const scene::DrawList* {
    scene::WorldUpdate update = current->goTo(o.time + seconds);
    *rebuilt = update.rebuilt;
    return shown(update);
  };
  // The reload keeps the first load's settings (--max-triangles and the rest); a file that
  // no longer loads leaves the last good scene on screen.
  auto reload = [&]() -> const scene::DrawList* {
    std::unique_ptr<scene::World> next = scene::World::loadFile(shownFile, current->settings());
    report(next->diagnostics(), o.quiet);
    if (!next->ok()) {
      std::cerr << "vkx3d: error: reloading " << shownFile << " failed; the last good scene stays\n";
      return nullptr;
    }
    // LOD and Billboard keep following the navigated camera, as they did before the reload.
    if (current->viewer()) next->viewFrom(current->viewer());
    loaded = std::move(next);  // the previous World goes: the window holds no pointer into it
    current = loaded.get();
    return &current->drawList();
  };

  gpu::WindowSettings settings{.title = "vkx3d - " + o.scene,
                               .width = o.width,
                               .height = o.height,
                               .shading = o.shading,
                               .toneMapping = o.toneMapping,
                               .exposure = o.exposure,
                               .oit = o.oit,
                               .msaa = o.msaa,
                               .deviceName = o.device,
                               .validation = o.validation,
                               .quiet = o.quiet,
                               .sceneOptions = {.textureFilter = o.textureFilter},
                               .maxFrames = o.frames,
                               .script = o.script,
                               .screenshot = o.screenshot,
                               .reload = reload};
  settings.animate = animate;
  settings.reflattenFor = [&](const std::optional<scene::Camera>& camera,
                              std::vector<uint32_t>* rebuilt) -> const scene::DrawList* {
    scene::WorldUpdate update = current->viewFrom(camera);
    *rebuilt = update.rebuilt;
    shown(update);
    return &current->drawList();
  };
  // An Anchor's file replaces the scene (its own settings as the first load's); one that does
  // not load leaves the scene shown.
  settings.followLink = [&](std::string* viewpoint) -> const scene::DrawList* {
    std::optional<scene::World::Link> link = current->takeLink();
    if (!link) return nullptr;
    if (!link->error.empty()) {
      std::cerr << link->error << "\n";
      return nullptr;
    }
    *viewpoint = link->viewpoint;
    if (link->file.empty()) return nullptr;
    std::unique_ptr<scene::World> next = scene::World::loadFile(link->file, current->settings());
    report(next->diagnostics(), o.quiet);
    if (!next->ok()) {
      std::cerr << "vkx3d: error: the Anchor's " << link->file << " does not load; the scene stays\n";
      viewpoint->clear();
      return nullptr;
    }
    if (!o.quiet) std::cout << "vkx3d: Anchor: opened " << link->file << std::endl;
    shownFile = link->file;
    loaded = std::move(next);
    current = loaded.get();
    return &current->drawList();
  };
  settings.keyboard = [&current](const scene::KeyInput& key) { return current->key(key); };
  settings.pointer = [&current](uint32_t x, uint32_t y, uint32_t width, uint32_t height, bool pressed,
                                const std::optional<scene::Camera>& viewer) {
    return current->pointer(x, y, width, height, pressed, viewer);
  };
  // A reload may start or end an animation: the window asks, to sleep while the scene is still.
  settings.animated = [&current] { return current->animates(); };
  if (watch.active()) settings.fileChanged = [&watch] { return watch.changed(); };
  return gpu::runWindow(first.drawList(), settings);
}
