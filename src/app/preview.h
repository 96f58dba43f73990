// The preview window's wiring: the scene main loaded, the animation callback, and the reload
// (R, or the file changing on disk) that loads the file again with the same settings. gpu/
// sees DrawLists only.
#pragma once
#include "app/options.h"
#include "scene/world.h"

// `world` is the scene at o.time, as main loaded it; returns the exit code.
int runPreview(const Options& o, scene::World& world);
