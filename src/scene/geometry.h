// X3D geometry nodes -> meshes (triangles with the normals X3D prescribes, lines, points).
#pragma once
#include <algorithm>
#include <glm/glm.hpp>
#include <initializer_list>
#include <optional>
#include <span>
#include <vector>

#include "base/huge_pages.h"
#include "scene/drawlist.h"
#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace scene {

// One corner of a polygon: indices into the point, normal, colour and texture coordinate
// arrays (-1: none).
struct Corner {
  int32_t coord = -1;
  int32_t normal = -1;
  int32_t color = -1;
  int32_t texCoord = -1;
};

// All faces' corners, one face after another, as separate index lists: each corner's point,
// and its normal, colour and texture coordinate where the polygons index those (keepIndices).
// A big IndexedFaceSet of points only then takes 4 bytes a corner instead of 16 (12 MB less for
// a million triangles, memory the kernel would clear first).
class Corners {
 public:
  // Which indices besides the points' are kept; set before the first corner. One not kept reads
  // as -1, a texture coordinate's as the point's (the default coordinates are indexed so).
  void keepIndices(bool normals, bool colors, bool texCoords) {
    keepNormal_ = normals, keepColor_ = colors, keepTexCoord_ = texCoords;
  }
  size_t size() const { return coord_.size(); }
  bool empty() const { return coord_.empty(); }
  void reserve(size_t n) {
    reserveHuge(coord_, n);
    if (keepNormal_) reserveHuge(normal_, n);
    if (keepColor_) reserveHuge(color_, n);
    if (keepTexCoord_) reserveHuge(texCoord_, n);
  }
  void push_back(const Corner& c) {
    coord_.push_back(c.coord);
    if (keepNormal_) normal_.push_back(c.normal);
    if (keepColor_) color_.push_back(c.color);
    if (keepTexCoord_) texCoord_.push_back(c.texCoord);
  }
  void append(std::span<const Corner> face) {
    for (const Corner& c : face) push_back(c);
  }
  void truncate(size_t n) {  // takes back the corners from n on
    coord_.resize(n);
    if (keepNormal_) normal_.resize(n);
    if (keepColor_) color_.resize(n);
    if (keepTexCoord_) texCoord_.resize(n);
  }
  void reverse(size_t first, size_t last) {
    for (std::vector<int32_t>* v : {&coord_, &normal_, &color_, &texCoord_})
      if (!v->empty()) std::reverse(v->begin() + first, v->begin() + last);
  }
  // From now on every texture coordinate index is the point's.
  void texCoordsLikePoints() {
    texCoord_ = {};
    keepTexCoord_ = false;
  }
  int32_t coord(size_t i) const { return coord_[i]; }
  int32_t normal(size_t i) const { return keepNormal_ ? normal_[i] : -1; }
  int32_t color(size_t i) const { return keepColor_ ? color_[i] : -1; }
  int32_t texCoord(size_t i) const { return keepTexCoord_ ? texCoord_[i] : coord_[i]; }
  Corner operator[](size_t i) const {
    return {.coord = coord(i), .normal = normal(i), .color = color(i), .texCoord = texCoord(i)};
  }

 private:
  std::vector<int32_t> coord_, normal_, color_, texCoord_;
  bool keepNormal_ = true, keepColor_ = true, keepTexCoord_ = true;
};

// Indexed polygons: what every geometry node reduces to before triangulation.
struct Polygons {
  std::vector<glm::vec3> points;
  std::vector<glm::vec3> normals;  // given normals (Normal node); empty: generate them
  std::vector<glm::vec4> colors;   // given colours; empty: none
  std::vector<glm::vec2> texCoords;  // texture coordinates; empty: none (all zero)
  bool colorAlpha = false;         // colours come from ColorRGBA
  Corners corners;                 // all faces' corners, counter-clockwise, one face after another
  std::vector<uint32_t> faceStart{0};  // face f is corners[faceStart[f] .. faceStart[f+1])
  // Generated vertex normals average the faces that share a point and lie within creaseAngle
  // of each other; 0 keeps every face flat. Unused when normalPerVertex is false.
  float creaseAngle = 0.0f;
  bool normalPerVertex = true;
  // Convex faces become a fan from their first corner (X3D's default, what X_ITE draws);
  // otherwise each face is ear-clipped, which concave faces need.
  bool convex = true;
  // texCoords are to be the default ones (X3D 13.3.6), indexed like the points: polygonsOf()
  // makes them when a texture needs them.
  bool defaultTexCoords = false;

  size_t faceCount() const { return faceStart.size() - 1; }
  void addFace(std::span<const Corner> face);
  void addFace(std::initializer_list<Corner> face) { addFace(std::span(face.begin(), face.size())); }
};

