// X3D geometry nodes -> Polygons: the composed sets (X3D 11.4, 13.3.6) here, the primitives in
// primitives.cpp, triangulation and normals in triangulate.cpp.
#include "scene/geometry.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "base/huge_pages.h"
#include "base/parallel.h"
#include "scene/multi_texture.h"

namespace scene {
namespace {

std::string tag(const x3d::Node& node) { return "<" + std::string(node.typeName) + ">"; }

// Meshes of at least this many corners are worked on in pieces, one per core.
constexpr size_t kParallelCorners = 300'000;

// X3D 13.3.6 default texture coordinates: S runs from 0 to 1 along the longest side of the
// bounding box of the points in use, T along the second longest, from 0 to its length over the
// longest (so the texture keeps its aspect). Ties go to X, then Y, as in X_ITE.
// One per point: the corners index them like the points.
void boundingBoxTexCoords(Polygons& p) {
  // A big mesh's corners and points in pieces, one per core.
  const unsigned pieces = p.corners.size() >= kParallelCorners ? parallelPieces() : 1;
  std::vector<Bounds> boxes(pieces);
  runPieces(pieces, [&](unsigned i) {
    auto [begin, end] = pieceRange(i, pieces, p.corners.size());
    Bounds piece;  // local: boxes[i] through the vector would be stored and reloaded each time
    for (size_t k = begin; k < end; ++k) piece.add(p.points[p.corners.coord(k)]);
    boxes[i] = piece;
  });
  Bounds box;
  for (const Bounds& b : boxes) box.add(b);
  if (box.empty()) {  // no corner uses a point
    p.texCoords.assign(p.points.size(), glm::vec2(0.0f));
    return;
  }
  glm::vec3 size = box.max - box.min;
  int s, t;
  if (size.x >= size.y && size.x >= size.z) s = 0, t = size.y >= size.z ? 1 : 2;
  else if (size.y >= size.x && size.y >= size.z) s = 1, t = size.x >= size.z ? 0 : 2;
  else s = 2, t = size.x >= size.y ? 0 : 1;
  const float scale = size[s] > 0.0f ? 1.0f / size[s] : 0.0f;
  reserveHuge(p.texCoords, p.points.size());
  p.texCoords.resize(p.points.size());
  runPieces(pieces, [&](unsigned piece) {
    auto [begin, end] = pieceRange(piece, pieces, p.points.size());
    for (size_t i = begin; i < end; ++i) {
      glm::vec3 d = p.points[i] - box.min;
      p.texCoords[i] = {d[s] * scale, d[t] * scale};
    }
  });
}

// Builds Polygons from a composed geometry node, checking every index and reporting problems
// once per node with a count.
class ComposedBuilder {
 public:
  ComposedBuilder(const x3d::ComposedGeometryNode& node, x3d::Diagnostics& diag)
      : node_(node), diag_(diag), texCoord_(explicitTexCoord(node)) {
    if (node.coord) {
      reserveHuge(out_.points, node.coord->point.size());
      out_.points = node.coord->point;
    }
    if (node.normal) out_.normals = node.normal->vector;
    if (node.color) {
      out_.colors = node.color->color;
      out_.colorAlpha = node.color->kind == x3d::NodeKind::ColorRGBA;
    }
    if (texCoord_) out_.texCoords = texCoord_->point;
    out_.normalPerVertex = node.normalPerVertex;
    // Only the indices of what the node gives; the default texture coordinates go like the points.
    out_.corners.keepIndices(node.normal != nullptr, node.color != nullptr, texCoord_ != nullptr);
  }

  bool hasTexCoord() const { return texCoord_ != nullptr; }

  // Room for what an index list of `entries` can make, so a big mesh is not grown and copied.
  void reserve(size_t entries) {
    out_.corners.reserve(entries);
    reserveHuge(out_.faceStart, entries / 3 + 2);
  }

