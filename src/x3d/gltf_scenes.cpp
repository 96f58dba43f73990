#include "x3d/gltf_scenes.h"

#include <utility>

#include "x3d/front_end.h"

namespace x3d::detail::gltf {
namespace {

// Walks the scene's trees, depth first, to kMaxNodeNesting levels, skipping indices that
// name no node; `visit(node)` says whether to go on into the node's children.
template <class Visit>
void walk(const tinygltf::Model& model, const tinygltf::Scene& scene, Visit visit) {
  std::vector<std::pair<int, int>> open;  // node, depth
  for (int node : scene.nodes) open.push_back({node, 0});
  while (!open.empty()) {
    auto [node, depth] = open.back();
    open.pop_back();
    if (node < 0 || size_t(node) >= model.nodes.size() || depth >= kMaxNodeNesting) continue;
    if (visit(node))
      for (int child : model.nodes[size_t(node)].children) open.push_back({child, depth + 1});
  }
}

}  // namespace

size_t drawnScene(const tinygltf::Model& model) {
  return model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
}

std::vector<int> parentlessNodes(const tinygltf::Model& model) {
  std::vector<bool> isChild(model.nodes.size());
  for (const tinygltf::Node& n : model.nodes)
    for (int c : n.children)
      if (c >= 0 && size_t(c) < isChild.size()) isChild[size_t(c)] = true;
  std::vector<int> roots;
  for (size_t i = 0; i < isChild.size(); ++i)
    if (!isChild[i]) roots.push_back(int(i));
  return roots;
}

// A tree an earlier scene holds is not walked again, so each node is read once however many
// scenes share it (a file of many scenes that all hold one big tree costs no more than the tree).
std::set<int> nodesInSeveralScenes(const tinygltf::Model& model) {
  std::vector<int> firstScene(model.nodes.size(), -1);
  std::set<int> several;
  for (size_t i = 0; i < model.scenes.size(); ++i) {
    walk(model, model.scenes[i], [&](int node) {
      int& first = firstScene[size_t(node)];
      if (first == int(i)) return false;  // reached twice in this scene: the front end says so
      if (first >= 0) {
        several.insert(node);
        return false;
      }
      first = int(i);
      return true;
    });
  }
  return several;
}

bool holdsACamera(const tinygltf::Model& model, const tinygltf::Scene& scene) {
  std::set<int> reached;
  bool found = false;
  walk(model, scene, [&](int node) {
    const int camera = model.nodes[size_t(node)].camera;
    if (camera >= 0 && size_t(camera) < model.cameras.size()) found = true;
    return !found && reached.insert(node).second;
  });
  return found;
}

}  // namespace x3d::detail::gltf