// Newell's normal of face f (unit length; zero for a degenerate face).
glm::vec3 faceNormal(const Polygons& polygons, size_t face);

// Triangulates the faces (a fan, or ear clipping unless convex), generating normals where none
// are given. The corners of one face become shared vertices of its triangles. Degenerate faces
// (zero area: fewer than 3 distinct points, or all on one line) are dropped and counted.
// What triangulate() had to give up on, for the caller's warnings.
struct TriangulateReport {
  size_t degenerateFaces = 0;   // zero area: dropped
  size_t unsmoothedPoints = 0;  // too many distinct face normals meet: faceted normals kept
  size_t fannedFaces = 0;       // concave faces past the ear clipping budget: drawn as a fan
  // Work spent smoothing normals (corners grouped plus normals compared): at most
  // 257 per corner whatever the mesh, which tests check instead of timing it.
  uint64_t smoothingSteps = 0;
};
// Ear-clipping steps one mesh may spend (well under a second); later concave faces are fans.
inline constexpr uint64_t kEarClipBudget = 50'000'000;
Mesh triangulate(const Polygons& polygons, TriangulateReport* report = nullptr);

// Triangles (three indices into points each, counter-clockwise around the polygon's Newell
// normal) covering a simple polygon, concave or with collinear points; triangulate.cpp.
// *budget (if given) is the ear tests left for the whole mesh: each test costs one. When it runs
// out the result is empty and the caller draws a fan: a self-intersecting polygon of a few
// thousand points can otherwise take minutes.
std::vector<uint32_t> triangulatePolygon(const std::vector<glm::vec3>& points,
                                         uint64_t* budget = nullptr);

// What the draws of a mesh read besides points and normals.
struct MeshNeeds {
  // Texture coordinates, given or default: only a textured draw reads them. A big untextured
  // mesh (a scan, a CAD part) is spared making them, storing them and uploading them.
  bool texCoords = true;
};

// The polygons of any supported geometry node; problems are reported with the node's line.
Polygons polygonsOf(const x3d::GeometryNode& geometry, x3d::Diagnostics& diagnostics,
                    MeshNeeds needs = {});

// Any supported geometry node as a mesh: lines and points, the Geometry2D nodes, or the
// triangulated polygons (without texture coordinates if `needs` says so: Mesh::texCoordsOmitted).
Mesh buildMesh(const x3d::GeometryNode& geometry, x3d::Diagnostics& diagnostics,
               MeshNeeds needs = {});

// Geometry2D nodes (geometry2d.cpp) and PointSet, LineSet, IndexedLineSet (lines.cpp), built as
// meshes directly: their topology is lines or points, or their normal is +Z whatever the
// winding. nullopt: the node is not one of theirs.
std::optional<Mesh> geometry2DMesh(const x3d::GeometryNode& geometry,
                                   x3d::Diagnostics& diagnostics);
std::optional<Mesh> pointOrLineSetMesh(const x3d::GeometryNode& geometry,
                                       x3d::Diagnostics& diagnostics);

// Primitives, tessellated as X_ITE does at its default quality (primitives.cpp).
Polygons boxPolygons(const x3d::Box& box);
Polygons spherePolygons(const x3d::Sphere& sphere);
Polygons conePolygons(const x3d::Cone& cone);
Polygons cylinderPolygons(const x3d::Cylinder& cylinder);

// ElevationGrid (elevation_grid.cpp). A grid of more than kMaxGridPoints points is not built:
// two dimensions of a few digits each would ask for billions of triangles. 1025 x 1025 (a
// 1024-cell square terrain) is the largest.
inline constexpr uint64_t kMaxGridPoints = 1025 * 1025;
Polygons elevationGridPolygons(const x3d::ElevationGrid& grid, x3d::Diagnostics& diagnostics);

// Extrusion (extrusion.cpp). An extrusion of more than kMaxExtrusionPoints points (spine times
// crossSection) is not built: a hostile file of two long lists would ask for billions.
inline constexpr uint64_t kMaxExtrusionPoints = 1'000'000;
Polygons extrusionPolygons(const x3d::Extrusion& extrusion, x3d::Diagnostics& diagnostics);
// Whether the spine is treated as closed: its ends, and those of orientation and scale, coincide.
bool extrusionSpineClosed(const x3d::Extrusion& extrusion);
// The spine-aligned cross-section planes (13.3.5): for each spine point the columns X, Y, Z, Y
// along the spine's tangent there, Z normal to the plane of the neighbouring segments.
std::vector<glm::mat3> extrusionFrames(const std::vector<glm::vec3>& spine, bool closed);

}  // namespace scene
