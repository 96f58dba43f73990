// Layering (X3D 35) for flatten: which of a LayerSet's layers are drawn, in what order, and
// which one the viewer navigates; and where on the picture a layer is drawn.
#pragma once
#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "x3d/diagnostics.h"
#include "x3d/nodes.h"
#include "x3d/nodes_grouping.h"

namespace scene {

// The LayerSet that lays out the scene: the last one among the root nodes, as X_ITE takes it
// (a LayerSet inside a group is not a root node and is ignored); none: the scene is one layer.
const x3d::LayerSet* sceneLayerSet(const std::vector<x3d::NodePtr>& roots);

// What flatten makes of a LayerSet. A layer is named by its LayerSet index: 0 is layer 0 (the
// root nodes), k is layers[k - 1]; `layers` lists each one flattened once, in order of first
// use, and DrawList::layers follows it.
inline constexpr size_t kMaxDrawnLayers = 64;
struct LayerPlan {
  std::vector<uint32_t> layers;  // LayerSet indices
  std::vector<uint32_t> order;   // into layers, bottom first
  uint32_t active = 0;           // into layers
};

// Entries of `order` out of range and activeLayer out of range warn at the LayerSet's line; a
// layer with visible FALSE is not drawn. Each entry is a pass over the picture (a layer may be
// drawn twice), so past kMaxDrawnLayers entries the rest are skipped with one warning: 20,000
// entries took 5 s to draw. An activeLayer that names no layer leaves the viewer
// on the topmost layer drawn (X_ITE then navigates none).
LayerPlan planLayers(const x3d::LayerSet& set, x3d::Diagnostics& diagnostics);

// The children of the layer with LayerSet index k (layer 0: the root nodes).
const std::vector<x3d::NodePtr>& layerChildren(const x3d::LayerSet& set, uint32_t k,
                                               const std::vector<x3d::NodePtr>& roots);

// The pixels a layer covers in a width x height picture, as X_ITE rounds them (floor of each
// edge): x from the left, yDown from the top (the probe's), yUp from the bottom (the
// renderer's upside-down framebuffer).
struct PixelRect {
  uint32_t x = 0, yDown = 0, yUp = 0, width = 0, height = 0;
};
PixelRect layerPixels(glm::vec4 viewport, uint32_t width, uint32_t height);

// A layer's Viewport.clipBoundary as left, right, bottom, top, each clamped to [0, 1] as X_ITE
// clamps them (a missing entry is the default's); no Viewport: the whole picture.
glm::vec4 layerViewport(const x3d::Layer* layer);

}  // namespace scene
