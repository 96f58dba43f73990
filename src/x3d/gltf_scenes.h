// What the glTF front end asks of a model's scenes (glTF 3.5) before it writes them: which one
// is drawn, which nodes several scenes share (they are USEd), whether a scene holds a camera.
#pragma once
#include <cstddef>
#include <set>
#include <vector>

#include "x3d/tiny_gltf.h"

namespace x3d::detail::gltf {

// The scene drawn: `scene`, else scene 0 (the model has at least one).
size_t drawnScene(const tinygltf::Model& model);
// Without scenes: every node that is no other node's child.
std::vector<int> parentlessNodes(const tinygltf::Model& model);
// The nodes where a scene reaches a tree an earlier scene holds (glTF lets scenes share
// nodes): they need a DEF name, for the USE of each later scene.
std::set<int> nodesInSeveralScenes(const tinygltf::Model& model);
// Whether a node of the scene's trees has a camera the model has.
bool holdsACamera(const tinygltf::Model& model, const tinygltf::Scene& scene);

}  // namespace x3d::detail::gltf
