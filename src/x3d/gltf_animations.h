// glTF animations (glTF 3.11) as X3D's, the way X_ITE makes them: per animation a TimeSensor
// (cycleInterval the last keyframe time, loop FALSE) in a Group with one interpolator per
// channel, ROUTEd fraction -> interpolator -> the node's Transform field, and the TimeSensor
// EXPORTed as "Timer1", "Timer2"... Nothing starts them: X3D content written for X_ITE
// IMPORTs the timers from the Inline to play them, and so does content for vkx3d.
#pragma once
#include <map>
#include <set>
#include <string>

#include "x3d/gltf_tree.h"
#include "x3d/tiny_gltf.h"

namespace x3d::detail::gltf {

// The nodes some channel targets (they need DEF names to be routed to).
std::set<int> animatedNodes(const tinygltf::Model& model);
// The meshes whose morph target weights some channel animates.
std::set<int> meshesWithAnimatedWeights(const tinygltf::Model& model);

// A primitive's morph targets (glTF 3.7.2.2) for the animations of its mesh's weights: its
// Coordinate and Normal (DEF names; "" when it has no normals), their values without any
// weight, and each target's displacements.
struct Morph {
  std::string coordinate, normal;
  std::vector<float> positions, normals;
  std::vector<std::vector<float>> positionDeltas, normalDeltas;  // per target; empty: none
};
using MeshMorphs = std::map<int, std::vector<Morph>>;  // mesh index -> its primitives'

// The base plus each target's displacements times its weight (a missing weight is 0).
std::vector<float> morphed(const std::vector<float>& base, const std::vector<std::vector<float>>& deltas,
                           const float* weights, size_t weightCount);

// Appends to `scene` each animation's Group, its ROUTEs and EXPORT. `nodeDefs` names the
// Transform of each node that was written; `morphs` the morph targets of the meshes whose
// weights are animated (routed as a CoordinateInterpolator and a NormalInterpolator).
void addAnimations(const tinygltf::Model& model, TreeWriter& tree, const std::map<int, std::string>& nodeDefs,
                   const MeshMorphs& morphs, syntax::Element& scene);

}  // namespace x3d::detail::gltf
