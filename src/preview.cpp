#include "preview.h"

#include <iostream>
#include <memory>

#include "file_watch.h"
#include "gpu/window.h"
#include "x3d/parser.h"

namespace {

// One parse of the file and what the window needs of it. The first comes from main; a
// reload makes a new one and keeps it only when it parsed without errors.
struct Loaded {
  x3d::ParseResult parsed;
  scene::Animation animation;
  scene::FlattenCache cache;
  scene::DrawList drawList;
};

struct Current {
  x3d::Scene* scene;
  scene::Animation* animation;
  scene::FlattenCache* cache;
  scene::DrawList* drawList;
};

}  // namespace

int runPreview(const Options& o, x3d::Scene& scene, scene::Animation& animation,
               scene::FlattenCache& cache, scene::DrawList& first) {
  Current current{&scene, &animation, &cache, &first};
  std::unique_ptr<Loaded> loaded;  // the last good reload, if any
  FileWatch watch(o.scene);

  // Plays the animation in real time from --time: each frame animates the graph, and only a
  // frame where something changed flattens again (meshes from the cache).
  std::optional<scene::Camera> viewer;  // where LOD and Billboard see from; none: the bound camera
  auto animate = [&](double seconds, std::vector<uint32_t>* rebuilt) -> const scene::DrawList* {
    if (!current.animation->animates()) return nullptr;
    scene::AnimateResult changes = scene::animate(*current.animation, o.time + seconds);
    if (changes.changed.empty()) return nullptr;
    x3d::Diagnostics again;  // reported once, when the scene was loaded
    *current.drawList = scene::flatten(*current.scene,
                                       {.headlight = o.headlight, .cache = current.cache,
                                        .changed = &changes.changed, .viewer = viewer},
                                       again);
    *rebuilt = current.cache->rebuilt;
    return current.drawList;
  };
  auto reload = [&]() -> const scene::DrawList* {
    auto next = std::make_unique<Loaded>();
    next->parsed = x3d::parseFile(o.scene);
    if (next->parsed.ok()) {
      next->animation = scene::prepareAnimation(next->parsed.scene, next->parsed.diagnostics);
      scene::animate(next->animation, o.time);
      next->drawList = scene::flatten(next->parsed.scene, {.headlight = o.headlight, .cache = &next->cache},
                                      next->parsed.diagnostics);
    }
    for (const x3d::Diagnostic& d : next->parsed.diagnostics.items)
      if (!o.quiet || d.severity == x3d::Severity::Error) std::cerr << d.format() << "\n";
    if (!next->parsed.ok()) {
      std::cerr << "vkx3d: error: reloading " << o.scene << " failed; the last good scene stays\n";
      return nullptr;
    }
    loaded = std::move(next);  // the previous Loaded goes: the window holds no pointer into it
    current = {&loaded->parsed.scene, &loaded->animation, &loaded->cache, &loaded->drawList};
    return current.drawList;
  };

  gpu::WindowSettings settings{.title = "vkx3d - " + o.scene,
                               .width = o.width,
                               .height = o.height,
                               .shading = o.shading,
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
    viewer = camera;
    x3d::Diagnostics again;  // reported once, when the scene was loaded
    *current.drawList = scene::flatten(
        *current.scene, {.headlight = o.headlight, .cache = current.cache, .viewer = viewer}, again);
    *rebuilt = current.cache->rebuilt;
    return current.drawList;
  };
  // A reload may start or end an animation: the window asks, to sleep while the scene is still.
  settings.animated = [&current] { return current.animation->animates(); };
  if (watch.active()) settings.fileChanged = [&watch] { return watch.changed(); };
  return gpu::runWindow(first, settings);
}
