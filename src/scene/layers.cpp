#include "scene/layers.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace scene {

const x3d::LayerSet* sceneLayerSet(const std::vector<x3d::NodePtr>& roots) {
  const x3d::LayerSet* found = nullptr;
  for (const x3d::NodePtr& root : roots)
    if (root && root->kind == x3d::NodeKind::LayerSet) found = static_cast<const x3d::LayerSet*>(root.get());
  return found;
}

LayerPlan planLayers(const x3d::LayerSet& set, x3d::Diagnostics& diagnostics) {
  LayerPlan plan;
  const auto count = static_cast<int64_t>(set.layers.size());
  auto slotOf = [&](uint32_t k) {
    auto it = std::find(plan.layers.begin(), plan.layers.end(), k);
    if (it == plan.layers.end()) it = plan.layers.insert(it, k);
    return static_cast<uint32_t>(it - plan.layers.begin());
  };
  bool warned = false;
  for (int32_t index : set.order) {
    if (index < 0 || index > count) {
      if (!warned)
        diagnostics.warning(set.loc, "<LayerSet> order names layer " + std::to_string(index) + ", but it has " +
                                         std::to_string(count) + " layers (0 is the root nodes); skipped");
      warned = true;
      continue;
    }
    if (index > 0 && !set.layers[index - 1]->visible) continue;
    if (plan.order.size() == kMaxDrawnLayers) {
      diagnostics.warning(set.loc, "<LayerSet> order draws more than " + std::to_string(kMaxDrawnLayers) +
                                       " layers; the rest are not drawn");
      break;
    }
    plan.order.push_back(slotOf(static_cast<uint32_t>(index)));
  }
  if (set.activeLayer >= 0 && set.activeLayer <= count) {
    plan.active = slotOf(static_cast<uint32_t>(set.activeLayer));
  } else {
    diagnostics.warning(set.loc, "<LayerSet> activeLayer " + std::to_string(set.activeLayer) +
                                     " names no layer; the viewer navigates the topmost layer drawn");
    plan.active = plan.order.empty() ? slotOf(0) : plan.order.back();
  }
  return plan;
}

const std::vector<x3d::NodePtr>& layerChildren(const x3d::LayerSet& set, uint32_t k,
                                               const std::vector<x3d::NodePtr>& roots) {
  return k == 0 ? roots : set.layers[k - 1]->children;
}

PixelRect layerPixels(glm::vec4 viewport, uint32_t width, uint32_t height) {
  auto edge = [](float fraction, uint32_t size) { return uint32_t(std::floor(double(fraction) * size)); };
  const uint32_t left = edge(viewport[0], width), right = edge(viewport[1], width);
  const uint32_t bottom = edge(viewport[2], height), top = edge(viewport[3], height);
  PixelRect r{.x = left, .yUp = bottom};
  r.width = right > left ? right - left : 0;
  r.height = top > bottom ? top - bottom : 0;
  r.yDown = height - std::max(top, bottom);
  return r;
}

glm::vec4 layerViewport(const x3d::Layer* layer) {
  glm::vec4 bounds(0.0f, 1.0f, 0.0f, 1.0f);
  if (!layer || !layer->viewport) return bounds;
  const std::vector<float>& clip = layer->viewport->clipBoundary;
  for (size_t i = 0; i < std::min<size_t>(clip.size(), 4); ++i)
    bounds[int(i)] = std::isfinite(clip[i]) ? std::clamp(clip[i], 0.0f, 1.0f) : bounds[int(i)];
  return bounds;
}

}  // namespace scene
