// Grouping nodes beyond Group and Transform (ISO/IEC 19775-1, 10, 15, 21, 25, 32) and Inline
// (9.4.2). Kept apart from nodes.h so node families can grow without touching one file.
#pragma once
#include "x3d/nodes.h"

namespace x3d {

// Collision (23.4.2): draws its children; `proxy` is only for collision, never drawn.
struct Collision : GroupingNode {
  NodePtr proxy;
};
// 9.4.1: a link; the picture is its children. A click on them (the window) opens the first url
// that is a local file, or binds a Viewpoint ("#name", "file.x3d#name").
struct Anchor : GroupingNode {
  std::vector<std::string> url, parameter;
  std::string description;
};
struct StaticGroup : GroupingNode {};  // 10.4.3: a Group whose children never change

// Switch (10.4.4): draws children[whichChoice]; -1 or out of range draws nothing.
struct Switch : GroupingNode {
  int32_t whichChoice = -1;
};
// LOD (25.4.1): level i is drawn while range[i-1] <= d < range[i], d the distance from the
// viewer to `center` in the LOD's coordinate system; an empty range draws the first level.
struct LOD : GroupingNode {
  glm::vec3 center{0.0f};
  std::vector<float> range;
  bool forceTransitions = false;  // a hint for browsers that blend; ignored
};
// Billboard (10.4.1): its local Z turns towards the viewer about axisOfRotation; 0 0 0 turns
// it fully, its local Y along the viewer's up.
struct Billboard : GroupingNode {
  glm::vec3 axisOfRotation{0, 1, 0};
};

// CADGeometry (32): grouping nodes of CAD exports. CADPart places its children like a
// Transform; CADFace holds one `shape` (kept in children so traversal sees one list).
struct CADAssembly : GroupingNode {};
struct CADLayer : GroupingNode {};
struct CADPart : Transform {};
struct CADFace : GroupingNode {};

// Inline (9.4.2): the parser loads the first url that reads as an X3D file (relative to the
// including file) when `load` is TRUE; its Scene's root nodes become `children`.
struct Inline : GroupingNode {
  std::vector<std::string> url;
  bool load = true;
};

// Layering (35). A LayerSet among the root nodes draws layers in `order`: index 0 is the root
// nodes themselves (layer 0), k is layers[k - 1]. Each layer binds its own Viewpoint,
// NavigationInfo, Background and Fog, lights only itself, and is drawn over the ones before it
// with its depth cleared, inside its Viewport.
struct Viewport : GroupingNode {  // 35.4.4: also a group; clipBoundary is left right bottom top
  std::vector<float> clipBoundary{0.0f, 1.0f, 0.0f, 1.0f};
};
struct Layer : GroupingNode {
  bool isPickable = true;
  bool visible = true;  // X3D 4: FALSE draws nothing of it
  std::shared_ptr<Viewport> viewport;
};
struct LayerSet : Node {
  int32_t activeLayer = 0;  // the layer the viewer navigates (0: layer 0)
  std::vector<int32_t> order{0};
  std::vector<std::shared_ptr<Layer>> layers;
};

}  // namespace x3d