  // Rules of the triangle and quad sets: normals and colours indexed like the points, or by face;
  // texture coordinates always like the points.
  Corner corner(int32_t coord, int32_t face) const {
    return {.coord = coord,
            .normal = node_.normalPerVertex ? coord : face,
            .color = node_.colorPerVertex ? coord : face,
            .texCoord = coord};  // TextureCoordinate or default ones: both indexed like the points
  }

  void addFace(std::span<const Corner> face) {
    const size_t first = cornerCount();
    out_.corners.append(face);
    endFace(first);
  }

  // A face is its corners appended one by one (addCorner) from corner `first` on, then kept
  // where they are (reversed for ccw FALSE: every front face CCW from here on) or taken back.
  // A big IndexedFaceSet is built so, without a copy of each face.
  void addCorner(const Corner& corner) { out_.corners.push_back(corner); }
  size_t cornerCount() const { return out_.corners.size(); }
  void endFace(size_t first) {
    if (!keep(first, out_.corners.size())) {
      out_.corners.truncate(first);
      return;
    }
    if (!node_.ccw) out_.corners.reverse(first, out_.corners.size());
    out_.faceStart.push_back(static_cast<uint32_t>(out_.corners.size()));
  }

  Polygons finish(float creaseAngle, bool convex = true) {
    std::string name = tag(node_);
    if (!node_.coord) diag_.warning(node_.loc, name + " has no Coordinate; nothing drawn");
    if (badCoordFaces_)
      diag_.warning(node_.loc, name + ": " + std::to_string(badCoordFaces_) +
                                   " face(s) index points outside the " +
                                   std::to_string(out_.points.size()) +
                                   " Coordinate points; those faces are dropped");
    if (shortFaces_)
      diag_.warning(node_.loc, name + ": " + std::to_string(shortFaces_) +
                                   " face(s) with fewer than 3 points dropped");
    if (badNormal_) {
      diag_.warning(node_.loc, name + ": the Normal node has too few vectors for its "
                                      "indices; normals are generated instead");
      out_.normals.clear();
    }
    if (badColor_) {
      diag_.warning(node_.loc, name + ": the Color node has too few colours for its "
                                      "indices; colours are ignored");
      out_.colors.clear();
    }
    if (badTexCoord_) {
      diag_.warning(node_.loc, name + ": the TextureCoordinate node has too few points for its "
                                      "indices; default texture coordinates are used instead");
      out_.corners.texCoordsLikePoints();  // its indices give way to the defaults' (the points')
    }
    if (!hasTexCoord() || badTexCoord_) out_.texCoords.clear(), out_.defaultTexCoords = true;
    out_.creaseAngle = creaseAngle;
    out_.convex = convex;
    return std::move(out_);
  }

 private:
  // Whether the face of corners [first, end) is drawn: 3 corners or more, and all its points
  // there. Counts the faces that are not, and notes the normal, colour and texture coordinate
  // indices that miss.
  bool keep(size_t first, size_t end) {
    if (end - first < 3) {
      ++shortFaces_;
      return false;
    }
    auto outside = [](int32_t i, size_t size) { return i < 0 || i >= static_cast<int32_t>(size); };
    const Corners& c = out_.corners;
    for (size_t k = first; k < end; ++k) {
      if (outside(c.coord(k), out_.points.size())) {
        ++badCoordFaces_;
        return false;
      }
      badNormal_ |= !out_.normals.empty() && outside(c.normal(k), out_.normals.size());
      badColor_ |= !out_.colors.empty() && outside(c.color(k), out_.colors.size());
      badTexCoord_ |= hasTexCoord() && outside(c.texCoord(k), out_.texCoords.size());
    }
    return true;
  }

