// PointSet, LineSet and IndexedLineSet (ISO/IEC 19775-1, Rendering component) as point and
// line meshes. X3D 4 draws them unlit: the Color node's colours, or else the Material's
// emissiveColor.
#include <string>
#include <vector>

#include "scene/geometry.h"
#include "scene/mesh_builder.h"

namespace scene {
namespace {

// One vertex of a set: indices into the Coordinate points and the Color colours (-1: none).
struct SetVertex {
  int32_t coord = -1;
  int32_t color = -1;
};
using Polyline = std::vector<SetVertex>;

bool validIndex(int32_t index, size_t size) {
  return index >= 0 && static_cast<size_t>(index) < size;
}

// The mesh of polylines (a vertex per polyline corner, so that per-polyline colours stay
// apart) or of single points. Coordinate indices are already checked; colours are dropped as
// a whole when an index misses the Color node.
Mesh setMesh(const x3d::PointOrLineSetNode& node, const std::vector<Polyline>& polylines,
             Topology topology, Problems& problems) {
  const std::vector<glm::vec3>& points = node.coord->point;
  const std::vector<glm::vec4>* colors = node.color ? &node.color->color : nullptr;
  if (colors) {
    bool missing = false;
    for (const Polyline& line : polylines)
      for (const SetVertex& v : line) missing |= !validIndex(v.color, colors->size());
    if (missing) colors = nullptr;
    if (missing)
      problems.add("the " + std::string(node.color->typeName) + " node has too few colours for " +
                   "its indices; colours are ignored");
  }

  MeshBuilder b(topology);
  b.mesh().hasColor = colors != nullptr;
  b.mesh().hasColorAlpha = colors && node.color->kind == x3d::NodeKind::ColorRGBA;
  for (const Polyline& line : polylines) {
    for (size_t i = 0; i < line.size(); ++i) {
      const SetVertex& v = line[i];
      uint32_t index = b.vertex(points[v.coord], glm::vec2(0.0f),
                                colors ? (*colors)[v.color] : glm::vec4(1.0f));
      if (topology == Topology::Points) b.primitive({index});
      else if (i > 0) b.primitive({index - 1, index});
    }
  }
  return b.finish();
}

Mesh pointSet(const x3d::PointSet& node, Problems& problems) {
  Polyline all;
  for (int32_t i = 0; i < static_cast<int32_t>(node.coord->point.size()); ++i)
    all.push_back({i, i});
  return setMesh(node, {all}, Topology::Points, problems);
}

// X3D LineSet: vertexCount[i] consecutive points make polyline i, each coloured per vertex.
Mesh lineSet(const x3d::LineSet& node, Problems& problems) {
  const size_t points = node.coord->point.size();
  std::vector<Polyline> polylines;
  size_t next = 0, shortCounts = 0, beyond = 0;
  for (int32_t count : node.vertexCount) {
    const size_t used = count > 0 ? static_cast<size_t>(count) : 0;
    if (count < 2) ++shortCounts;
    else if (next + used > points) ++beyond;
    else {
      Polyline line;
      for (size_t k = next; k < next + used; ++k)
        line.push_back({static_cast<int32_t>(k), static_cast<int32_t>(k)});
      polylines.push_back(std::move(line));
    }
    next += used;
  }
  if (shortCounts)
    problems.add(std::to_string(shortCounts) + " vertexCount value(s) below 2; those points " +
                 "are skipped");
  if (beyond)
    problems.add("vertexCount asks for " + std::to_string(next) + " points, the Coordinate has " +
                 std::to_string(points) + "; " + std::to_string(beyond) +
                 " polyline(s) beyond them dropped");
  return setMesh(node, polylines, Topology::Lines, problems);
}

// X3D IndexedLineSet: colours per vertex follow colorIndex position by position (coordIndex
// when it is empty); per polyline they take colorIndex[polyline] (the polyline's number when empty).
Mesh indexedLineSet(const x3d::IndexedLineSet& node, Problems& problems) {
  const size_t points = node.coord->point.size();
  const auto& coordIndex = node.coordIndex;
  const auto& colorIndex = node.colorIndex;
  auto colorOf = [&](size_t position, int32_t coord, int32_t polyline) -> int32_t {
    if (node.colorPerVertex)
      return colorIndex.empty() ? coord
                                : (position < colorIndex.size() ? colorIndex[position] : -1);
    return colorIndex.empty()
               ? polyline
               : (static_cast<size_t>(polyline) < colorIndex.size() ? colorIndex[polyline] : -1);
  };
  std::vector<Polyline> polylines;
  size_t shortLines = 0, badLines = 0;
  Polyline line;
  int32_t polylineNumber = 0;
  bool outside = false;
  for (size_t i = 0; i <= coordIndex.size(); ++i) {
    if (i == coordIndex.size() || coordIndex[i] == -1) {
      if (line.size() == 1) ++shortLines;
      else if (outside) ++badLines;
      else if (!line.empty()) polylines.push_back(line);
      if (!line.empty() || i < coordIndex.size()) ++polylineNumber;
      line.clear();
      outside = false;
      continue;
    }
    int32_t coord = coordIndex[i];
    outside |= !validIndex(coord, points);
    line.push_back({coord, colorOf(i, coord, polylineNumber)});
  }
  if (badLines)
    problems.add(std::to_string(badLines) + " polyline(s) index points outside the " +
                 std::to_string(points) + " Coordinate points; those polylines are dropped");
  if (shortLines)
    problems.add(std::to_string(shortLines) + " polyline(s) with fewer than 2 points dropped");
  return setMesh(node, polylines, Topology::Lines, problems);
}

std::optional<Mesh> dispatch(const x3d::PointOrLineSetNode& set, Problems& problems) {
  if (!set.coord) {
    problems.add("no Coordinate; nothing drawn");
    return Mesh{.topology = set.kind == x3d::NodeKind::PointSet ? Topology::Points : Topology::Lines};
  }
  switch (set.kind) {
    case x3d::NodeKind::PointSet: return pointSet(x3d::as<x3d::PointSet>(set), problems);
    case x3d::NodeKind::LineSet: return lineSet(x3d::as<x3d::LineSet>(set), problems);
    case x3d::NodeKind::IndexedLineSet: return indexedLineSet(x3d::as<x3d::IndexedLineSet>(set), problems);
    default: return std::nullopt;
  }
}

}  // namespace

std::optional<Mesh> pointOrLineSetMesh(const x3d::GeometryNode& geometry,
                                       x3d::Diagnostics& diagnostics) {
  using K = x3d::NodeKind;
  if (geometry.kind != K::PointSet && geometry.kind != K::LineSet && geometry.kind != K::IndexedLineSet)
    return std::nullopt;
  Problems problems(geometry);
  std::optional<Mesh> mesh = dispatch(x3d::as<x3d::PointOrLineSetNode>(geometry), problems);
  problems.report(diagnostics);
  return mesh;
}

}  // namespace scene
