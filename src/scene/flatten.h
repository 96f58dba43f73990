// Node graph -> DrawList: walks the scene with a transform stack, turns geometry into meshes
// (shared between USEs), lights into world-space instances with X3D scoping, and binds the
// first Viewpoint and NavigationInfo.
#pragma once
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "base/url_resolver.h"
#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// What one flatten keeps for the next flatten of the same scene (the frames of an animation):
// the meshes and the decoded textures. A geometry node's mesh is rebuilt only when it, or a
// node in its fields (Coordinate, Normal, Color...), is in FlattenOptions::changed.
struct FlattenCache {
  std::unordered_map<const x3d::Node*, Mesh> meshes;                      // by geometry node
  std::unordered_map<const x3d::Node*, std::optional<Texture>> textures;  // by ImageTexture
  // Indices into the last DrawList's meshes whose contents differ from the list before it:
  // built afresh, or now another geometry's mesh at that index (an LOD changed level).
  std::vector<uint32_t> rebuilt;
  std::vector<const x3d::Node*> meshGeometry;  // the geometry node of each mesh, last list
};

struct FlattenOptions {
  std::optional<bool> headlight;  // overrides NavigationInfo.headlight when set
  FlattenCache* cache = nullptr;  // none: build everything
  const std::unordered_set<const x3d::Node*>* changed = nullptr;  // since the cache was filled
  // Where LOD and Billboard see the viewer from (a window's moved camera). None: the bound
  // Viewpoint's camera, which a first pass finds; a list that is view dependent and was made
  // for another camera is then made again for that one.
  std::optional<Camera> viewer;
  // Past either limit flatten() stops with an error and returns an empty DrawList, so runaway
  // USE fan-out fails quickly instead of exhausting memory. Triangles count every instance
  // (lines and points too); instances are node visits, Shapes, groups and lights alike.
  uint64_t maxTriangles = 50'000'000;
  uint64_t maxInstances = 2'000'000;
  // Where ImageTexture urls and FontStyle font files may be read from (--root).
  base::UrlResolver urls;
  // --view-all: the camera moved back along its own direction until the scene's bounds fit
  // the view (as x3d-image -a); also done for a Scene::frameByBounds file without Viewpoints.
  bool viewAll = false;
};

DrawList flatten(const x3d::Scene& scene, const FlattenOptions& options,
                 x3d::Diagnostics& diagnostics);

// The NavigationInfo headlight for a camera, as a world-space light. The renderer adds it per
// frame (DrawList::headlight), so it follows a moving camera without a new flatten.
LightInstance headlightFor(const Camera& camera);

// A DirectionalLight, PointLight or SpotLight placed by worldFromLocal, with its shadow
// fields clamped as X_ITE clamps them (shadows FALSE: shadowIntensity 0).
LightInstance lightInstance(const x3d::LightNode& light, const glm::mat4& worldFromLocal);

// An SFRotation (axis, angle) as a matrix; identity for a zero axis or angle.
glm::mat4 rotationMatrix(const glm::vec4& axisAngle);

// The camera of a Viewpoint or OrthoViewpoint placed by worldFromLocal (23.4.5): a fieldOfView
// outside (0, pi) becomes pi/4, an OrthoViewpoint box without min < max -1 -1 1 1; nullopt when
// the position or orientation makes inf or NaN. Each is a warning in `diag` when one is given.
std::optional<Camera> viewpointCamera(const x3d::Viewpoint& viewpoint, const glm::mat4& worldFromLocal,
                                      x3d::Diagnostics* diag = nullptr);

// A Fog in the world (24.4.2): its visibilityRange in world units; visibilityRange 0 is no fog,
// an unknown fogType LINEAR with a warning.
Fog fogInWorld(const x3d::Fog& fog, const glm::mat4& worldFromLocal, x3d::Diagnostics& diag);

// X3D Transform: T * C * R * SR * S * -SR * -C (10.4.4).
glm::mat4 transformMatrix(const x3d::Transform& t);

}  // namespace scene