  const x3d::ComposedGeometryNode& node_;
  x3d::Diagnostics& diag_;
  const x3d::TextureCoordinate* texCoord_;  // texCoord, or a MultiTextureCoordinate's first set
  Polygons out_;
  size_t shortFaces_ = 0, badCoordFaces_ = 0;
  bool badNormal_ = false, badColor_ = false, badTexCoord_ = false;
};

// The triangle and quad sets smooth over every face sharing a point (X_ITE uses pi; the spec
// leaves the angle to the browser). The non-indexed TriangleSet and QuadSet share no points, so
// they stay faceted; a strip or a fan shares its points between neighbouring triangles.
constexpr float kSmoothAll = x3d::kPi;

// Calls run(first, count) for each run of index between -1 separators.
template <class Run>
void forEachRun(const std::vector<int32_t>& index, Run run) {
  size_t start = 0;
  for (size_t i = 0; i <= index.size(); ++i) {
    if (i < index.size() && index[i] != -1) continue;
    if (i > start) run(index.data() + start, i - start);
    start = i + 1;
  }
}

// A strip of points: triangle k is (k, k+1, k+2), every odd one flipped to keep CCW.
void addStrip(ComposedBuilder& b, const int32_t* points, size_t count, int32_t& triangle) {
  for (size_t k = 0; k + 2 < count; ++k, ++triangle) {
    bool odd = k % 2 == 1;
    Corner face[] = {b.corner(points[odd ? k + 1 : k], triangle),
                     b.corner(points[odd ? k : k + 1], triangle),
                     b.corner(points[k + 2], triangle)};
    b.addFace(face);
  }
}

// A fan of points: triangle k is (0, k+1, k+2).
void addFan(ComposedBuilder& b, const int32_t* points, size_t count, int32_t& triangle) {
  for (size_t k = 1; k + 1 < count; ++k, ++triangle) {
    Corner face[] = {b.corner(points[0], triangle), b.corner(points[k], triangle),
                     b.corner(points[k + 1], triangle)};
    b.addFace(face);
  }
}

// TriangleStripSet and TriangleFanSet: runs of consecutive points, counts[i] points each.
template <class AddRun>
Polygons countedRuns(const x3d::ComposedGeometryNode& node, const std::vector<int32_t>& counts,
                     std::string_view countField, x3d::Diagnostics& diag, AddRun addRun) {
  ComposedBuilder b(node, diag);
  const int32_t points = node.coord ? static_cast<int32_t>(node.coord->point.size()) : 0;
  // 64-bit sums: a count like 2e9 must not overflow into a small (or negative) total.
  int64_t next = 0, wanted = 0;
  int32_t triangle = 0, tooShort = 0;
  for (int32_t count : counts) {
    wanted += std::max(count, 0);
    if (count < 3) {
      ++tooShort;
      next += std::max(count, 0);
      continue;
    }
    if (next + count > points) break;
    std::vector<int32_t> run(count);
    std::iota(run.begin(), run.end(), next);
    addRun(b, run.data(), run.size(), triangle);
    next += count;
  }
  std::string name = tag(node);
  if (tooShort)
    diag.warning(node.loc, name + ": " + std::to_string(tooShort) + " " +
                               std::string(countField) + " value(s) below 3 give no triangles");
  if (node.coord && wanted > points)
    diag.warning(node.loc, name + ": " + std::string(countField) + " adds up to " +
                               std::to_string(wanted) + " points but the Coordinate has " +
                               std::to_string(points) + "; the runs past its end are dropped");
  return b.finish(kSmoothAll);
}

// TriangleSet and QuadSet: every n consecutive points are one face.
Polygons groupsOfPoints(const x3d::ComposedGeometryNode& node, int32_t n, x3d::Diagnostics& diag) {
  ComposedBuilder b(node, diag);
  size_t points = node.coord ? node.coord->point.size() : 0;
  if (points % n)
    diag.warning(node.loc, tag(node) + " has " + std::to_string(points) +
                               " points, not a multiple of " + std::to_string(n) + "; the last " +
                               std::to_string(points % n) + " are ignored");
  b.reserve(points);
  std::vector<Corner> face(n);
  for (int32_t f = 0; f < static_cast<int32_t>(points / n); ++f) {
    for (int32_t k = 0; k < n; ++k) face[k] = b.corner(n * f + k, f);
    b.addFace(face);
  }
  return b.finish(kSmoothAll);
}

// IndexedTriangleSet and IndexedQuadSet: every n consecutive indices are one face.
Polygons groupsOfIndices(const x3d::ComposedGeometryNode& node, const std::vector<int32_t>& index,
                         int32_t n, x3d::Diagnostics& diag) {
  ComposedBuilder b(node, diag);
  if (index.size() % n)
    diag.warning(node.loc, tag(node) + " index has " + std::to_string(index.size()) +
                               " entries, not a multiple of " + std::to_string(n) +
                               "; the rest is ignored");
  b.reserve(index.size());
  std::vector<Corner> face(n);
  for (int32_t f = 0; f < static_cast<int32_t>(index.size() / n); ++f) {
    for (int32_t k = 0; k < n; ++k) face[k] = b.corner(index[n * f + k], f);
    b.addFace(face);
  }
  return b.finish(kSmoothAll);
}

// IndexedTriangleStripSet and IndexedTriangleFanSet: runs of indices separated by -1.
template <class AddRun>
Polygons indexedRuns(const x3d::ComposedGeometryNode& node, const std::vector<int32_t>& index,
                     x3d::Diagnostics& diag, AddRun addRun) {
  ComposedBuilder b(node, diag);
  int32_t triangle = 0;
  forEachRun(index, [&](const int32_t* run, size_t count) { addRun(b, run, count, triangle); });
  return b.finish(kSmoothAll);
}

Polygons indexedFaceSet(const x3d::IndexedFaceSet& node, x3d::Diagnostics& diag) {
  ComposedBuilder b(node, diag);
  // X3D 13.3.6: per-vertex normals/colours/texture coordinates follow their index position by
  // position (or coordIndex when empty); per-face ones take normalIndex[face] (or the face).
  auto pick = [](const std::vector<int32_t>& index, bool perVertex, size_t position,
                 int32_t coord, int32_t face) -> int32_t {
    if (perVertex) return index.empty() ? coord : (position < index.size() ? index[position] : -1);
    return index.empty() ? face : (static_cast<size_t>(face) < index.size() ? index[face] : -1);
  };
  const auto& coordIndex = node.coordIndex;
  b.reserve(coordIndex.size());  // so addCorner never reallocates
  int32_t faceNumber = 0;
  size_t first = b.cornerCount();  // where the face being read starts
  for (size_t i = 0; i <= coordIndex.size(); ++i) {
    if (i == coordIndex.size() || coordIndex[i] == -1) {
      const bool any = b.cornerCount() > first;
      if (any) b.endFace(first);
      if (any || i < coordIndex.size()) ++faceNumber;
      first = b.cornerCount();
      continue;
    }
    int32_t coord = coordIndex[i];
    // Only the indices the corners keep (ComposedBuilder: those of the nodes given); without a
    // TextureCoordinate the default ones are indexed like the points.
    Corner c{.coord = coord, .texCoord = coord};
    if (node.normal) c.normal = pick(node.normalIndex, node.normalPerVertex, i, coord, faceNumber);
    if (node.color) c.color = pick(node.colorIndex, node.colorPerVertex, i, coord, faceNumber);
    if (b.hasTexCoord()) c.texCoord = pick(node.texCoordIndex, true, i, coord, faceNumber);
    b.addCorner(c);
  }
  return b.finish(node.creaseAngle, node.convex);
}

Polygons anyPolygons(const x3d::GeometryNode& geometry, x3d::Diagnostics& diag) {
  using namespace x3d;
  switch (geometry.kind) {
    case NodeKind::IndexedFaceSet: return indexedFaceSet(as<IndexedFaceSet>(geometry), diag);
    case NodeKind::TriangleSet: return groupsOfPoints(as<TriangleSet>(geometry), 3, diag);
    case NodeKind::QuadSet: return groupsOfPoints(as<QuadSet>(geometry), 4, diag);
    case NodeKind::IndexedTriangleSet: {
      const auto& n = as<IndexedTriangleSet>(geometry);
      return groupsOfIndices(n, n.index, 3, diag);
    }
    case NodeKind::IndexedQuadSet: {
      const auto& n = as<IndexedQuadSet>(geometry);
      return groupsOfIndices(n, n.index, 4, diag);
    }
    case NodeKind::TriangleStripSet: {
      const auto& n = as<TriangleStripSet>(geometry);
      return countedRuns(n, n.stripCount, "stripCount", diag, addStrip);
    }
    case NodeKind::TriangleFanSet: {
      const auto& n = as<TriangleFanSet>(geometry);
      return countedRuns(n, n.fanCount, "fanCount", diag, addFan);
    }
    case NodeKind::IndexedTriangleStripSet: {
      const auto& n = as<IndexedTriangleStripSet>(geometry);
      return indexedRuns(n, n.index, diag, addStrip);
    }
    case NodeKind::IndexedTriangleFanSet: {
      const auto& n = as<IndexedTriangleFanSet>(geometry);
      return indexedRuns(n, n.index, diag, addFan);
    }
    case NodeKind::Box: return boxPolygons(as<Box>(geometry));
    case NodeKind::Sphere: return spherePolygons(as<Sphere>(geometry));
    case NodeKind::Cone: return conePolygons(as<Cone>(geometry));
    case NodeKind::Cylinder: return cylinderPolygons(as<Cylinder>(geometry));
    case NodeKind::Extrusion: return extrusionPolygons(as<Extrusion>(geometry), diag);
    case NodeKind::ElevationGrid: return elevationGridPolygons(as<ElevationGrid>(geometry), diag);
    default:
      diag.warning(geometry.loc, tag(geometry) + " is not drawn yet");
      return {};
  }
}

}  // namespace

Polygons polygonsOf(const x3d::GeometryNode& geometry, x3d::Diagnostics& diag, MeshNeeds needs) {
  Polygons p = anyPolygons(geometry, diag);
  if (!needs.texCoords) p.texCoords.clear();
  else if (p.defaultTexCoords) boundingBoxTexCoords(p);
  p.defaultTexCoords = false;
  return p;
}

Mesh buildMesh(const x3d::GeometryNode& geometry, x3d::Diagnostics& diag, MeshNeeds needs) {
  if (std::optional<Mesh> mesh = pointOrLineSetMesh(geometry, diag)) return std::move(*mesh);
  if (std::optional<Mesh> mesh = geometry2DMesh(geometry, diag)) return std::move(*mesh);
  TriangulateReport report;
  Mesh mesh = triangulate(polygonsOf(geometry, diag, needs), &report);
  mesh.texCoordsOmitted = !needs.texCoords;
  const size_t degenerate = report.degenerateFaces;
  if (report.fannedFaces)
    diag.warning(geometry.loc, tag(geometry) + ": " + std::to_string(report.fannedFaces) +
                                   " concave face(s) drawn as a fan: ear clipping them "
                                   "would take too long (self-intersecting or huge faces)");
  if (report.unsmoothedPoints)
    diag.warning(geometry.loc, tag(geometry) + ": " + std::to_string(report.unsmoothedPoints) +
                                   " point(s) shared by faces of more than 256 different "
                                   "normals, not all within creaseAngle of each other, keep "
                                   "faceted normals (smoothing there would be too slow)");
  // Only faces the scene wrote itself are worth a warning: a flat Box (size 2 2 0) is a common
  // way to make a plane, and its zero-area sides say nothing wrong about the scene.
  if (degenerate && x3d::isComposedGeometry(geometry.kind))
    diag.warning(geometry.loc, tag(geometry) + ": " + std::to_string(degenerate) +
                                   " degenerate face(s) (zero area) dropped");
  return mesh;
}

}  // namespace scene
