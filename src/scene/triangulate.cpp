// Polygons -> indexed triangle mesh: normals (given, creased or flat), the fan for convex faces
// and ear clipping for concave ones.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "base/huge_pages.h"
#include "base/parallel.h"
#include "scene/geometry.h"

namespace scene {

// One per face: the unit normal, or zero for a degenerate face.
using FaceNormals = std::vector<glm::vec3, DefaultInitAllocator<glm::vec3>>;

void Polygons::addFace(std::span<const Corner> face) {
  corners.append(face);
  faceStart.push_back(static_cast<uint32_t>(corners.size()));
}

namespace {

// Newell's vector of a closed polygon (twice its area along its normal), in double and relative to
// the first point so that a polygon far from the origin keeps its precision.
template <class PointAt>
glm::dvec3 newell(size_t count, PointAt pointAt) {
  glm::dvec3 n{0.0}, origin = glm::dvec3(pointAt(0));
  for (size_t i = 0; i < count; ++i) {
    glm::dvec3 a = glm::dvec3(pointAt(i)) - origin;
    glm::dvec3 b = glm::dvec3(pointAt(i + 1 < count ? i + 1 : 0)) - origin;
    n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                    (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

template <class PointAt>
double perimeter(size_t count, PointAt pointAt) {
  double sum = 0.0;
  for (size_t i = 0; i < count; ++i)
    sum += glm::distance(glm::dvec3(pointAt(i)), glm::dvec3(pointAt(i + 1 < count ? i + 1 : 0)));
  return sum;
}

// At least perimeter(): the edges' L1 lengths, with no square root.
template <class PointAt>
double perimeterBound(size_t count, PointAt pointAt) {
  double sum = 0.0;
  for (size_t i = 0; i < count; ++i) {
    glm::dvec3 d = glm::dvec3(pointAt(i)) - glm::dvec3(pointAt(i + 1 < count ? i + 1 : 0));
    sum += std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
  }
  return sum;
}

}  // namespace

glm::vec3 faceNormal(const Polygons& p, size_t face) {
  // Newell's method: exact for planar polygons of any size; for a triangle or quad it is the
  // cross product of the edges or of the diagonals, as X_ITE computes them.
  uint32_t begin = p.faceStart[face], count = p.faceStart[face + 1] - begin;
  if (count == 0) return glm::vec3(0.0f);
  glm::dvec3 n = newell(count, [&](size_t i) { return p.points[p.corners.coord(begin + i)]; });
  double length = glm::length(n);
  return length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f);
}

// Ear clipping on the polygon's projection onto the plane of its Newell normal. The polygon is
// counter-clockwise around that normal by construction, so an ear is a convex corner whose
// triangle holds no other (reflex) corner. Collinear corners are never ears themselves: they stay
// until a neighbour's ear takes them along, so a polygon with points along its edges loses no
// area. A polygon that is not simple can leave no ear: then the most convex corner is clipped
// anyway, and a remainder of collinear points (zero area) is dropped.
std::vector<uint32_t> triangulatePolygon(const std::vector<glm::vec3>& points, uint64_t* budget) {
  const uint32_t n = static_cast<uint32_t>(points.size());
  std::vector<uint32_t> triangles;
  if (n < 3) return triangles;
  glm::dvec3 normal = newell(n, [&](size_t i) { return points[i]; });
  if (glm::length(normal) == 0.0) return triangles;
  normal = glm::normalize(normal);
  // u, v and the normal are right-handed, so counter-clockwise in 3D is counter-clockwise in 2D.
  glm::dvec3 axis = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 u = glm::normalize(glm::cross(axis, normal)), v = glm::cross(normal, u);
  std::vector<glm::dvec2> q(n);
  glm::dvec2 lo{1e300}, hi{-1e300};
  for (uint32_t i = 0; i < n; ++i) {
    glm::dvec3 d = glm::dvec3(points[i]) - glm::dvec3(points[0]);
    q[i] = {glm::dot(d, u), glm::dot(d, v)};
    lo = glm::min(lo, q[i]);
    hi = glm::max(hi, q[i]);
  }
  const double size = std::max(hi.x - lo.x, hi.y - lo.y);
  const double eps = 1e-10 * size * size;  // below this a corner counts as straight
  auto orient = [&](uint32_t a, uint32_t b, uint32_t c) {
    return (q[b].x - q[a].x) * (q[c].y - q[a].y) - (q[b].y - q[a].y) * (q[c].x - q[a].x);
  };

  std::vector<uint32_t> prev(n), next(n);
  for (uint32_t i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  // Every ear test and every step of the search for the most convex corner costs one.
  auto spend = [&] { return budget && (*budget == 0 || --*budget == 0); };
  auto isEar = [&](uint32_t b) {
    if (spend()) return false;
    uint32_t a = prev[b], c = next[b];
    if (orient(a, b, c) <= eps) return false;
    for (uint32_t p = next[c]; p != a; p = next[p]) {
      if (spend()) return false;
      if (q[p] == q[a] || q[p] == q[b] || q[p] == q[c]) continue;  // a touching duplicate
      if (orient(prev[p], p, next[p]) > eps) continue;  // only reflex corners can be inside
      if (orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0)
        return false;
    }
    return true;
  };
  auto clip = [&](uint32_t b) {
    triangles.insert(triangles.end(), {prev[b], b, next[b]});
    next[prev[b]] = next[b];
    prev[next[b]] = prev[b];
  };

  // A corner at the same place as the one after it (a zero-length edge, as exporters repeat
  // points) adds no area, but its zero turns stall the search for ears: a gear's cap of 714
  // corners with 42 repeats came out empty. Such corners are dropped first.
  uint32_t remaining = n, corner = 0, tried = 0;
  for (uint32_t i = 0; i < n && remaining > 3; ++i)
    if (q[i] == q[next[i]]) {
      next[prev[i]] = next[i];
      prev[next[i]] = prev[i];
      --remaining;
      if (corner == i) corner = next[i];
    }
  while (remaining > 3) {
    if (budget && *budget == 0) return {};
    if (isEar(corner)) {
      uint32_t after = next[corner];
      clip(corner);
      --remaining, tried = 0, corner = after;
      continue;
    }
    corner = next[corner];
    if (++tried < remaining) continue;
    // A whole round without an ear: not a simple polygon (or rounding). Clip the most convex.
    uint32_t best = corner;
    double bestOrient = orient(prev[corner], corner, next[corner]);
    for (uint32_t c = next[corner]; c != corner && !spend(); c = next[c])
      if (double o = orient(prev[c], c, next[c]); o > bestOrient) best = c, bestOrient = o;
    if (bestOrient <= 0.0) return triangles;  // what is left covers no area
    corner = next[best];
    clip(best);
    --remaining, tried = 0;
  }
  if (orient(prev[corner], corner, next[corner]) > 0.0) clip(corner);
  return triangles;
}

namespace {

// X3D 13.3.x: a generated vertex normal averages the normals of the faces sharing the point
// whose angle to this face's normal is within creaseAngle (unweighted, as X_ITE and Castle do).
// Comparing every pair of faces at a point is quadratic: a fan of 200k triangles around one
// point took minutes. Faces at a point are grouped by their (exact) normal first, so each
// corner compares against the distinct normals only, which for a flat fan, a grid or any
// smooth surface is a handful. Past kMaxDistinctNormals distinct normals at one point (the apex
// of a cone of 60k sides), when every normal there lies within creaseAngle of every other (all
// in a cone of half the crease angle around their mean), each corner gets the same sum, of all
// the faces: computed once. Otherwise that point keeps faceted normals (counted in
// *unsmoothed). Either way the work is at most kMaxDistinctNormals + 1 steps per corner,
// counted in *steps: linear in the number of corners.
constexpr size_t kMaxDistinctNormals = 256;

std::vector<glm::vec3> smoothCornerNormals(const Polygons& p, const FaceNormals& faceN,
                                           size_t* unsmoothed, uint64_t* steps) {
  std::vector<glm::vec3> result(p.corners.size());
  std::vector<uint32_t> faceOf(p.corners.size());
  for (size_t f = 0; f < p.faceCount(); ++f)
    for (uint32_t i = p.faceStart[f]; i < p.faceStart[f + 1]; ++i) faceOf[i] = static_cast<uint32_t>(f);
  // The corners at each point (compressed rows: cornersAt[first[q] .. first[q+1])).
  std::vector<uint32_t> first(p.points.size() + 1, 0), cornersAt(p.corners.size());
  for (size_t i = 0; i < p.corners.size(); ++i) ++first[p.corners.coord(i) + 1];
  for (size_t q = 1; q < first.size(); ++q) first[q] += first[q - 1];
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (uint32_t i = 0; i < p.corners.size(); ++i) cornersAt[fill[p.corners.coord(i)]++] = i;
  }
  const float cosCrease = std::cos(p.creaseAngle);
  struct Group {
    glm::vec3 n;
    uint32_t count;
  };
  std::vector<Group> groups;
  std::vector<uint32_t> atPoint(p.faceCount(), 0);  // corners of each face at the current point
  std::unordered_map<uint64_t, uint32_t> groupOf;  // hash of the normal's bits -> group
  auto key = [](const glm::vec3& n) {
    uint32_t b[3];
    std::memcpy(b, &n, sizeof b);
    return (uint64_t(b[0]) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(b[1]) << 21) ^
           (uint64_t(b[2]) * 0xC2B2AE3D27D4EB4Full);
  };
  for (size_t q = 0; q + 1 < first.size(); ++q) {
    groups.clear();
    // clear() costs the bucket count: after a point of many normals grew the table, each later
    // point would pay for it again (quadratic). A fresh table costs that once.
    if (groupOf.bucket_count() > 4 * kMaxDistinctNormals) groupOf = decltype(groupOf)();
    else groupOf.clear();
    bool tooMany = false;
    for (uint32_t k = first[q]; k < first[q + 1]; ++k) {
      ++*steps;
      const glm::vec3& n = faceN[faceOf[cornersAt[k]]];
      auto [it, inserted] = groupOf.try_emplace(key(n), static_cast<uint32_t>(groups.size()));
      // A hash collision between different normals is treated as a new group, found linearly.
      uint32_t g = it->second;
      if (!inserted && groups[g].n != n) {
        g = 0;
        while (g < groups.size() && groups[g].n != n) ++g;
        inserted = g == groups.size();
      }
      if (inserted) groups.push_back({n, 0});
      ++groups[g].count;
      ++atPoint[faceOf[cornersAt[k]]];
    }
    tooMany = groups.size() > kMaxDistinctNormals;
    // Many distinct normals: one sum for all when they are all within the crease of each other.
    glm::dvec3 total(0.0);
    bool allWithin = false;
    if (tooMany) {
      for (const Group& g : groups) total += glm::dvec3(g.n) * double(g.count);
      // Each normal within half the crease angle of the mean: any two within the crease.
      const double length = glm::length(total);
      const double cosHalf = std::cos(std::min(double(p.creaseAngle), double(x3d::kPi)) / 2);
      allWithin = length > 0.0;
      for (const Group& g : groups) allWithin &= glm::dot(glm::dvec3(g.n), total) / length >= cosHalf;
      *steps += groups.size();
      if (!allWithin && unsmoothed) ++*unsmoothed;
    }
    for (uint32_t k = first[q]; k < first[q + 1]; ++k) {
      uint32_t i = cornersAt[k], f = faceOf[i];
      const glm::vec3& own = faceN[f];
      if (tooMany) {
        // A face with several corners at the point counts once in its own corner's sum.
        glm::dvec3 sum = total - glm::dvec3(own) * double(atPoint[f] - 1);
        double length = glm::length(sum);
        result[i] = allWithin && length > 0.0 ? glm::vec3(sum / length) : own;
        continue;
      }
      *steps += groups.size();
      // The sum over the other faces within the crease, plus this face once: the group of
      // this face's own normal holds this face too (once per corner it has at the point).
      const uint32_t self = atPoint[f];
      glm::vec3 sum = own;
      for (const Group& g : groups) {
        if (glm::dot(g.n, own) < cosCrease) continue;
        uint32_t count = g.n == own ? g.count - self : g.count;
        sum += g.n * static_cast<float>(count);
      }
      float length = glm::length(sum);
      result[i] = length > 0.0f ? sum / length : own;
    }
    for (uint32_t k = first[q]; k < first[q + 1]; ++k) atPoint[faceOf[cornersAt[k]]] = 0;
  }
  return result;
}

// The corners (face-relative, three per triangle) that cover face f.
void faceTriangles(const Polygons& p, size_t f, std::vector<uint32_t>& out, uint64_t& budget,
                   size_t& fanned) {
  uint32_t begin = p.faceStart[f], count = p.faceStart[f + 1] - begin;
  out.clear();
  if (p.convex || count == 3) {  // convex: a fan from the first corner, as X_ITE draws it
    for (uint32_t i = 1; i + 1 < count; ++i) out.insert(out.end(), {0, i, i + 1});
    return;
  }
  std::vector<glm::vec3> points(count);
  for (uint32_t i = 0; i < count; ++i) points[i] = p.points[p.corners.coord(begin + i)];
  out = triangulatePolygon(points, &budget);
  if (budget == 0) {  // ran out in this face (or before it): all of it as a fan
    ++fanned;
    out.clear();
    for (uint32_t i = 1; i + 1 < count; ++i) out.insert(out.end(), {0, i, i + 1});
  }
}

// Meshes of at least this many faces are triangulated in pieces of faces, one per core.
constexpr size_t kParallelFaces = 100'000;

// The face's unit Newell normal, or zero when it is degenerate: it has no area, fewer than three
// distinct points or all of them on one line. The tolerance only absorbs double rounding: the
// differences and products of float coordinates are exact in double, so collinear input points
// give (almost) exactly zero, while a thin but real sliver is kept and drawn as X_ITE draws it.
// Newell's vector is computed once for the test and the normal (faceNormal() computes the same).
glm::vec3 keptFaceNormal(const Polygons& p, size_t f) {
  uint32_t begin = p.faceStart[f], count = p.faceStart[f + 1] - begin;
  if (count < 3) return glm::vec3(0.0f);
  auto pointAt = [&](size_t i) { return p.points[p.corners.coord(begin + i)]; };
  glm::dvec3 n = newell(count, pointAt);
  double length = glm::length(n);
  // The perimeter's square roots only when the test is close: the sum of the edges' L1
  // lengths is at least the perimeter, so a face that passes with it passes with the perimeter.
  double bound = perimeterBound(count, pointAt);
  if (length > 1e-12 * bound * bound) return glm::vec3(n / length);
  double around = perimeter(count, pointAt);
  return length <= 1e-12 * around * around ? glm::vec3(0.0f) : glm::vec3(n / length);
}

// Writes corner i of face f as vertex v: the attributes the mesh stores (sized by
// sizeAttributes).
void writeCorner(const Polygons& p, const FaceNormals& faceN, const std::vector<glm::vec3>& cornerN,
                 size_t f, uint32_t i, Mesh& mesh, size_t v) {
  mesh.vertices[v] = {p.points[p.corners.coord(i)], cornerN.empty() ? faceN[f] : cornerN[i]};
  if (!mesh.faceNormals.empty()) mesh.faceNormals[v] = faceN[f];
  if (!mesh.colors.empty()) mesh.colors[v] = p.colors[p.corners.color(i)];
  if (!mesh.texCoords.empty()) {
    const int32_t t = p.corners.texCoord(i);
    mesh.texCoords[v] = t >= 0 ? p.texCoords[t] : glm::vec2(0.0f);
  }
}

// Room for `count` vertices, left unwritten (writeCorner writes them all): face normals only
// where the normals are not the faces' own, colours and texture coordinates where there are any.
void sizeAttributes(const Polygons& p, bool smooth, size_t count, Mesh& mesh) {
  reserveHuge(mesh.vertices, count);
  mesh.vertices.resize(count);
  if (smooth) reserveHuge(mesh.faceNormals, count), mesh.faceNormals.resize(count);
  if (!p.colors.empty()) reserveHuge(mesh.colors, count), mesh.colors.resize(count);
  if (!p.texCoords.empty()) reserveHuge(mesh.texCoords, count), mesh.texCoords.resize(count);
}

// The vertices of faces [begin, end) from vertex `vertex` on, and their triangles (fans: the
// faces are convex or triangles) from mesh.indices[index] on; their bounds into *bounds.
void emitFans(const Polygons& p, const FaceNormals& faceN,
              const std::vector<glm::vec3>& cornerN, size_t begin, size_t end, size_t vertex,
              size_t index, Mesh& mesh, Bounds* bounds) {
  // A local box: through the pointer, which might alias the mesh, each vertex's min and max
  // waited on the last one's stores (a fifth of the loop's time).
  Bounds box;
  for (size_t f = begin; f < end; ++f) {
    if (faceN[f] == glm::vec3(0.0f)) continue;  // degenerate: covers no pixel
    const uint32_t first = static_cast<uint32_t>(vertex);
    for (uint32_t i = p.faceStart[f]; i < p.faceStart[f + 1]; ++i) {
      writeCorner(p, faceN, cornerN, f, i, mesh, vertex);
      box.add(mesh.vertices[vertex++].position);  // here, not in a second pass
    }
    for (uint32_t k = first + 1; k + 1 < vertex; ++k) {
      mesh.indices[index++] = first;
      mesh.indices[index++] = k;
      mesh.indices[index++] = k + 1;
    }
  }
  bounds->add(box);
}

}  // namespace

Mesh triangulate(const Polygons& p, TriangulateReport* report) {
  TriangulateReport ignored;
  TriangulateReport& r = report ? *report : ignored;
  const size_t faces = p.faceCount();
  // The loops that treat each face (or corner) alone run in pieces, one per core.
  const unsigned pieces = faces >= kParallelFaces ? parallelPieces() : 1;

  FaceNormals faceN;  // each written by its piece below
  reserveHuge(faceN, faces);
  faceN.resize(faces);
  std::vector<size_t> dropped(pieces, 0);
  runPieces(pieces, [&](unsigned i) {
    auto [begin, end] = pieceRange(i, pieces, faces);
    for (size_t f = begin; f < end; ++f)
      if ((faceN[f] = keptFaceNormal(p, f)) == glm::vec3(0.0f)) ++dropped[i];
  });
  r.degenerateFaces = 0;
  for (size_t d : dropped) r.degenerateFaces += d;

  std::vector<glm::vec3> cornerN;
  if (!p.normals.empty()) {
    reserveHuge(cornerN, p.corners.size());
    cornerN.resize(p.corners.size());
    runPieces(pieces, [&](unsigned piece) {
      auto [begin, end] = pieceRange(piece, pieces, cornerN.size());
      for (size_t i = begin; i < end; ++i) {
        glm::vec3 n = p.normals[p.corners.normal(i)];
        float length = glm::length(n);
        cornerN[i] = length > 0.0f ? n / length : glm::vec3(0.0f);
      }
    });
  } else if (p.normalPerVertex && p.creaseAngle > 0.0f) {
    cornerN = smoothCornerNormals(p, faceN, &r.unsmoothedPoints, &r.smoothingSteps);
  }

  Mesh mesh;
  mesh.hasColor = !p.colors.empty();
  mesh.hasColorAlpha = mesh.hasColor && p.colorAlpha;

  // Where each piece's vertices and indices start; a concave face (ear clipping, with one
  // budget for the whole mesh) makes the emission sequential.
  struct Piece {
    size_t vertices = 0, indices = 0;
    bool concave = false;
    Bounds bounds;
  };
  std::vector<Piece> counted(pieces + 1);
  runPieces(pieces, [&](unsigned i) {
    Piece& c = counted[i + 1];
    auto [begin, end] = pieceRange(i, pieces, faces);
    for (size_t f = begin; f < end; ++f) {
      if (faceN[f] == glm::vec3(0.0f)) continue;
      const uint32_t count = p.faceStart[f + 1] - p.faceStart[f];
      c.vertices += count, c.indices += 3 * (count - 2);
      c.concave |= !p.convex && count > 3;
    }
  });
  bool concave = false;
  for (unsigned i = 1; i <= pieces; ++i) {
    counted[i].vertices += counted[i - 1].vertices;
    counted[i].indices += counted[i - 1].indices;
    concave |= counted[i].concave;
  }
  sizeAttributes(p, !cornerN.empty(), counted[pieces].vertices, mesh);
  if (!concave) {
    reserveHuge(mesh.indices, counted[pieces].indices);
    mesh.indices.resize(counted[pieces].indices);
    runPieces(pieces, [&](unsigned i) {
      auto [begin, end] = pieceRange(i, pieces, faces);
      emitFans(p, faceN, cornerN, begin, end, counted[i].vertices, counted[i].indices, mesh,
               &counted[i + 1].bounds);
    });
    for (unsigned i = 1; i <= pieces; ++i) mesh.bounds.add(counted[i].bounds);
    return mesh;
  }

  reserveHuge(mesh.indices, counted[pieces].indices);
  std::vector<uint32_t> local;
  uint64_t budget = kEarClipBudget;
  uint32_t vertex = 0;
  Bounds box;
  for (size_t f = 0; f < faces; ++f) {
    if (faceN[f] == glm::vec3(0.0f)) continue;  // degenerate: covers no pixel
    uint32_t begin = p.faceStart[f], end = p.faceStart[f + 1];
    const uint32_t first = vertex;
    for (uint32_t i = begin; i < end; ++i) {
      writeCorner(p, faceN, cornerN, f, i, mesh, vertex);
      box.add(mesh.vertices[vertex++].position);  // here, not in a second pass (emitFans)
    }
    if (end - begin == 3) {  // most faces: no fan or ear clipping to set up
      mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2});
      continue;
    }
    faceTriangles(p, f, local, budget, r.fannedFaces);
    for (uint32_t k : local) mesh.indices.push_back(first + k);
  }
  mesh.bounds = box;
  return mesh;
}

}  // namespace scene
