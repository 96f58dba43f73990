// The Geometry2D component (ISO/IEC 19775-1, 14) as meshes in the local XY plane. Curves are
// tessellated as X_ITE 15 does at PrimitiveQuality MEDIUM (the reference images' setting):
// Browser/Geometry2D/*Options.js give a full circle 40 segments, Components/Geometry2D/*.js the
// start angles, vertex order and texture coordinates.
#include <algorithm>
#include <charconv>
#include <cmath>

#include "scene/geometry.h"
#include "scene/mesh_builder.h"
#include "x3d/nodes_flat_geometry.h"

namespace scene {
namespace {

constexpr int kCircleSegments = 40;  // X_ITE's "dimension" at MEDIUM (20 LOW, 80 HIGH)
constexpr double kTwoPi = 2 * 3.14159265358979323846;

std::string number(float value) {
  char text[32];
  auto [end, ec] = std::to_chars(text, text + sizeof text, value);
  return std::string(text, end);
}

glm::vec3 polar(double radius, double angle) {
  return {static_cast<float>(radius * std::cos(angle)),
          static_cast<float>(radius * std::sin(angle)), 0.0f};
}

// The default texture coordinates of round shapes: the unit circle mapped onto [0,1]^2.
glm::vec2 polarTexCoord(double angle) {
  return {static_cast<float>(0.5 + 0.5 * std::cos(angle)),
          static_cast<float>(0.5 + 0.5 * std::sin(angle))};
}

// X3D gives radii the range (0, inf). A negative one is drawn with its magnitude, as X_ITE
// does; zero draws nothing. Returns the radius to draw, 0 for nothing.
float checkedRadius(float radius, std::string_view field, Problems& problems) {
  if (radius < 0.0f)
    problems.add(std::string(field) + " " + number(radius) + " is negative; " +
                 number(-radius) + " is used");
  else if (radius == 0.0f)
    problems.add(std::string(field) + " is 0; nothing drawn");
  return std::abs(radius);
}

// An angle wrapped into [0, 2pi) the way X_ITE's Algorithm.interval does.
double wrapAngle(double angle) {
  if (angle >= kTwoPi) return std::fmod(angle, kTwoPi);
  if (angle < 0.0) return std::fmod(angle - kTwoPi, kTwoPi) + kTwoPi;
  return angle;
}

// X3D Arc2D: an arc runs counter-clockwise from startAngle to endAngle; angles equal after
// wrapping make a full circle.
double sweepAngle(float startAngle, float endAngle) {
  double start = wrapAngle(startAngle), end = wrapAngle(endAngle);
  if (start == end) return kTwoPi;
  return start > end ? kTwoPi - (start - end) : end - start;
}

// X_ITE's share of the 40 circle segments for a sweep, never fewer than `least`.
int arcSteps(double sweep, int least) {
  return std::max(least, static_cast<int>(std::floor(sweep * kCircleSegments / kTwoPi)));
}

Mesh polypoint2D(const x3d::Polypoint2D& node) {
  MeshBuilder b(Topology::Points);
  for (glm::vec2 p : node.point) b.primitive({b.vertex(glm::vec3(p, 0.0f))});
  return b.finish();
}

// Polyline2D is one polyline through all its points, not separate pairs.
Mesh polyline2D(const x3d::Polyline2D& node, Problems& problems) {
  MeshBuilder b(Topology::Lines);
  if (node.lineSegments.size() == 1) problems.add("one point makes no line segment; nothing drawn");
  for (glm::vec2 p : node.lineSegments) b.vertex(glm::vec3(p, 0.0f));
  for (uint32_t i = 1; i < node.lineSegments.size(); ++i) b.primitive({i - 1, i});
  return b.finish();
}

// A closed loop of 40 segments from angle 0 (+X), counter-clockwise (Circle2DOptions.js).
Mesh circleLoop(float radius) {
  MeshBuilder b(Topology::Lines);
  if (radius == 0.0f) return b.finish();
  for (int n = 0; n < kCircleSegments; ++n) b.vertex(polar(radius, kTwoPi * n / kCircleSegments));
  for (uint32_t n = 0; n < kCircleSegments; ++n) b.primitive({n, (n + 1) % kCircleSegments});
  return b.finish();
}

// Arc2D.js: max(3, floor(sweep * 40 / 2pi)) segments from startAngle.
Mesh arc2D(const x3d::Arc2D& node, Problems& problems) {
  MeshBuilder b(Topology::Lines);
  const float radius = checkedRadius(node.radius, "radius", problems);
  if (radius == 0.0f) return b.finish();
  const double sweep = sweepAngle(node.startAngle, node.endAngle);
  const int steps = arcSteps(sweep, 3);
  for (int n = 0; n <= steps; ++n) b.vertex(polar(radius, node.startAngle + sweep * n / steps));
  for (uint32_t n = 1; n <= static_cast<uint32_t>(steps); ++n) b.primitive({n - 1, n});
  return b.finish();
}

// ArcClose2D.js: max(4, floor(sweep * 40 / 2pi)) points from startAngle to the end angle; PIE
// fans them from the centre, CHORD from the first point.
Mesh arcClose2D(const x3d::ArcClose2D& node, Problems& problems) {
  MeshBuilder b(Topology::Triangles);
  const float radius = checkedRadius(node.radius, "radius", problems);
  if (radius == 0.0f) return b.finish();
  const double sweep = sweepAngle(node.startAngle, node.endAngle);
  const int points = arcSteps(sweep, 4);
  const bool pie = node.closureType == x3d::ArcClose2D::Closure::Pie;
  const uint32_t centre = pie ? b.vertex(glm::vec3(0.0f), glm::vec2(0.5f)) : 0;
  const uint32_t first = static_cast<uint32_t>(b.mesh().vertices.size());
  for (int n = 0; n < points; ++n) {
    double theta = node.startAngle + sweep * n / (points - 1);
    b.vertex(polar(radius, theta), polarTexCoord(theta));
  }
  for (uint32_t i = pie ? 0 : 1; i + 1 < static_cast<uint32_t>(points); ++i)
    b.primitive({pie ? centre : first, first + i, first + i + 1});
  return b.finish();
}

// Disk2D.js: 40 triangles from the centre, or a ring of 40 quads (inner, outer, outer next;
// inner, outer next, inner next); equal radii make a circle line.
Mesh disk2D(const x3d::Disk2D& node, Problems& problems) {
  float inner = std::abs(node.innerRadius), outer = std::abs(node.outerRadius);
  if (node.innerRadius < 0.0f || node.outerRadius < 0.0f)
    problems.add("negative radii are drawn with their magnitude");
  if (inner > outer) {
    problems.add("innerRadius " + number(inner) + " exceeds outerRadius " + number(outer) +
                 "; they are swapped");
    std::swap(inner, outer);
  }
  if (outer == 0.0f) {
    problems.add("outerRadius is 0; nothing drawn");
    return MeshBuilder(Topology::Triangles).finish();
  }
  if (inner == outer) return circleLoop(outer);  // X3D Disk2D: "a solid circular line"

  MeshBuilder b(Topology::Triangles);
  const double angle = kTwoPi / kCircleSegments;
  // The hole's texture coordinates shrink towards the centre with the radius.
  const float scale = inner / outer;
  auto innerTexCoord = [&](int n) { return 0.5f + (polarTexCoord(angle * n) - 0.5f) * scale; };
  if (inner == 0.0f) {
    const uint32_t centre = b.vertex(glm::vec3(0.0f), glm::vec2(0.5f));
    for (int n = 0; n < kCircleSegments; ++n)
      b.vertex(polar(outer, angle * n), polarTexCoord(angle * n));
    for (uint32_t n = 0; n < kCircleSegments; ++n)
      b.primitive({centre, 1 + n, 1 + (n + 1) % kCircleSegments});
    return b.finish();
  }
  for (int n = 0; n < kCircleSegments; ++n) {
    b.vertex(polar(inner, angle * n), innerTexCoord(n));        // 2n
    b.vertex(polar(outer, angle * n), polarTexCoord(angle * n));  // 2n + 1
  }
  for (uint32_t n = 0; n < kCircleSegments; ++n) {
    uint32_t in = 2 * n, out = in + 1, next = 2 * ((n + 1) % kCircleSegments);
    b.primitive({in, out, next + 1});
    b.primitive({in, next + 1, next});
  }
  return b.finish();
}

// Rectangle2DOptions.js: the quad (x, y) (-x, y) (-x, -y) (x, -y), fanned from its first corner.
Mesh rectangle2D(const x3d::Rectangle2D& node, Problems& problems) {
  if (node.size.x < 0.0f || node.size.y < 0.0f)
    problems.add("a negative size is drawn with its magnitude");
  const glm::vec2 h = glm::abs(node.size) * 0.5f;
  MeshBuilder b(Topology::Triangles);
  b.vertex({h.x, h.y, 0.0f}, {1, 1});
  b.vertex({-h.x, h.y, 0.0f}, {0, 1});
  b.vertex({-h.x, -h.y, 0.0f}, {0, 0});
  b.vertex({h.x, -h.y, 0.0f}, {1, 0});
  b.primitive({0, 1, 2});
  b.primitive({0, 2, 3});
  return b.finish();
}

// Every vertex gets the normal +Z and the winding stays as given, as in X_ITE: a clockwise
// triangle is a back face, drawn when solid is FALSE (the default) and lit with -Z. (X3D 14.2
// puts every 2D front face on the +Z side whatever the winding; X_ITE does not.) All of the
// course's TriangleSet2D triangles are clockwise, and the references show them in their
// emissive colour only; Newell's normal (-Z, flipped to +Z on the back) would light them.
// Texture coordinates map the bounding box's longer side to [0, 1] (TriangleSet2D.js).
Mesh triangleSet2D(const x3d::TriangleSet2D& node, Problems& problems) {
  const size_t count = node.vertices.size() - node.vertices.size() % 3;
  if (count != node.vertices.size())
    problems.add(std::to_string(node.vertices.size()) + " vertices, not a multiple of 3; the " +
                 "last " + std::to_string(node.vertices.size() - count) + " ignored");
  glm::vec2 low(0.0f), high(0.0f);
  if (count) {
    low = high = node.vertices[0];
    for (size_t i = 0; i < count; ++i) {
      low = glm::min(low, node.vertices[i]);
      high = glm::max(high, node.vertices[i]);
    }
  }
  const float side = std::max(high.x - low.x, high.y - low.y);
  MeshBuilder b(Topology::Triangles);
  for (size_t i = 0; i < count; ++i) {
    glm::vec2 p = node.vertices[i];
    b.vertex(glm::vec3(p, 0.0f), side > 0.0f ? (p - low) / side : glm::vec2(0.0f));
  }
  for (uint32_t i = 0; i < count; i += 3) b.primitive({i, i + 1, i + 2});
  return b.finish();
}

std::optional<Mesh> dispatch(const x3d::GeometryNode& g, Problems& problems) {
  using x3d::as;
  using K = x3d::NodeKind;
  switch (g.kind) {
    case K::Polypoint2D: return polypoint2D(as<x3d::Polypoint2D>(g));
    case K::Polyline2D: return polyline2D(as<x3d::Polyline2D>(g), problems);
    case K::Circle2D: return circleLoop(checkedRadius(as<x3d::Circle2D>(g).radius, "radius", problems));
    case K::Arc2D: return arc2D(as<x3d::Arc2D>(g), problems);
    case K::ArcClose2D: return arcClose2D(as<x3d::ArcClose2D>(g), problems);
    case K::Disk2D: return disk2D(as<x3d::Disk2D>(g), problems);
    case K::Rectangle2D: return rectangle2D(as<x3d::Rectangle2D>(g), problems);
    case K::TriangleSet2D: return triangleSet2D(as<x3d::TriangleSet2D>(g), problems);
    default: return std::nullopt;
  }
}

}  // namespace

std::optional<Mesh> geometry2DMesh(const x3d::GeometryNode& geometry,
                                   x3d::Diagnostics& diagnostics) {
  Problems problems(geometry);
  std::optional<Mesh> mesh = dispatch(geometry, problems);
  problems.report(diagnostics);
  return mesh;
}

}  // namespace scene
