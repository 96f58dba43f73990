// Offscreen rendering of one picture or a sequence of frames of an animated scene, in one
// process: one device, one OffscreenContext (pipelines, target, readback), one GpuScene
// updated in place from frame to frame.
#pragma once
#include "options.h"
#include "scene/animation.h"
#include "scene/flatten.h"
#include "x3d/nodes.h"

// `first` is the DrawList of the first frame (at o.time), flattened with `cache` when there are
// more frames; for one picture without probes its meshes' vertices and indices are freed once
// they are on the device. Returns the exit code.
int renderOffscreen(const Options& o, x3d::Scene& scene, scene::Animation& animation,
                    scene::FlattenCache& cache, scene::DrawList& first);
