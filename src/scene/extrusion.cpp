// X3D 13.3.5 Extrusion -> Polygons: the cross-section placed in the spine-aligned cross-section
// plane (SCP) of every spine point, scaled and rotated there, joined into a body of triangles,
// with a cap at each end. Tessellation, normals and texture coordinates follow X_ITE so that its
// renders are a fair reference: two triangles per quad, dropped where two spine points coincide
// (a cone's tip), the body smoothed over creaseAngle and the caps flat.
#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <string>

#include "scene/geometry.h"

namespace scene {
namespace {

// Where X_ITE treats a length as zero: an undefined axis, or two coincident points.
constexpr float kTiny = 1e-7f;

// Unit vector, or zero for a (nearly) zero one, so that "undefined" stays testable.
glm::vec3 unitOrZero(glm::vec3 v) {
  float length = glm::length(v);
  return length > kTiny && std::isfinite(length) ? v / length : glm::vec3(0.0f);
}
bool isZero(glm::vec3 v) { return v == glm::vec3(0.0f); }

template <class T>
bool closedList(const std::vector<T>& values) {
  return values.empty() || values.front() == values.back();
}

// The per-spine-point scale or orientation: X3D uses a single value everywhere and leaves a
// shorter list undefined; like X_ITE the last value is repeated.
template <class T>
T valueAt(const std::vector<T>& values, size_t i, T fallback) {
  return values.empty() ? fallback : values[std::min(i, values.size() - 1)];
}

}  // namespace

bool extrusionSpineClosed(const x3d::Extrusion& node) {
  // X_ITE closes the spine only when orientation and scale also end where they start: otherwise
  // the first and last cross-sections differ and joining them would tear the surface.
  return closedList(node.spine) && closedList(node.orientation) && closedList(node.scale);
}

std::vector<glm::mat3> extrusionFrames(const std::vector<glm::vec3>& spine, bool closed) {
  const size_t n = spine.size();
  std::vector<glm::mat3> frames(n);
  if (n < 2) return frames;
  glm::vec3 y(0.0f), z(0.0f);
  // 13.3.5 a-b: the first point's Y and Z; for a closed spine from its neighbours across the seam
  // (the last point is the first, so the previous one is spine[n - 2]).
  if (closed) {
    for (size_t i = 1; i + 2 < n && isZero(y); ++i)
      y = unitOrZero(unitOrZero(spine[i] - spine[0]) - unitOrZero(spine[n - 2] - spine[0]));
    for (size_t i = 0; i + 2 < n && isZero(z); ++i)
      z = unitOrZero(glm::cross(spine[i + 1] - spine[i], spine[n - 2] - spine[i]));
  } else {
    for (size_t i = 0; i + 1 < n && isZero(y); ++i) y = unitOrZero(spine[i + 1] - spine[i]);
    for (size_t i = 1; i + 1 < n && isZero(z); ++i)
      z = unitOrZero(glm::cross(spine[i + 1] - spine[i], spine[i - 1] - spine[i]));
  }
  // 13.3.5 e-f: all points coincident -> Y is +Y; all collinear -> Z is +Z turned the way the
  // shortest rotation from +Y to the spine's direction turns +Y.
  if (isZero(y)) y = {0, 1, 0};
  if (isZero(z)) z = glm::quat(glm::vec3(0, 1, 0), y) * glm::vec3(0, 0, 1);
  frames[0] = glm::mat3(glm::cross(y, z), y, z);

  glm::vec3 previousY = y, previousZ = z;
  for (size_t i = 1; i + 1 < n; ++i) {
    const glm::vec3 s = spine[i];
    y = unitOrZero(unitOrZero(spine[i + 1] - s) - unitOrZero(spine[i - 1] - s));
    z = unitOrZero(glm::cross(spine[i + 1] - s, spine[i - 1] - s));
    if (glm::dot(previousZ, z) < 0.0f) z = -z;  // 13.3.5 g: no sudden flip where the spine bends back
    if (isZero(y)) y = previousY;  // the neighbours coincide: keep the last defined axis
    else previousY = y;
    if (isZero(z)) z = previousZ;  // a straight run: keep the last defined axis
    else previousZ = z;
    frames[i] = glm::mat3(glm::cross(y, z), y, z);
  }
  if (closed) {
    frames[n - 1] = frames[0];
  } else {
    y = unitOrZero(spine[n - 1] - spine[n - 2]);
    if (n > 2) z = unitOrZero(glm::cross(spine[n - 1] - spine[n - 2], spine[n - 3] - spine[n - 2]));
    if (glm::dot(previousZ, z) < 0.0f) z = -z;
    if (isZero(y)) y = previousY;
    if (isZero(z)) z = previousZ;
    frames[n - 1] = glm::mat3(glm::cross(y, z), y, z);
  }
  return frames;
}

Polygons extrusionPolygons(const x3d::Extrusion& node, x3d::Diagnostics& diag) {
  const std::string name = "<Extrusion>";
  const auto& spine = node.spine;
  const auto& section = node.crossSection;
  Polygons out;
  if (spine.size() < 2 || section.size() < 2) {
    diag.warning(node.loc, name + " needs at least 2 spine and 2 crossSection points (has " +
                               std::to_string(spine.size()) + " and " +
                               std::to_string(section.size()) + "); nothing drawn");
    return out;
  }
  // Every spine point times every cross-section point: two lists of a few thousand values each
  // would otherwise ask for billions of triangles.
  if (static_cast<uint64_t>(spine.size()) * section.size() > kMaxExtrusionPoints) {
    diag.warning(node.loc, name + ": " + std::to_string(spine.size()) + " spine times " +
                               std::to_string(section.size()) +
                               " crossSection points is more than " +
                               std::to_string(kMaxExtrusionPoints) + " points; nothing drawn");
    return out;
  }
  auto countProblem = [&](size_t count, const char* field) {
    if (count > 1 && count < spine.size())
      diag.warning(node.loc, name + " has " + std::to_string(count) + " " + field +
                                 " values for " + std::to_string(spine.size()) +
                                 " spine points; the last one is used for the rest");
  };
  countProblem(node.scale.size(), "scale");
  countProblem(node.orientation.size(), "orientation");

  const bool closedSpine = extrusionSpineClosed(node);
  const bool closedSection = section.front() == section.back();
  const size_t spines = spine.size(), sections = section.size();
  auto index = [sections](size_t n, size_t k) { return static_cast<int32_t>(n * sections + k); };

  // The points: cross-section point (x, z) scaled, rotated by orientation, placed in the SCP.
  const std::vector<glm::mat3> frames = extrusionFrames(spine, closedSpine);
  out.points.reserve(spines * sections);
  for (size_t n = 0; n < spines; ++n) {
    glm::vec4 r = valueAt(node.orientation, n, glm::vec4(0, 0, 1, 0));
    glm::vec3 axis = unitOrZero(glm::vec3(r));
    glm::mat3 turn = isZero(axis) ? glm::mat3(1.0f) : glm::mat3_cast(glm::angleAxis(r.w, axis));
    glm::vec2 s = valueAt(node.scale, n, glm::vec2(1.0f));
    glm::mat3 place = frames[n] * turn;
    for (const glm::vec2& c : section) out.points.push_back(spine[n] + place * glm::vec3(c.x * s.x, 0, c.y * s.y));
  }

  // Faces come in counter-clockwise; ccw FALSE reverses them, as the composed sets do.
  auto addTriangle = [&](std::initializer_list<std::pair<int32_t, glm::vec2>> corners) {
    std::vector<Corner> face;
    for (const auto& [coord, uv] : corners) {
      out.texCoords.push_back(uv);
      face.push_back({.coord = coord, .texCoord = static_cast<int32_t>(out.texCoords.size() - 1)});
    }
    if (!node.ccw) std::reverse(face.begin(), face.end());
    out.addFace(face);
  };

  // The body: quad (n, k) .. (n + 1, k + 1) as triangles (p1 p2 p3) and (p1 p3 p4); a closed
  // spine or cross-section shares its seam points so that the seam is smoothed too. Texture
  // coordinates run 0..1 along the cross-section (S) and the spine (T), 13.3.5.
  const float sStep = 1.0f / static_cast<float>(sections - 1);
  const float tStep = 1.0f / static_cast<float>(spines - 1);
  int32_t left = index(0, 0), right = index(0, closedSection ? 0 : sections - 1);
  for (size_t n = 0; n + 1 < spines; ++n) {
    for (size_t k = 0; k + 1 < sections; ++k) {
      const size_t n1 = closedSpine && n == spines - 2 ? 0 : n + 1;
      const size_t k1 = closedSection && k == sections - 2 ? 0 : k + 1;
      int32_t i1 = index(n, k), i2 = index(n, k1), i3 = index(n1, k1), i4 = index(n1, k);
      const bool rightEdge = glm::distance(out.points[i2], out.points[i3]) >= kTiny;
      const bool leftEdge = glm::distance(out.points[i4], out.points[i1]) >= kTiny;
      // Where a spine step has zero length on one side (a cone's tip), the two points there are
      // one: use the same index so its normal is smoothed as one point.
      if (k == 0) {
        if (leftEdge) left = i1;
        else i1 = left;
      }
      if (k == sections - 2) {
        if (rightEdge) right = i2;
        else i3 = right;
      }
      const float s0 = k * sStep, s1 = (k + 1) * sStep, t0 = n * tStep, t1 = (n + 1) * tStep;
      const float tMid = (t0 + t1) / 2;  // a cone's tip: halfway up the collapsed edge
      if (rightEdge) addTriangle({{i1, {s0, leftEdge ? t0 : tMid}}, {i2, {s1, t0}}, {i3, {s1, t1}}});
      if (leftEdge) addTriangle({{i1, {s0, t0}}, {i3, {s1, rightEdge ? t1 : tMid}}, {i4, {s0, t1}}});
    }
  }

  // The caps: the cross-section at the first spine point (reversed: it faces back along the
  // spine) and at the last, texture coordinates the cross-section's bounding box scaled by its
  // longer side. Their points are copies, so the body's smoothing does not bend their normals.
  glm::vec2 lo = section[0], hi = section[0];
  for (const glm::vec2& c : section) lo = glm::min(lo, c), hi = glm::max(hi, c);
  const float capSize = std::max(hi.x - lo.x, hi.y - lo.y);
  const size_t capPoints = closedSection ? sections - 1 : sections;
  auto addCap = [&](size_t n, bool reversed) {
    std::vector<Corner> face;
    for (size_t i = 0; i < capPoints; ++i) {
      const size_t k = reversed ? capPoints - 1 - i : i;
      out.points.push_back(out.points[index(n, k)]);
      out.texCoords.push_back((section[k] - lo) / capSize);
      face.push_back({.coord = static_cast<int32_t>(out.points.size() - 1),
                      .texCoord = static_cast<int32_t>(out.texCoords.size() - 1)});
    }
    if (!node.ccw) std::reverse(face.begin(), face.end());
    out.addFace(face);
  };
  if (capSize > 0.0f && capPoints > 2) {
    if (node.beginCap) addCap(0, true);
    if (node.endCap) addCap(spines - 1, false);
  }
  out.creaseAngle = node.creaseAngle;
  out.convex = node.convex;
  return out;
}

}  // namespace scene
