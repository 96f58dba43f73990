// Helpers shared by the geometry that is built as a Mesh directly rather than through Polygons
// (Geometry2D, point and line sets): a vertex/primitive appender and a per-node problem list.
#pragma once
#include <initializer_list>
#include <string>
#include <vector>

#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// 2D geometry faces +Z (X3D 14.2); lines and points are unlit, so their normal is unused.
constexpr glm::vec3 kFrontNormal{0, 0, 1};

class MeshBuilder {
 public:
  explicit MeshBuilder(Topology topology) { mesh_.topology = topology; }

  uint32_t vertex(glm::vec3 position, glm::vec2 texCoord = glm::vec2(0.0f),
                  glm::vec4 color = glm::vec4(1.0f)) {
    return mesh_.addVertex({.position = position,
                            .normal = kFrontNormal,
                            .faceNormal = kFrontNormal,
                            .color = color,
                            .texCoord = texCoord});
  }
  // Indices of one point, line segment or triangle (as many as the topology takes).
  void primitive(std::initializer_list<uint32_t> corners) {
    mesh_.indices.insert(mesh_.indices.end(), corners.begin(), corners.end());
  }
  Mesh& mesh() { return mesh_; }
  Mesh finish() {
    mesh_.computeBounds();
    return std::move(mesh_);
  }

 private:
  Mesh mesh_;
};

// What is wrong with one node's input, reported as a single warning at the node's line so that
// a long bad list does not bury the rest of the output.
class Problems {
 public:
  explicit Problems(const x3d::Node& node) : node_(node) {}
  void add(std::string problem) { problems_.push_back(std::move(problem)); }
  void report(x3d::Diagnostics& diagnostics) const {
    if (problems_.empty()) return;
    std::string message = "<" + std::string(node_.typeName) + ">: ";
    for (size_t i = 0; i < problems_.size(); ++i) message += (i ? "; " : "") + problems_[i];
    diagnostics.warning(node_.loc, std::move(message));
  }

 private:
  const x3d::Node& node_;
  std::vector<std::string> problems_;
};

}  // namespace scene
